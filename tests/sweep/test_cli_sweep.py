"""`pcdem sweep` as a user runs it: the dry run, one-line errors with exit code 2 before
anything runs, and a run on a local Dask cluster."""

import csv

import pytest
from typer.testing import CliRunner

from pcdem_cli import cli
from tests.conftest import pcdem_main
from tests.sweep.conftest import write_sweep


def test_dry_run_lists_the_variants_and_their_cost_and_runs_nothing(small_base, tmp_path):
    spec = write_sweep(tmp_path, {"base": str(small_base),
                                  "axes": {"contact.scaling_K": [1e4, 1e5, 1e6]}, "seeds": 3})
    out = tmp_path / "out"
    result = CliRunner().invoke(cli.app, ["sweep", str(spec), "--dry-run", "--out", str(out),
                                          "--workers", "2"])
    assert result.exit_code == 0, result.output
    lines = result.output.splitlines()
    assert lines[0].startswith("| point | variant")
    assert sum(line.startswith("|") for line in lines) == 5  # header, rule, three variants
    assert "contact.scaling_K = 1e+06" in result.output
    assert "3 variant(s) × 3 seed(s); estimated" in lines[-1]
    assert not out.exists()


def test_a_bad_point_exits_2_with_one_line_before_anything_runs(small_base, tmp_path,
                                                                monkeypatch, capsys):
    spec = write_sweep(tmp_path, {"base": str(small_base),
                                  "axes": {"contact.tangential.layer_friction": [0.5, -1.0]}})
    out = tmp_path / "out"
    code, _, err = pcdem_main(monkeypatch, capsys, "sweep", spec, "--out", out)
    assert code == 2
    assert err == [f"{spec}: point 2 (contact.tangential.layer_friction = -1): "
                   "contact.tangential.layer_friction = -1.0: Input should be greater than or "
                   "equal to 0"]
    assert not out.exists()


def test_an_unknown_key_in_the_sweep_file_exits_2(small_base, tmp_path, monkeypatch, capsys):
    spec = write_sweep(tmp_path, {"base": str(small_base), "axis": {"contact.scaling_K": [1]}})
    code, _, err = pcdem_main(monkeypatch, capsys, "sweep", spec, "--dry-run")
    assert code == 2
    assert f"{spec}: line 2: axis: unknown key; allowed here: name, description, base, axes, " \
        "mode, samples, sample_seed, seeds, metrics" in err
    assert f"{spec}: axes: required field is missing" in err


def test_a_local_dask_cluster_runs_the_sweep(small_base, tmp_path):
    pytest.importorskip("distributed", reason="dask[distributed] not installed")
    spec = write_sweep(tmp_path, {"base": str(small_base),
                                  "axes": {"contact.scaling_K": [1e5]}, "seeds": 1})
    out = tmp_path / "out"
    result = CliRunner().invoke(cli.app, ["sweep", str(spec), "--out", str(out), "--dask",
                                          "local", "--workers", "1", "--quiet"])
    assert result.exit_code == 0, result.output
    assert "1 variant(s), 1 specimen(s): 0 already finished, 1 run" in result.output
    with (out / "sweep.csv").open(encoding="utf-8") as fh:
        assert [r["status"] for r in csv.DictReader(fh)] == ["done"]
