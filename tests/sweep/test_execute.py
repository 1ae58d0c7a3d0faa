"""Running a sweep: every variant and seed, a failure isolated, resume after a kill, the Dask
path giving the same tables as local workers, Ctrl-C leaving a sweep that the next run
finishes.

One small sweep (three variants of the small specimen × two seeds, the third variant with a
time step far too large, so it blows up) is run once on two local worker processes; the other
tests rerun copies of its folder.
"""

import csv
import json
import os
import shutil
import signal
import subprocess
import sys
import time

import pytest
import yaml

from pcdem_cli.config import load_config
from pcdem_cli.provenance import config_hash
from pcdem_cli.sweep.execute import FAILED, Pool
from pcdem_cli.sweep.run import VARIANTS, run_sweep
from tests.sweep.conftest import write_sweep

BAD_STEP = {"policy": "fixed", "fixed_s": 2e-2}


@pytest.fixture(scope="module")
def spec_path(small_base, tmp_path_factory):
    spec = {"name": "small sweep", "base": str(small_base), "mode": "zip",
            "axes": {"contact.scaling_K": [1e5, 3e5, 1e5],
                     "numerics.time_step": [{"policy": "auto"}, {"policy": "auto"}, BAD_STEP]},
            "seeds": 2, "metrics": ["specimen_mass_kg", "final_porosity", "max_stress_MPa"]}
    return write_sweep(tmp_path_factory.mktemp("spec"), spec)


@pytest.fixture(scope="module")
def swept(spec_path, tmp_path_factory):
    out = tmp_path_factory.mktemp("sweep") / "out"
    return out, run_sweep(spec_path, out, workers=2, quiet=True)


def rows(out):
    with (out / "sweep.csv").open(encoding="utf-8") as fh:
        return list(csv.DictReader(fh))


def copy_of(out, tmp_path):
    target = tmp_path / "copy"
    shutil.copytree(out, target)
    return target


def summaries(out):
    return sorted(out.glob(f"{VARIANTS}/*/specimens/seed_*/summary.json"))


def test_every_variant_and_seed_has_a_row(swept):
    out, outcome = swept
    assert (outcome.variants, outcome.specimens, outcome.skipped, outcome.ran) == (3, 6, 0, 6)
    table = rows(out)
    assert [(r["point"], r["seed"]) for r in table] == [
        (p, s) for p in ("1", "2", "3") for s in ("1", "2")]
    assert list(table[0])[:5] == ["point", "variant", "contact.scaling_K", "numerics.time_step",
                                  "seed"]


def test_the_blow_up_is_recorded_and_does_not_stop_the_others(swept):
    out, outcome = swept
    table = rows(out)
    assert outcome.failed == 2
    assert [r["status"] for r in table] == ["done"] * 4 + ["failed"] * 2
    for r in table[4:]:
        assert "energy blow-up" in r["error"] and r["final_porosity"] == ""
    for r in table[:4]:
        assert r["error"] == "" and 0.2 < float(r["final_porosity"]) < 0.7
    report = (out / "sweep.md").read_text()
    assert "## Not finished" in report and "seed 2: failed: the run stopped: energy" in report


def test_variant_folders_are_run_folders_named_by_their_config_hash(swept):
    out, _ = swept
    listing = json.loads((out / "sweep.json").read_text())
    for entry in listing["variants"]:
        folder = out / VARIANTS / entry["variant"]
        cfg = load_config(folder / "config.yaml")
        assert config_hash(cfg) == entry["config_sha256"]
        assert entry["variant"] == entry["config_sha256"][:12]
    done = out / VARIANTS / listing["variants"][0]["variant"]
    for name in ("run.h5", "summary.json", "curves.csv", "report.md", "stress_strain.png"):
        assert (done / name).is_file(), name
    summary = json.loads((done / "summary.json").read_text())
    assert summary["seeds"] == [1, 2]
    # named relative to the sweep's folder, which can then be moved or shared
    assert summary["config"] == f"{VARIANTS}/{done.name}/config.yaml"


def test_aggregated_table_is_the_mean_and_sd_over_seeds(swept):
    out, _ = swept
    table = rows(out)
    with (out / "sweep_summary.csv").open(encoding="utf-8") as fh:
        first = next(csv.DictReader(fh))
    masses = [float(r["specimen_mass_kg"]) for r in table[:2]]
    assert float(first["specimen_mass_kg_mean"]) == pytest.approx(sum(masses) / 2)
    assert float(first["specimen_mass_kg_sd"]) == pytest.approx(abs(masses[0] - masses[1])
                                                                 / 2**0.5)
    assert (first["done"], first["failed"]) == ("2", "0")


def test_figures_are_written(swept):
    out, outcome = swept
    for name in ("metrics_contact.scaling_K.png", "curves_contact.scaling_K.png",
                 "metrics_numerics.time_step.png"):
        assert name in outcome.written and (out / name).stat().st_size > 10_000


def test_rerun_skips_what_is_done_and_retries_what_failed(swept, spec_path, tmp_path):
    out = copy_of(swept[0], tmp_path)
    before = {p: p.stat().st_mtime_ns for p in summaries(out)}
    outcome = run_sweep(spec_path, out, workers=2, quiet=True)
    assert (outcome.skipped, outcome.ran, outcome.failed) == (4, 2, 2)
    assert {p: p.stat().st_mtime_ns for p in summaries(out)} == before


def test_rerun_after_a_kill_runs_only_what_was_missing(swept, spec_path, tmp_path):
    out = copy_of(swept[0], tmp_path)
    killed = summaries(out)[0]
    killed.unlink()  # a specimen interrupted before it wrote its summary
    kept = {p: p.stat().st_mtime_ns for p in summaries(out)}
    outcome = run_sweep(spec_path, out, workers=2, quiet=True)
    assert (outcome.skipped, outcome.ran) == (3, 3)  # the killed one and the two failed
    assert killed.is_file()
    assert {p: p.stat().st_mtime_ns for p in summaries(out) if p != killed} == kept
    assert rows(out) == rows(swept[0])


def test_dask_gives_the_same_tables_as_local_workers(swept, spec_path, tmp_path):
    distributed = pytest.importorskip("distributed", reason="dask[distributed] not installed")
    cluster = distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=False,
                                       dashboard_address=None)
    with cluster, distributed.Client(cluster) as client:
        pool = Pool(client.get_executor(pure=False), 1, "in-process Dask cluster")
        outcome = run_sweep(spec_path, tmp_path / "dask", workers=1, quiet=True, pool=pool)
    assert (outcome.ran, outcome.failed) == (6, 2)
    for name in ("sweep.csv", "sweep_summary.csv", "sweep.md"):
        assert (tmp_path / "dask" / name).read_text() == (swept[0] / name).read_text(), name


def test_ctrl_c_stops_the_sweep_and_the_next_run_finishes_it(spec_path, tmp_path):
    out = tmp_path / "interrupted"
    command = [sys.executable, "-m", "pcdem_cli", "sweep", str(spec_path), "--out", str(out),
               "--workers", "1", "--quiet"]
    proc = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            start_new_session=True)
    deadline = time.monotonic() + 120
    while not summaries(out) and time.monotonic() < deadline:
        time.sleep(0.05)
    os.killpg(proc.pid, signal.SIGINT)  # Ctrl-C reaches the whole foreground group
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 130, err
    assert "interrupted by SIGINT:" in err and "run the same command again to continue" in err
    assert "Traceback" not in err
    finished = len(summaries(out))
    assert 1 <= finished < 4
    assert sum(r["status"] == "done" for r in rows(out)) == finished
    outcome = run_sweep(spec_path, out, workers=1, quiet=True)
    assert (outcome.skipped, outcome.ran) == (finished, 6 - finished)
    assert [r["status"] for r in rows(out)] == ["done"] * 4 + [FAILED] * 2


def test_the_variant_config_reproduces_with_pcdem_run(swept):
    out, _ = swept
    folder = next((out / VARIANTS).iterdir())
    data = yaml.safe_load((folder / "config.yaml").read_text())
    assert config_hash(load_config(folder / "config.yaml")) == \
        json.loads((folder / "variant.json").read_text())["config_sha256"]
    assert "extends" not in data  # resolved: the file stands alone


def test_parquet_holds_the_rows_of_sweep_csv_when_pyarrow_is_installed(swept):
    pq = pytest.importorskip("pyarrow.parquet", reason="pyarrow is optional")
    out, outcome = swept
    assert "sweep.parquet" in outcome.written
    table = pq.read_table(out / "sweep.parquet").to_pylist()
    assert [(r["point"], r["seed"], r["status"]) for r in table] == [
        (int(r["point"]), int(r["seed"]), r["status"]) for r in rows(out)]
    assert table[0]["final_porosity"] == pytest.approx(float(rows(out)[0]["final_porosity"]))


def test_a_task_that_succeeds_on_a_rerun_is_not_left_marked_failed(tmp_path):
    from pcdem_cli.sweep.execute import DONE, ERROR_FILE, FAILED, recorded_run

    def fails():
        raise RuntimeError("the first attempt")

    assert recorded_run(tmp_path, fails, task="x") == FAILED
    assert "the first attempt" in (tmp_path / ERROR_FILE).read_text()
    assert recorded_run(tmp_path, lambda: None, task="x") == DONE
    assert not (tmp_path / ERROR_FILE).exists()
