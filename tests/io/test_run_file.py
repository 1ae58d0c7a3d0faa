"""HDF5 run file: round trip, provenance, interrupted runs stay readable; XDMF index."""

import subprocess
import sys
import textwrap
import xml.etree.ElementTree as ET

import h5py
import numpy as np
import pytest

from pcdem_cli.config import load_config
from pcdem_cli.io.run_file import RunFile, read_provenance, read_series
from pcdem_cli.io.xdmf import write_xdmf
from pcdem_cli.provenance import config_hash
from tests.conftest import CONFIGS


@pytest.fixture
def cfg():
    return load_config(CONFIGS / "G015.yaml")


def _snapshot(n, rng):
    return {
        "positions_m": rng.random((n, 3)),
        "radii_m": rng.random(n),
        "velocities_m_per_s": rng.random((n, 3)),
    }


def test_round_trip_and_provenance(tmp_path, cfg):
    path = tmp_path / "run.h5"
    rng = np.random.default_rng(0)
    with RunFile(path, cfg, seed=7, numerics={"dt_s": 1e-4, "mass_scaling": 100.0}) as run:
        for k in range(300):  # more than one chunk
            run.append("compaction", {"time_s": 0.2 * k, "stress_MPa": 0.01 * k})
        run.snapshot("compaction", 0.0, _snapshot(5, rng))
    series = read_series(path, "compaction")
    np.testing.assert_allclose(series["time_s"], 0.2 * np.arange(300))
    np.testing.assert_allclose(series["stress_MPa"], 0.01 * np.arange(300))
    prov = read_provenance(path)
    assert prov["status"] == "finished" and prov["seed"] == 7
    assert prov["config_sha256"] == config_hash(cfg)
    assert prov["config"]["paste"]["cement_kg_per_m3"] == 215.0
    assert prov["numerics"] == {"dt_s": 1e-4, "mass_scaling": 100.0}
    assert prov["versions"]["pcdem"]


def test_exception_marks_the_run_interrupted(tmp_path, cfg):
    path = tmp_path / "run.h5"
    with pytest.raises(KeyboardInterrupt), RunFile(path, cfg, 1, {}) as run:
        run.append("deposition", {"time_s": 0.0})
        raise KeyboardInterrupt
    assert read_provenance(path)["status"] == "interrupted"
    assert read_series(path, "deposition")["time_s"].tolist() == [0.0]


def _killed_writer(path, flush_every_s, pause_after=None):
    """Run a writer that appends 40 samples (sleeping past the flush interval after sample
    ``pause_after``) and kills itself."""
    script = textwrap.dedent(f"""
        import os, signal, time
        from pcdem_cli.config import load_config
        from pcdem_cli.io.run_file import RunFile
        run = RunFile({str(path)!r}, load_config({str(CONFIGS / "G015.yaml")!r}), 1, {{}},
                      flush_every_s={flush_every_s!r})
        for k in range(40):
            run.append("compaction", {{"time_s": float(k), "force_N": 2.0 * k}})
            if k == {pause_after!r}:
                time.sleep(1.5 * {flush_every_s!r})
        os.kill(os.getpid(), signal.SIGKILL)
    """)
    result = subprocess.run([sys.executable, "-c", script], capture_output=True, timeout=120)
    assert result.returncode == -9
    assert read_provenance(path)["status"] == "running"  # it never said it finished
    return read_series(path, "compaction")


def test_a_killed_writer_leaves_a_readable_file(tmp_path):
    series = _killed_writer(tmp_path / "run.h5", flush_every_s=0.0)  # every sample written
    assert series["time_s"].size == 40 and series["force_N"][-1] == 78.0


def test_a_killed_writer_loses_at_most_the_samples_of_the_last_flush_interval(tmp_path):
    """Buffered: the samples taken before the last write are on disk, the newer ones may not
    be; the ones up to sample 30 were written when sample 31 came after the pause."""
    series = _killed_writer(tmp_path / "run.h5", flush_every_s=0.5, pause_after=30)
    assert 32 <= series["time_s"].size <= 40
    np.testing.assert_array_equal(series["time_s"], np.arange(series["time_s"].size))


def test_buffered_samples_are_written_at_a_snapshot_and_at_close(tmp_path, cfg):
    path = tmp_path / "run.h5"
    with RunFile(path, cfg, 1, {}, flush_every_s=3600.0) as run:
        for k in range(3):
            run.append("rest", {"time_s": float(k)})
        run.snapshot("rest", 2.0, _snapshot(4, np.random.default_rng(1)))
        assert read_series(path, "rest")["time_s"].tolist() == [0.0, 1.0, 2.0]
        run.append("rest", {"time_s": 3.0})
    assert read_series(path, "rest")["time_s"].tolist() == [0.0, 1.0, 2.0, 3.0]


def test_xdmf_points_at_existing_datasets(tmp_path, cfg):
    path = tmp_path / "run.h5"
    rng = np.random.default_rng(1)
    with RunFile(path, cfg, 1, {}) as run:
        for k in range(3):
            run.snapshot("deposition", 0.5 * k, _snapshot(4, rng))
    xmf = tmp_path / "deposition.xmf"
    assert write_xdmf(path, "deposition", xmf) == 3
    root = ET.parse(xmf).getroot()
    grids = root.findall("./Domain/Grid/Grid")
    assert [float(g.find("Time").get("Value")) for g in grids] == [0.0, 0.5, 1.0]
    with h5py.File(path, "r") as h5:
        for item in root.iter("DataItem"):
            name, dataset = item.text.split(":")
            assert name == "run.h5"
            shape = tuple(int(x) for x in item.get("Dimensions").split())
            assert h5[dataset].shape == shape
