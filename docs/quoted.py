"""The numbers README.md and docs/*.md quote from the committed full run (docs/paper/), written
from it, so that no quoted figure drifts from its source.

A quoted passage sits between two HTML comments, which Markdown does not show::

    <!-- quoted:NAME -->...<!-- /quoted -->

and ``QUOTES[NAME]`` writes what goes between them from the files of docs/paper/. Run

    python docs/quoted.py           # rewrite every quoted passage from docs/paper/
    python docs/quoted.py --check   # exit 1 and name each passage that differs

after regenerating docs/paper/ (``pcdem paper --out docs/paper``); the test suite runs the check
(tests/test_quoted.py), so a stale figure fails it. Numbers that come from a benchmark are not
quoted here: the docs name the command that reproduces them.
"""

import argparse
import json
import re
import statistics
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PAPER = ROOT / "docs" / "paper"
FILES = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
PASSAGE = re.compile(r"<!-- quoted:([a-z0-9_-]+) -->(.*?)<!-- /quoted -->", re.S)
MIXES = ("G015", "G017", "G020", "G022", "Ca029", "Cb029")


def _summary(paper: Path, key: str) -> dict:
    return json.loads((paper / "mixes" / key / "summary.json").read_text(encoding="utf-8"))


def _paper_json(paper: Path, key: str):
    return json.loads((paper / "paper.json").read_text(encoding="utf-8"))[key]


def _verdicts(paper: Path) -> list[dict]:
    return _paper_json(paper, "verdicts")


def _verdict(paper: Path, item: str) -> dict:
    (row,) = [v for v in _verdicts(paper) if v["item"] == item]
    return row


def _f(value: float, spec: str) -> str:
    """``value`` formatted, a negative zero written as zero."""
    digits = int(spec.strip(".f"))
    return format(round(value, digits) + 0.0, spec)


def _range(values, spec: str) -> str:
    return f"{_f(min(values), spec)}-{_f(max(values), spec)}"


def g022_run(paper: Path) -> str:
    """The command line's summary of the committed G0.22 run (its time: the five specimens'
    core seconds added up, as the paper's workers ran them)."""
    from pcdem_cli.commands.run import _human

    text = _human(_summary(paper, "G022"), Path("results/G022"))
    return f"\n```text\n$ pcdem run configs/G022.yaml --out results/G022\n{text}\n```\n"


def g022_standing(paper: Path) -> str:
    specimens = _summary(paper, "G022")["specimens"]
    return (f"settles {_range([s['settlement_at_rest_mm'] for s in specimens], '.2f')} mm in "
            "its 60 s at rest (five G0.22 specimens, the run above), the plate meets the "
            f"pre-load {_range([s['plate_travel_to_preload_mm'] for s in specimens], '.0f')} mm "
            "below the mould top once it has seated the rough top (about one aggregate), and the "
            f"specimens end at porosity {_range([s['final_porosity'] for s in specimens], '.2f')}")


def paper_verdicts(paper: Path) -> str:
    """The verdicts of the paper's items by kind (the numerical checks are not items)."""
    items = [v for v in _verdicts(paper) if v["kind"] != "numerical check"]

    def count(kind=None, cls="agrees"):
        return sum((kind is None or v["kind"] == kind)
                   and (v["verdict"] == cls or cls == "differs"
                        and v["verdict"].startswith("differs")) for v in items)

    agree = count()
    return (f"{len(items)} items: {agree} agree, {count(cls='differs')} differ, "
            f"{count(cls='not published')} not published; of the agreements "
            f"{count('prediction')} are predictions, {count('calibrated')} calibrated, "
            f"{count('by construction')} by construction, {count('assumed fact')} assumed facts")


def mixes_table(paper: Path) -> str:
    from pcdem_cli.config import load_config
    from pcdem_cli.mix import build_population

    head = ("| mix | specimens | mass (kg) | initial porosity | settlement at rest (mm) | plate "
            "travel to the pre-load (mm) | final porosity | discounted | design void content | "
            "stop | stress at 0.05 (MPa) | wall time per specimen (s) |\n"
            "|---|---|---|---|---|---|---|---|---|---|---|---|\n")
    rows = []
    for key in MIXES:
        s = _summary(paper, key)
        design = build_population(load_config(paper / "mixes" / key / "config.yaml"))
        def ms(name, spec, s=s):
            return f"{format(s[name], spec)} ± {format(s[name + '_sd'], spec)}"

        wall = statistics.mean(x["wall_time_s"] for x in s["specimens"])
        rows.append(f"| {s['mix']} | {len(s['seeds'])} | {ms('specimen_mass_kg', '.3f')} | "
                    f"{ms('initial_porosity', '.3f')} | {ms('settlement_at_rest_mm', '.2f')} | "
                    f"{ms('plate_travel_to_preload_mm', '.1f')} | {ms('final_porosity', '.3f')} | "
                    f"{ms('final_porosity_discounted', '.3f')} | "
                    f"{design.design_void_content:.3f} | {s['stop_reason']} | "
                    f"{s['stress_at_strain']['0.05']:.3f} | {wall:.0f} |")
    return "\n" + head + "\n".join(rows) + "\n"


def pores_table(paper: Path) -> str:
    """The pores section of the committed run: per mix its specimens' central-core
    conductivity, connected porosity, k over Kozeny-Carman's, the image against the run."""
    pores = _paper_json(paper, "pores")
    head = ("| mix | voxel (mm) | specimens | connected porosity | central core K (mm/s): range "
            "(median) | core k over Kozeny-Carman's | image porosity − the run's |\n"
            "|---|---|---|---|---|---|---|\n")
    rows = []
    for key in MIXES:
        if key not in pores:
            continue
        sp = pores[key]["specimens"]
        k = [r["core_hydraulic_conductivity_mm_per_s"] for r in sp]
        kc = [r["core_permeability_m2"] / r["kozeny_carman_m2"] for r in sp]
        off = max(abs(r["porosity"] - r["porosity_dem"]) for r in sp)
        rows.append(f"| {_summary(paper, key)['mix']} | {sp[0]['voxel_mm']:g} | {len(sp)} | "
                    f"{_range([r['porosity_connected'] for r in sp], '.3f')} | "
                    f"{_range(k, '.0f' if min(k) >= 10 else '.1f')} "
                    f"({statistics.median(k):.3g}) | {_range(kc, '.2f')} | ≤ {off:.3f} |")
    return "\n" + head + "\n".join(rows) + "\n"


def g022_pores(paper: Path) -> str:
    sp = _paper_json(paper, "pores")["G022"]
    k = [r["core_hydraulic_conductivity_mm_per_s"] for r in sp["specimens"]]
    return f"{_range(k, '.0f')} mm/s"


def grading(paper: Path) -> str:
    row = _verdict(paper, "final stretch: Cb0.29 below Ca0.29 (mean stress, MPa)")
    cb, ca = (float(x.split()[1]) for x in row["pcdem"].split(", "))
    return f"{cb:.3f} MPa for Cb0.29, {ca:.3f} MPa for Ca0.29"


def ca_travel(paper: Path) -> str:
    s = _summary(paper, "Ca029")
    return (f"{s['plate_travel_to_preload_mm']:.1f} ± {s['plate_travel_to_preload_mm_sd']:.1f} "
            "mm")


def diagnosis_film(paper: Path) -> str:
    """The Bingham film the two-sphere diagnosis of the committed run names (the
    Herschel-Bulkley film, or its two parts, the yield film and the squeeze film), its values
    and its fit."""
    d = json.loads((paper / "two_sphere" / "diagnosis" / "diagnosis.json").read_text("utf-8"))
    named = {s["effect"]: s["params"] for s in d["named_effects"]}
    if "herschel_bulkley" in named:
        p = named["herschel_bulkley"]
        film = f"n = {p['flow_index']:.2f}, τ_y = {p['yield_stress_Pa']:.0f} Pa"
    else:
        film = (f"τ_y = {named['film_yield']['yield_stress_Pa']:.0f} Pa, μ = "
                f"{named['lubrication']['viscosity_Pa_s']:.2f} Pa·s")
    times = d["gap_after"] / d["noise_of_peak"]
    return (f"{film}; held-out gap {d['gap_after']:.3f}, {times:.1f} times the noise; R² ≥ "
            f"{min(d['r2_after'].values()):.3f} at every speed")


GLASS = {"G015": "G0.15", "G017": "G0.17", "G020": "G0.20", "G022": "G0.22"}
NAMES = {**GLASS, "Ca029": "Ca0.29", "Cb029": "Cb0.29"}


def _joint(rows: list[dict]) -> str:
    """One verdict for several rows: "agrees" if all do, else those that do not."""
    off = [f"{r['item'].split(':')[0]}: {r['verdict']}" for r in rows if r["verdict"] != "agrees"]
    return "agrees" if not off else "; ".join(off)


def facts_table(paper: Path) -> str:
    """The published facts, pcdem's values and verdicts of the committed run, one row each."""
    by_item = {v["item"]: v for v in _verdicts(paper)}

    def per_mix(suffix, mixes, show):
        rows = [by_item[f"{NAMES[k]}: {suffix}"] for k in mixes]
        values = ", ".join(show(r, NAMES[k]) for r, k in zip(rows, mixes, strict=True))
        return values, _joint(rows), rows[0]["kind"]

    def single(item):
        row = by_item[item]
        return row["pcdem"], row["verdict"], row["kind"]

    summaries = {k: _summary(paper, k) for k in NAMES}
    settled = [x["settlement_at_rest_mm"] for s in summaries.values() for x in s["specimens"]]
    means = [s["settlement_at_rest_mm"] for s in summaries.values()]
    stands = per_mix("the bed stands (settlement at rest, mm)", NAMES, lambda r, n: "")[1:]
    pervious = per_mix("pervious at the end (final porosity)", NAMES, lambda r, n: "")[1:]
    final = {k: s["final_porosity"] for k, s in summaries.items()}
    rows = [
        ("glass specimens 2.02 ± 0.07 kg (§3.1)",
         *per_mix("specimen mass (kg)", GLASS, lambda r, n: f"{r['pcdem']} ({n})")),
        ("about 50 % voids at the start (§3.1)",
         *per_mix("initial porosity", GLASS, lambda r, n: f"{r['pcdem']} ({n})")),
        ("a long low-slope stretch, then an abrupt rise (§3.1-3.2, Figs. 15-16): final-stretch "
         "slope over the first half's",
         *per_mix("final-stretch slope / first-half slope", NAMES,
                  lambda r, n: f"{r['pcdem']}× ({n})")),
        ("the rise comes later for a higher P/A (§6.2): strain at which the mean curve reaches "
         "0.5 MPa", *single("the rise: strain at 0.5 MPa of the mean curve")),
        ("the first stretch is similar for all P/A (§6.2): stress at strain 0.05 (MPa)",
         *single("first stretch: stress at strain 0.05 (MPa)")),
        ("limestone: smaller scatter than glass (§3.2): s.d. / mean of the stress at strain "
         "0.10", *single("scatter at strain 0.1: limestone below glass")),
        ("Cb0.29 needs less pressure than Ca0.29 in the final stretch (§3.2, Fig. 16): mean "
         "stress over the last 20 % of the common strain range (MPa)",
         *single("final stretch: Cb0.29 below Ca0.29 (mean stress, MPa)")),
        ("the fresh concrete stands (near-zero slump; taken for granted)",
         f"settlement at rest {_range(means, '.2f')} mm mean, at most "
         f"{_f(max(settled), '.2f')} mm in any of the {len(settled)} specimens", *stands),
        ("pervious at the end (ACI 522R-10: 15-35 %)",
         f"{_range([final[k] for k in GLASS], '.3f')} (glass), {final['Ca029']:.3f} (Ca0.29), "
         f"{final['Cb029']:.3f} (Cb0.29)", *pervious),
        ("Kelvin-Voigt recovers its overlap, the Burger law keeps it (§4.3.1)",
         "the paper's test run, overlap left after the load is removed: Burger "
         + by_item["Burger keeps a permanent (inelastic) overlap"]["pcdem"].removesuffix(" left")
         + ", Kelvin-Voigt "
         + by_item["Kelvin-Voigt keeps no permanent overlap"]["pcdem"].removesuffix(" left")
         .replace("-0.00", "0.00"),
         _joint([by_item["Burger keeps a permanent (inelastic) overlap"],
                 by_item["Kelvin-Voigt keeps no permanent overlap"]]), "by construction"),
    ]
    head = ("| what the paper publishes (or takes for granted) | pcdem (docs/paper/report.md) | "
            "verdict | kind |\n|---|---|---|---|\n")
    return "\n" + head + "\n".join(f"| {a} | {b} | {c} | {d} |" for a, b, c, d in rows) + "\n"


QUOTES = {"g022-run": g022_run, "g022-standing": g022_standing,
          "paper-verdicts": paper_verdicts, "mixes-table": mixes_table, "grading": grading,
          "ca-travel": ca_travel, "diagnosis-film": diagnosis_film,
          "facts-table": facts_table, "pores-table": pores_table, "g022-pores": g022_pores}


def render(text: str, paper: Path = PAPER) -> str:
    """``text`` with every quoted passage written from ``paper``."""
    def write(match: re.Match) -> str:
        name = match.group(1)
        if name not in QUOTES:
            raise KeyError(f"unknown quoted passage {name!r}; known: {', '.join(QUOTES)}")
        return f"<!-- quoted:{name} -->{QUOTES[name](paper)}<!-- /quoted -->"

    return PASSAGE.sub(write, text)


def stale(path: Path, paper: Path = PAPER) -> list[str]:
    """The names of the passages of ``path`` that differ from what ``paper`` gives."""
    text = path.read_text(encoding="utf-8")
    now = dict(PASSAGE.findall(text))
    fresh = dict(PASSAGE.findall(render(text, paper)))
    return [name for name in now if now[name] != fresh[name]]


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true", help="only say what is stale")
    args = parser.parse_args(argv)
    bad = []
    for path in FILES:
        names = stale(path)
        if names and not args.check:
            path.write_text(render(path.read_text(encoding="utf-8")), encoding="utf-8")
            print(f"rewrote {path.relative_to(ROOT)}: {', '.join(names)}")
        bad += [f"{path.relative_to(ROOT)}: {n}" for n in names]
    if args.check and bad:
        print("stale quoted passages (run python docs/quoted.py):\n  " + "\n  ".join(bad))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
