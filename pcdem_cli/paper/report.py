"""``report.md``, ``paper.json`` and the verdict tables of ``pcdem paper``, from its sections.

The report opens with the verdicts counted and every one that is not "agrees" listed, so what
falls short is as plain as what agrees; then one section per item of the paper."""

import json
from collections import Counter
from pathlib import Path

from ..io.tables import markdown, write_csv
from ..provenance import versions
from .context import PaperContext, Section
from .sections import SECTIONS
from .verdicts import NOT_RUN

REPORT, PAPER_JSON, VERDICTS = "report.md", "paper.json", "verdicts"


def build_sections(ctx: PaperContext) -> list[Section]:
    return [module.build(ctx) for module in SECTIONS]


def write_paper_report(ctx: PaperContext) -> list[str]:
    """Writes the report, paper.json and verdicts.csv/.md; returns their names."""
    sections = build_sections(ctx)
    verdicts = [v for s in sections for v in s.verdicts]
    write_csv(ctx.out / f"{VERDICTS}.csv", verdicts)
    (ctx.out / f"{VERDICTS}.md").write_text(markdown(verdicts), encoding="utf-8")
    (ctx.out / PAPER_JSON).write_text(json.dumps(paper_json(ctx, sections, verdicts), indent=2)
                                      + "\n", encoding="utf-8")
    (ctx.out / REPORT).write_text(report_text(ctx, sections, verdicts), encoding="utf-8")
    return [REPORT, PAPER_JSON, f"{VERDICTS}.csv", f"{VERDICTS}.md", "figures/"]


def paper_json(ctx: PaperContext, sections: list[Section], verdicts: list[dict]) -> dict:
    out = {"quick": ctx.quick, "versions": versions(),
           "configs": {m.config.name: {"path": str(m.path), "sha256": m.sha256}
                       for m in ctx.mixes}}
    for s in sections:
        for key, value in s.data.items():
            if isinstance(out.get(key), dict) and isinstance(value, dict):
                out[key] = {**out[key], **value}
            else:
                out[key] = value
    out["verdicts"] = verdicts
    return out


def tally(verdicts: list[dict]) -> Counter:
    """How many verdicts of each kind ("differs by …" counted as "differs")."""
    return Counter("differs" if v["verdict"].startswith("differs") else v["verdict"]
                   for v in verdicts)


def report_text(ctx: PaperContext, sections: list[Section], verdicts: list[dict]) -> str:
    counts = tally(verdicts)
    differs = [v for v in verdicts if v["verdict"].startswith("differs")]
    not_run = [v for v in verdicts if v["verdict"] == NOT_RUN]
    mode = ("`--quick`: one specimen per mix, fewer two-sphere starts; the paper's counts "
            "need the full run" if ctx.quick else "the paper's specimen counts")
    head = [
        "# pcdem against the paper (Pieralisi, Cavalaro & Aguado)", "",
        f"Written by `pcdem paper` ({mode}). Each item: what the paper publishes or claims, "
        "pcdem's value, and a verdict: *agrees*, *differs by …*, *not published* (the paper "
        "gives no value to compare), *not run* (this run did not compute it). Every figure "
        f"and table here is rebuilt from the folders beside this file; `{PAPER_JSON}` holds "
        "the same numbers.", "",
        "**Verdicts:** " + ", ".join(f"{n} {k}" for k, n in sorted(counts.items())) + ".", ""]
    if differs:
        head += ["## What differs from the paper", "", markdown(differs)]
    if not_run:
        head += ["**Not run here:** " + "; ".join(v["item"] for v in not_run) + ".", ""]
    body = []
    for k, s in enumerate(sections, 1):
        body += [f"## {k}. {s.title}", "", s.body.rstrip(), "",
                 markdown(s.verdicts) if s.verdicts else "", ""]
    return "\n".join(head + body).rstrip() + "\n"


def read_paper_json(out: Path) -> dict:
    return json.loads((out / PAPER_JSON).read_text(encoding="utf-8"))
