"""`pcdem synth shyshko --effect` and `pcdem diagnose shyshko` as a user runs them."""

import json

import pytest
import yaml
from typer.testing import CliRunner

from pcdem_cli import cli
from pcdem_cli.config.contact import ContactConfig
from tests.conftest import pcdem_main

KEYS = {"disagreements", "candidates", "named_effect", "named_effects", "gap_before",
        "gap_after", "r2_before", "r2_after"}
STEP_KEYS = {"effect", "params", "gap_fit_before", "gap_fit_after", "gap_heldout_before",
             "gap_heldout_after", "delta_bic"}
CANDIDATE_KEYS = {"effect", "params", "gap_fit_before", "gap_fit_after", "gap_heldout_before",
                  "gap_heldout_after", "score"}


@pytest.fixture(scope="module")
def diagnosed(tmp_path_factory):
    root = tmp_path_factory.mktemp("diagnose")
    runner = CliRunner()
    synth = runner.invoke(cli.app, ["synth", "shyshko", "--effect", "capillary=1e-3",
                                    "--out", str(root / "data"), "--seed", "4"])
    assert synth.exit_code == 0, synth.output
    result = runner.invoke(cli.app, ["diagnose", "shyshko", "--data", str(root / "data"),
                                     "--out", str(root / "out"), "--starts", "4"])
    return result, root / "out"


def test_diagnose_writes_the_documented_outputs(diagnosed):
    result, out = diagnosed
    assert result.exit_code == 0, result.output
    assert "named effects: capillary (" in result.output
    summary = json.loads((out / "diagnosis.json").read_text())
    assert KEYS <= set(summary) and summary["named_effect"] == "capillary"
    assert all(CANDIDATE_KEYS <= set(c) for c in summary["candidates"])
    assert [s["effect"] for s in summary["named_effects"]] == ["capillary"]
    assert STEP_KEYS <= set(summary["named_effects"][0])
    assert set(summary["r2_before"]) == set(summary["r2_after"]) == {"200", "100", "50", "20",
                                                                      "10"}
    assert all("description" in x for x in summary["disagreements"])
    for name in ("residual_map.png", "candidates.png", "curves.png", "report.md",
                 "candidates.csv", "named_effects.csv", "disagreement.csv"):
        assert (out / name).stat().st_size > 500, name
    assert "1. **capillary** (surface_tension_N_per_m = " in (out / "report.md").read_text()


def test_the_diagnosed_contact_block_is_a_valid_config_with_the_effect_on(diagnosed):
    _, out = diagnosed
    block = yaml.safe_load((out / "diagnosed_contact.yaml").read_text())["contact"]
    contact = ContactConfig.model_validate(block)
    gamma = contact.effects["capillary"].surface_tension_N_per_m
    assert gamma == pytest.approx(1e-3, rel=0.1)


@pytest.mark.parametrize("args, message", [
    (["synth", "shyshko", "--effect", "glue=1"], "--effect 'glue=1': unknown effect 'glue'"),
    (["synth", "shyshko", "--effect", "capillary=-1"],
     "--effect: capillary.surface_tension_N_per_m: Input should be greater than 0"),
    (["synth", "shyshko", "--effect", "capillary"], "expected NAME=VALUE"),
    (["diagnose", "shyshko", "--fit-speed", "33"], "--fit-speed 33 not in the data"),
])
def test_user_mistakes_exit_2_with_one_line(monkeypatch, capsys, tmp_path, args, message):
    code, _, err = pcdem_main(monkeypatch, capsys, *args, "--out", tmp_path / "x")
    assert code == 2
    assert len(err) == 1 and message in err[0], err
