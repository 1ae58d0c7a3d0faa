"""The specimen-level diagnosis at reduced size (the small G0.22 specimen of the protocol
tests, a few dozen spheres in a 60 mm mould, a few seconds each), its files and the command's
user errors.

Hidden case: the paste's shear on the mould wall (``wall_adhesion``, S = 1e11 N/m³) in eight
"measured" specimens. In a mould three spheres across nearly every sphere touches the wall, so
the shear holds the bed up and the stress rises tenfold; the diagnosis, not told which effect
is hidden, must name it among the candidates and shrink the held-out gap by more than half.

Within-the-noise case (slow): the model's own paste yield in the "measured" specimens, whose
stress scatters by tens of per cent from seed to seed at this size, so with three specimens
against three the diagnosis must say so and name nothing rather than fit the scatter. The
full-size case is a documented benchmark (docs/diagnose.md)."""

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

from pcdem_cli.config.loader import load_config
from pcdem_cli.diagnose import compaction_map, select
from pcdem_cli.diagnose.compaction import _nothing_left, diagnose_compaction
from pcdem_cli.diagnose.compaction_outputs import write_compaction_diagnosis
from pcdem_cli.diagnose.compaction_trials import check_plan, plan_of
from pcdem_cli.io.compaction_csv import MeasuredSpecimen, read_measured
from pcdem_cli.synth.compaction_model import CompactionRecipe, make_compaction_data, write_processed
from tests.conftest import CONFIGS
from tests.protocols.conftest import SMALL, small_config, with_changes

HIDDEN = {"wall_adhesion": {"shear_base_N_per_m3": 1.0e11}}
CANDIDATES = ["wall_adhesion", "capillary"]
#: the model's own paste yield (configs/base/paper.yaml): nothing hidden but the seeds' scatter
#: (1e5, once hidden here as an effect within the scatter, stands 1.9 × the noise above it with
#: the pour at the step of its contacts: new draws of the small specimens)
OWN_YIELD = {"paste_yield": {"yield_base_N_per_m3": 6.2e4}}  # times K = 1e5


@pytest.fixture(scope="module")
def small_cfg():
    return small_config()


def _measured(cfg, folder, hidden, specimens):
    """"Measured" specimens with ``hidden`` on, written and read back as CSV."""
    recipe = CompactionRecipe(hidden, specimens=specimens, noise_fraction=0.02)
    for seed, curve in zip(recipe.seeds, make_compaction_data(cfg, recipe, 2), strict=True):
        write_processed(curve, folder / f"specimen_{seed}.csv")
    return folder, read_measured(folder)


@pytest.fixture(scope="module")
def measured(small_cfg, tmp_path_factory):
    return _measured(small_cfg, tmp_path_factory.mktemp("measured"), HIDDEN, 8)


def _diagnose(cfg, measured, **kw):
    # the first effect only: a second round re-runs capillary with the wall shear on, whose
    # spring sets a smaller step (+70 s); that round is the slow test below
    return diagnose_compaction(cfg, measured, seeds=2, candidates=CANDIDATES, trials=3,
                               workers=2, max_effects=1, **kw)


@pytest.fixture(scope="module")
def diagnosis(small_cfg, measured, tmp_path_factory):
    return _diagnose(small_cfg, measured[1], out=tmp_path_factory.mktemp("diagnosis"))


def test_the_hidden_wall_shear_is_named_and_the_held_out_gap_shrinks(diagnosis):
    d = diagnosis
    assert [m.name for m in d.measured_fit] == [f"specimen_{s}" for s in (1001, 1003, 1005,
                                                                         1007)]
    assert d.seeds_fit == [1, 2] and d.seeds_heldout == [3, 4]
    assert d.named_effect == "wall_adhesion", d.candidates
    assert d.gap_after <= 0.5 * d.gap_before
    assert d.gap_before > 1.5 * d.noise
    rows = {row["effect"]: row for row in d.candidates}
    assert rows["wall_adhesion"]["decision"] == "named"
    assert rows["capillary"]["decision"].startswith("rejected")
    fitted = rows["wall_adhesion"]["params"]["shear_base_N_per_m3"]
    assert 1e10 < fitted < 1e12  # the hidden 1e11, within the trial grid's resolution
    assert [step["effect"] for step in d.named_effects] == ["wall_adhesion"]
    assert len(d.rounds) == 1  # max_effects=1
    # 2 × 2 seeds for the model as configured, then per candidate 3 trials + at most 2
    # refinements + the held-out half (capillary may stop after its 3 trials: rejected early)
    assert 2 * 2 + 3 * 2 + (3 + 1 + 1) * 2 <= d.simulated_specimens \
        <= 2 * 2 + 2 * (3 + 2 + 1) * 2
    assert d.cost["read_back_specimens"] == 0 and not d.cost["resumed"]
    assert d.cost["estimated_first_round_specimens"] == 2 * 2 + 2 * (3 + 2 + 1) * 2
    assert d.cost["estimated_s"] > 0 and d.cost["measured_s"] > 0


def _outcome(d) -> dict:
    """Everything a diagnosis concludes, its curves as bytes (what its cost does not touch)."""
    curves = {str(k): {half: [c.strain.tobytes() + c.stress_Pa.tobytes() for c in v[half]]
                       for half in v} for k, v in d.curves.items()}
    return {"rounds": d.rounds, "named": d.named_effects, "gaps": (d.gap_before, d.gap_after),
            "count": d.simulated_specimens, "failures": d.failures, "curves": curves}


@pytest.mark.slow
def test_an_interrupted_diagnosis_rerun_ends_as_the_uninterrupted_one(small_cfg, measured,
                                                                       diagnosis, tmp_path):
    """Interrupted after five specimens, then the same call again into the same folder: it
    reads back what was kept and ends bit for bit where the uninterrupted run did."""
    out = tmp_path / "resumed"

    def stop_after_five(line):
        if " specimens done" in line and int(line.split()[1]) >= 5:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        _diagnose(small_cfg, measured[1], out=out, progress=stop_after_five)
    kept = len(list((out / "trials").glob("*/seed_*.json")))
    assert kept >= 5
    d = _diagnose(small_cfg, measured[1], out=out)
    assert d.cost["resumed"] and d.cost["read_back_specimens"] == kept
    assert d.cost["read_back_planned"] == kept  # the first batches' specimens
    assert _outcome(d) == _outcome(diagnosis)


def _residual(gap, noise):
    grid = np.array([0.0, 0.01])
    return compaction_map.Residual(grid, np.full(2, gap), np.full(2, noise), np.zeros(2))


def test_no_later_round_runs_once_the_named_effects_leave_nothing_to_explain():
    """The third rule asks the current model's held-out gap to exceed the floor × the noise:
    at or under it no candidate of a later round could be named, so none is run."""
    floor = select.MIN_GAP_OVER_NOISE
    assert _nothing_left(_residual(1.01 * floor * 0.1, 0.1)) == ""
    why = _nothing_left(_residual(0.99 * floor * 0.1, 0.1))
    assert "no further round" in why and f"{floor:g} × the noise (0.100)" in why


@pytest.mark.slow
def test_forward_selection_tries_the_others_on_what_is_left_and_stops(small_cfg, measured,
                                                                      monkeypatch):
    # the wall shear leaves the small case's held-out gap within the rule's floor, which
    # ends the selection before round 2 (the test above); with no floor round 2 runs
    monkeypatch.setattr(select, "MIN_GAP_OVER_NOISE", 0.0)
    d = diagnose_compaction(small_cfg, measured[1], seeds=2, candidates=CANDIDATES, trials=3,
                            workers=2)
    assert [step["effect"] for step in d.named_effects] == ["wall_adhesion"]
    assert d.stopped == ""
    assert len(d.rounds) == 2 and [r["effect"] for r in d.rounds[1]] == ["capillary"]
    assert d.rounds[1][0]["decision"].startswith("rejected")
    assert d.rounds[1][0]["gap_heldout_before"] == pytest.approx(d.gap_after)
    # two candidates in round 1, one in round 2: each at least its 3 coarse trials (a
    # candidate rejected early stops there), the named one its refinement and held-out half
    assert 2 * 2 + 3 * 3 * 2 + (1 + 1) * 2 <= d.simulated_specimens \
        <= 2 * 2 + 3 * (3 + 2 + 1) * 2


@pytest.mark.slow
def test_the_per_area_paste_model_names_the_hidden_wall_shear_too(tmp_path):
    """The case above on the paste in its own units (configs/models/film_paste.yaml): the
    diagnosis still names the hidden effect on that model (measured: S = 4.2e10, held-out gap
    0.573 -> 0.026; 20 specimens, 45 s on two cores)."""
    cfg = with_changes(load_config(CONFIGS / "variants" / "G022_film.yaml"), SMALL)
    _, specimens = _measured(cfg, tmp_path, HIDDEN, 8)
    d = diagnose_compaction(cfg, specimens, seeds=2, candidates=CANDIDATES, trials=3,
                            workers=2)
    assert [step["effect"] for step in d.named_effects] == ["wall_adhesion"]
    fitted = d.named_effects[0]["params"]["shear_base_N_per_m3"]
    assert 1e10 < fitted < 1e12  # the hidden 1e11 within the trial grid's steps
    assert d.gap_after < 0.2 * d.gap_before


def test_the_files_of_the_diagnosis(diagnosis, tmp_path):
    written = write_compaction_diagnosis(diagnosis, tmp_path, "small.yaml", "measured/")
    for name in written:
        assert (tmp_path / name).stat().st_size > 0
    summary = json.loads((tmp_path / "diagnosis.json").read_text())
    assert summary["named_effect"] == "wall_adhesion"
    assert {"disagreements", "candidates", "gap_before", "gap_after", "named_effects",
            "rounds", "stopped"} <= set(summary)
    assert [s["effect"] for s in summary["named_effects"]] == ["wall_adhesion"]
    assert set(summary["candidates"][0]) >= {"effect", "params", "gap_fit_before",
                                             "gap_fit_after", "gap_heldout_before",
                                             "gap_heldout_after", "score"}
    assert summary["disagreements"], "the missing wall shear shows as systematic regions"
    config = yaml.safe_load((tmp_path / "diagnosed_config.yaml").read_text())
    assert config["extends"] == str(Path("small.yaml").resolve())
    assert set(config["contact"]["effects"]) == {"wall_adhesion"}
    assert "wall_adhesion" in (tmp_path / "report.md").read_text()


@pytest.mark.slow
def test_within_the_specimen_scatter_nothing_is_named(small_cfg, tmp_path):
    _, specimens = _measured(small_cfg, tmp_path, OWN_YIELD, 6)
    d = diagnose_compaction(small_cfg, specimens, seeds=2, candidates=["capillary"], trials=3,
                            workers=2)
    # a few dozen spheres: tens of per cent from seed to seed (0.186 with the settling step,
    # about 0.2 and more before it: the specimens are new draws)
    assert d.noise > 0.1
    assert d.gap_before < 1.5 * d.noise
    assert d.named_effect is None and d.gap_after == d.gap_before
    (row,) = d.candidates
    assert row["effect"] == "capillary" and "within the noise" in row["decision"]


def _pcdem(*args, cwd):
    return subprocess.run([sys.executable, "-m", "pcdem_cli", *args], capture_output=True,
                          text=True, cwd=cwd)


def test_user_errors_are_one_line_with_exit_code_2(measured, tmp_path):
    config = tmp_path / "small.yaml"
    config.write_text(yaml.safe_dump({"extends": str(CONFIGS / "G022.yaml"), **SMALL}))
    one = tmp_path / "one"
    one.mkdir()
    (one / "a.csv").write_text((measured[0] / "specimen_1001.csv").read_text())
    r = _pcdem("diagnose", "compaction", "--config", str(config), "--measured", str(one),
               cwd=tmp_path)
    assert r.returncode == 2 and "at least two measured specimens" in r.stderr
    assert "Traceback" not in r.stderr and len(r.stderr.strip().splitlines()) == 1
    r = _pcdem("diagnose", "compaction", "--config", str(config), "--measured",
               str(measured[0]), "--candidate", "magic", cwd=tmp_path)
    assert r.returncode == 2 and "--candidate 'magic': allowed" in r.stderr
    earlier = tmp_path / "earlier"  # a diagnosis of the same data with another candidate list
    check_plan(earlier, plan_of(small_config(), read_measured(measured[0]), 2, 3, ["capillary"],
                                None))
    r = _pcdem("diagnose", "compaction", "--config", str(config), "--measured",
               str(measured[0]), "--out", str(earlier), "--seeds", "2", "--trials", "3",
               "--candidate", "wall_adhesion", cwd=tmp_path)
    assert r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1, r.stderr
    assert "holds a diagnosis asked with different" in r.stderr and "candidates" in r.stderr
    assert "give another --out" in r.stderr


def test_split_is_alternate_by_name():
    from pcdem_cli.diagnose.compaction import split_measured

    fake = [MeasuredSpecimen(n, "processed", None) for n in ("c", "a", "d", "b")]
    fit, held = split_measured(fake)
    assert [m.name for m in fit] == ["a", "c"] and [m.name for m in held] == ["b", "d"]


@pytest.mark.slow
def test_sigterm_keeps_the_finished_trials_and_says_how_to_continue(measured, tmp_path):
    import signal
    import time

    config = tmp_path / "small.yaml"
    config.write_text(yaml.safe_dump({"extends": str(CONFIGS / "G022.yaml"), **SMALL}))
    out = tmp_path / "out"
    proc = subprocess.Popen([sys.executable, "-m", "pcdem_cli", "diagnose", "compaction",
                             "--config", str(config), "--measured", str(measured[0]),
                             "--out", str(out), "--seeds", "2", "--trials", "3",
                             "--candidate", "capillary", "--workers", "2", "--quiet"],
                            cwd=tmp_path, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True)
    deadline = time.monotonic() + 300
    while not list(out.glob("trials/*/seed_*.json")) and time.monotonic() < deadline:
        time.sleep(0.2)
    proc.send_signal(signal.SIGTERM)
    _, stderr = proc.communicate(timeout=60)
    assert proc.returncode == 143, stderr
    kept = len(list(out.glob("trials/*/seed_*.json")))
    plan, line = stderr.strip().splitlines()  # the plan it printed first, then one line
    assert plan.startswith("[diagnose] cost: ~")
    assert f"interrupted by SIGTERM; the {kept} trial specimens that finished are kept" in line
    assert "run the same command again to continue" in line and kept >= 1
