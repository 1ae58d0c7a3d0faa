"""`pcdem paper` on a tiny configuration: every section, the JSON keys, the verdicts in the
report's words, a rerun that runs nothing, an interrupted run with a lost specimen that the
rerun finishes running only it, and one-line errors (exit 2) before anything runs."""

import json
import re
import shutil
from collections import Counter
from concurrent.futures import ThreadPoolExecutor

import pytest

from pcdem_cli.paper.mixes import MIXES
from pcdem_cli.paper.run import PaperInterrupted, makespan_s, run_paper
from pcdem_cli.paper.sections import SECTIONS
from pcdem_cli.paper.sections.deviations import DEVIATIONS
from pcdem_cli.paper.tasks import wide_mixes
from pcdem_cli.paper.verdicts import (
    ASSUMED_FACT,
    BY_CONSTRUCTION,
    CALIBRATED,
    KINDS,
    PREDICTION,
    verdict_row,
)
from pcdem_cli.sweep.execute import Pool
from tests.conftest import ROOT, pcdem_main

MIX_KEYS = {"mass_kg", "initial_porosity", "final_porosity", "strain_at_stop", "n_specimens"}
VERDICT = re.compile(r"^(agrees|not published|not run|passes|differs( by |: ).+|"
                     r"(fails|unresolved): .+)$")


def inline_pool() -> Pool:
    """The tasks in this process, one at a time: the test can narrow the diagnosis."""
    return Pool(ThreadPoolExecutor(max_workers=1), 1, "this process")


@pytest.fixture(scope="module")
def paper(tiny_configs, thin_two_sphere, tmp_path_factory):
    """The quick paper of the tiny mixes; the diagnosis tries one candidate only (the whole
    list is the diagnosis's own tests' business, and costs a minute)."""
    from pcdem_cli.diagnose import shyshko

    out = tmp_path_factory.mktemp("paper") / "out"
    lines = []
    with pytest.MonkeyPatch.context() as mp:
        full = shyshko.diagnose_shyshko
        mp.setattr(shyshko, "diagnose_shyshko",
                   lambda *a, **k: full(*a, **k, candidates=["lubrication"]))
        outcome = run_paper(out, tiny_configs, True, 1, data=thin_two_sphere, quiet=True,
                            pool=inline_pool(), echo=lines.append)
    return out, outcome, lines


def test_every_section_and_the_json_keys(paper):
    out, outcome, lines = paper
    assert outcome.failed == [] and outcome.ran == outcome.tasks == len(MIXES) + 1
    assert lines[0].startswith(f"[paper] {len(MIXES) + 1} of {len(MIXES) + 1} task(s) to run "
                               f"({len(MIXES)} specimen(s), two-sphere calibration and "
                               "diagnosis): estimated ")
    report = (out / "report.md").read_text(encoding="utf-8")
    for k, section in enumerate(SECTIONS, 1):
        assert f"\n## {k}. {section.TITLE}\n" in report
    data = json.loads((out / "paper.json").read_text(encoding="utf-8"))
    assert {"alpha_eq", "r2", "mixes", "verdicts", "versions", "configs"} <= set(data)
    assert set(data["mixes"]) == {f"{m.key} small" for m in MIXES}
    for name, row in data["mixes"].items():
        assert MIX_KEYS <= set(row), name
        assert row["n_specimens"] == 1 and 0.0 < row["final_porosity"] < row["initial_porosity"]
    assert set(data["alpha_eq"]) == set(data["mixes"])
    assert {"paper", "law_alone", "with_named_effects"} <= set(data["r2"])
    assert data["r2"]["paper"]["200"] == 0.975
    assert all(VERDICT.match(v["verdict"]) for v in data["verdicts"]), data["verdicts"]
    # the limestone α_eq agrees with Table 3; the glass ones differ, as Table 3's slip makes them
    by_item = {v["item"]: v["verdict"] for v in data["verdicts"]}
    assert by_item["α_eq Ca029 small"] == "agrees"
    assert by_item["α_eq G022 small"].startswith("differs by -0.00")
    assert by_item["α_eq G022 small with 2640 kg/m³ cores"] == "agrees"
    # every verdict says what it proves; the report's first table counts them by kind
    kinds = {v["item"]: v["kind"] for v in data["verdicts"]}
    assert set(kinds.values()) <= set(KINDS)
    assert kinds["α_eq G022 small"] == BY_CONSTRUCTION
    assert kinds["G022 small: specimen mass (kg)"] == CALIBRATED
    assert kinds["G022 small: pervious at the end (final porosity)"] == ASSUMED_FACT
    assert kinds["Ca029 small: final-stretch slope / first-half slope"] == PREDICTION
    table = report[report.index("| kind "):].split("\n\n")[0].splitlines()[2:]
    total = {row.split("|")[1].strip(): int(row.split("|")[-2]) for row in table}
    assert total == dict(Counter(kinds.values())) and sum(total.values()) == len(kinds)
    assert "agree as predictions" in report and "§7 (the ELM and Fig. 17) is not reproduced" \
        in report
    csv_header = (out / "verdicts.csv").read_text(encoding="utf-8").splitlines()[0]
    assert csv_header == "section,item,paper,pcdem,verdict,kind"
    # the pores: computed in each specimen's task, read back by the section
    assert set(data["pores"]) == {m.key for m in MIXES}
    for m in MIXES:
        assert (out / "mixes" / m.key / "specimens" / "seed_1" / "pores.json").is_file()
        (row,) = data["pores"][m.key]["specimens"]
        assert row["core_converged"] and 0.0 < row["porosity_connected"] <= row["porosity"]
    assert kinds["G022 small: hydraulic conductivity of the central core (mm/s, water 20 °C)"] \
        == PREDICTION
    for figure in ("glass_curves.png", "limestone_mean_curves.png", "laws_fig9.png",
                   "pores_permeability.png"):
        assert (out / "figures" / figure).is_file()
        assert f"figures/{figure}" in report


def test_the_folder_names_its_own_files_relative_to_itself(paper):
    """A paper folder moved or committed elsewhere still names its files: no output carries
    the folder's absolute path."""
    out, _, _ = paper
    for mix in MIXES:
        for summary in (out / "mixes" / mix.key / "summary.json",
                        out / "mixes" / mix.key / "specimens" / "seed_1" / "summary.json"):
            assert json.loads(summary.read_text(encoding="utf-8"))["config"] \
                == f"mixes/{mix.key}/config.yaml"
    with_effects = json.loads((out / "two_sphere" / "calibration_with_effects"
                               / "calibration.json").read_text(encoding="utf-8"))
    assert with_effects["effects_file"] == "two_sphere/diagnosis/diagnosed_contact.yaml"
    plain = json.loads((out / "two_sphere" / "calibration" / "calibration.json")
                       .read_text(encoding="utf-8"))
    assert with_effects["data"] == plain["data"]  # the data's label, not the effects file
    texts = [p for p in out.rglob("*") if p.suffix in {".json", ".md", ".yaml", ".csv"}]
    assert texts and not [p for p in texts if str(out.resolve()) in p.read_text("utf-8")]


def test_a_rerun_runs_nothing_and_writes_the_same_verdicts(paper, tiny_configs,
                                                           thin_two_sphere):
    out, _, _ = paper
    before = json.loads((out / "paper.json").read_text(encoding="utf-8"))["verdicts"]
    again = run_paper(out, tiny_configs, True, 1, data=thin_two_sphere, quiet=True,
                      pool=inline_pool(), echo=lambda line: None)
    assert (again.ran, again.skipped) == (0, len(MIXES) + 1)
    assert json.loads((out / "paper.json").read_text(encoding="utf-8"))["verdicts"] == before


class _Interrupting:
    """An executor whose first task is interrupted (Ctrl-C while it is submitted)."""

    def submit(self, fn, *args):
        raise KeyboardInterrupt


def test_an_interrupted_run_says_what_is_kept_and_a_rerun_finishes_it(paper, tiny_configs,
                                                                      thin_two_sphere,
                                                                      tmp_path):
    out = tmp_path / "copy"
    shutil.copytree(paper[0], out)
    (out / "mixes" / "G015" / "specimens" / "seed_1" / "summary.json").unlink()  # a lost one
    kept = (out / "two_sphere" / "diagnosis" / "diagnosis.json").stat().st_mtime_ns
    with pytest.raises(PaperInterrupted) as stop:
        run_paper(out, tiny_configs, True, 1, data=thin_two_sphere, quiet=True,
                  pool=Pool(_Interrupting(), 1, "interrupting"), echo=lambda line: None)
    assert (stop.value.done, stop.value.total) == (len(MIXES), len(MIXES) + 1)
    assert str(stop.value) == (f"interrupted by SIGINT: {len(MIXES)} of {len(MIXES) + 1} "
                               "tasks finished (each in its folder); run the same command "
                               "again to finish the rest")
    again = run_paper(out, tiny_configs, True, 1, data=thin_two_sphere, quiet=True,
                      pool=inline_pool(), echo=lambda line: None)
    assert (again.ran, again.skipped, again.failed) == (1, len(MIXES), [])
    assert (out / "two_sphere" / "diagnosis" / "diagnosis.json").stat().st_mtime_ns == kept
    assert "G015 small" in json.loads((out / "paper.json").read_text())["mixes"]


def test_a_folder_of_another_mode_data_or_configs_exits_2(paper, tiny_configs, thin_two_sphere,
                                                         tmp_path, monkeypatch, capsys):
    out = paper[0]
    before = (out / "paper_run.json").read_text()
    code, _, err = pcdem_main(monkeypatch, capsys, "paper", "--out", out, "--configs",
                              tiny_configs, "--two-sphere-data", thin_two_sphere, "--quiet")
    assert code == 2 and err == [f"{out}: holds --quick; rerun it the same way to finish it, "
                                 "or give another --out"]
    code, _, err = pcdem_main(monkeypatch, capsys, "paper", "--quick", "--out", out,
                              "--configs", tiny_configs, "--quiet")
    assert code == 2 and err == [f"{out}: was run on the two-sphere data "
                                 f"{thin_two_sphere.resolve()}; give the same "
                                 "--two-sphere-data, or another --out"]
    changed = tmp_path / "configs"
    shutil.copytree(tiny_configs, changed)
    path = changed / "G020.yaml"
    path.write_text(path.read_text() + "contact: {scaling_K: 2.0e5}\n")
    code, _, err = pcdem_main(monkeypatch, capsys, "paper", "--quick", "--out", out,
                              "--configs", changed, "--two-sphere-data", thin_two_sphere)
    assert code == 2 and err == [f"{out}: the config of G020 changed since this folder was run "
                                 "(config sha256 differs); give another --out, or delete "
                                 f"{out / 'mixes' / 'G020'} to rerun that mix"]
    code, _, err = pcdem_main(monkeypatch, capsys, "paper", "--quick", "--out", out,
                              "--two-sphere-data", "/nonexistent.csv")
    assert code == 2 and err == ["--two-sphere-data /nonexistent.csv: not found (a two-sphere "
                                 "CSV or a folder of them)"]
    assert (out / "paper_run.json").read_text() == before  # nothing was run or rewritten


def test_a_missing_mix_config_exits_2_before_anything_runs(tmp_path, monkeypatch, capsys):
    out = tmp_path / "out"
    code, _, err = pcdem_main(monkeypatch, capsys, "paper", "--quick", "--out", out,
                              "--configs", tmp_path)
    assert code == 2 and len(err) == 1
    assert err[0].startswith(f"{tmp_path / 'G015.yaml'}: not found; pcdem paper reads the six")
    assert not out.exists()


def test_every_deviation_names_tests_that_exist():
    for d in DEVIATIONS:
        assert d.tests, d.what
        for node in d.tests:
            path, name = node.split("::")
            text = (ROOT / path).read_text(encoding="utf-8")
            assert re.search(rf"^def {name}\(", text, re.M), node


@pytest.mark.parametrize(("costs", "slots", "expected"), [
    ([5.0, 1.0, 1.0, 1.0], 2, 5.0),  # the long one alone on a core
    ([3.0, 3.0, 2.0, 2.0, 2.0], 2, 7.0),  # longest first: 3+2+2 | 3+2
    ([1.0, 2.0], 1, 3.0),
    ([], 4, 0.0),
])
def test_the_estimate_starts_the_longest_first(costs, slots, expected):
    assert makespan_s(costs, slots) == pytest.approx(expected)


def test_a_specimen_longer_than_a_workers_share_takes_every_core():
    cost = {"Ca029": 800.0, "Cb029": 160.0, "G022": 60.0}
    one = {k: 1 for k in cost}
    assert wide_mixes(cost, one, 2) == {"Ca029"}  # 800 > 1020 / 2
    assert wide_mixes(cost, {**one, "G022": 20}, 2) == set()  # 800 < 2160 / 2
    assert wide_mixes(cost, one, 1) == set()


def test_the_kind_table_counts_each_kind_by_verdict_class():
    from pcdem_cli.paper.report import kind_table

    rows = [verdict_row("s", "a", "1", "1", "agrees", PREDICTION),
            verdict_row("s", "b", "1", "2", "differs by +1", PREDICTION),
            verdict_row("s", "c", "1", "1", "agrees", CALIBRATED),
            verdict_row("s", "d", "–", "1", "not published", PREDICTION)]
    assert kind_table(rows) == [
        {"kind": PREDICTION, "agrees": 1, "differs": 1, "not published": 1, "total": 3},
        {"kind": CALIBRATED, "agrees": 1, "differs": 0, "not published": 0, "total": 1}]
    with pytest.raises(ValueError, match="verdict kind 'guess'"):
        verdict_row("s", "e", "1", "1", "agrees", "guess")


def test_the_numerics_verdict_passes_fails_or_says_one_specimen_cannot_tell():
    from pcdem_cli.paper.sections.numerics import numerics_verdict
    from pcdem_cli.protocols.specimen.convergence import RESOLVE_FACTOR

    def conv(largest, control):
        return {"largest_change": largest, "control_change": control, "tolerance": 0.05,
                "passed": largest < 0.05}

    assert numerics_verdict(conv(0.03, 0.2)) == "passes"
    assert numerics_verdict(conv(0.351, 0.23)).startswith("unresolved: above 0.05")
    assert numerics_verdict(conv(RESOLVE_FACTOR * 0.1 + 0.01, 0.1)).startswith(
        "fails: 0.31 above 0.05")
