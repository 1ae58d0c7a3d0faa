"""`pcdem synth shyshko --effect`, `pcdem diagnose shyshko` and `pcdem calibrate shyshko
--effects` as a user runs them."""

import json

import pytest
import yaml
from typer.testing import CliRunner

from pcdem_cli import cli
from pcdem_cli.calibrate.two_sphere_setup import TwoSphereSetup
from pcdem_cli.config.contact import ContactConfig
from pcdem_cli.io.two_sphere_csv import read_two_sphere
from pcdem_cli.synth.shyshko_reference import ReferenceRecipe, make_reference
from pcdem_cli.synth.two_sphere_model import ModelRecipe, make_model_data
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
    # three candidates keep it short; the full library is the matrix of test_shyshko_diagnosis
    result = runner.invoke(cli.app, ["diagnose", "shyshko", "--data", str(root / "data"),
                                     "--out", str(root / "out"), "--starts", "4",
                                     "--candidate", "capillary", "--candidate", "paste_yield",
                                     "--candidate", "normal_dashpot"])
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
                 "candidates.csv", "disagreement.csv"):
        assert (out / name).stat().st_size > 500, name
    assert (out / "named_effects.csv").read_text().splitlines()[1].startswith("1,capillary,")
    assert "1. **capillary** (surface_tension_N_per_m = " in (out / "report.md").read_text()


def test_the_diagnosed_contact_block_is_a_valid_config_with_the_effect_on(diagnosed):
    _, out = diagnosed
    block = yaml.safe_load((out / "diagnosed_contact.yaml").read_text())["contact"]
    contact = ContactConfig.model_validate(block)
    gamma = contact.effects["capillary"].surface_tension_N_per_m
    assert gamma == pytest.approx(1e-3, rel=0.1)


def test_calibration_with_the_diagnosed_effects_fits_them_with_the_law(diagnosed):
    _, out = diagnosed
    runner = CliRunner()
    result = runner.invoke(cli.app, [
        "calibrate", "shyshko", "--data", str(out.parent / "data"), "--out",
        str(out.parent / "cal"), "--starts", "2", "--effects",
        str(out / "diagnosed_contact.yaml"), "--refit-effects"])  # fmt: skip
    assert result.exit_code == 0, result.output
    summary = json.loads((out.parent / "cal" / "calibration.json").read_text())
    assert set(summary["effects"]) == {"capillary"} and summary["effects_refitted"]
    gamma = summary["effects"]["capillary"]["surface_tension_N_per_m"]
    assert gamma == pytest.approx(1e-3, rel=0.1)  # the hidden value, fitted at 200 mm/min
    for speed, r2 in summary["r2_with_effects"].items():
        assert r2 > summary["r2"][speed], speed  # the law alone misses the pull
    assert "r2_with_effects" in (out.parent / "cal" / "r2.csv").read_text()
    assert "With the named effects" in (out.parent / "cal" / "report.md").read_text()


#: the diagnosis of the shipped reference on 200 + 10 mm/min (docs/paper/two_sphere/diagnosis),
#: to three figures
REFERENCE_DIAGNOSIS = """contact:
  burger: {alpha: 1.0e-10, beta: 1.02, psi: 0.699, kelvin_stiffness_base_N_per_m4: 9.77e7,
           kelvin_viscosity_base_N_s_per_m4: 2.67e7, maxwell_stiffness_base_N_per_m4: 8.20e11,
           maxwell_viscosity_base_N_s_per_m4: 1.15e7}
  effects:
    lubrication: {viscosity_Pa_s: 2.55, min_gap_m: 3.86e-5}
    film_yield: {yield_stress_Pa: 31.5, yield_displacement_m: 4.62e-6}
"""


def test_the_law_calibrated_with_the_diagnosed_films_held_predicts_the_slow_speeds(tmp_path):
    """The films as the diagnosis fitted them on 200 + 10 mm/min, the law refitted on 200
    alone: every speed at R² ≥ 0.95. Fitted too on the one speed (``--refit-effects``), from
    these values the films move to another valley of the same speed's cost, which predicts
    10 mm/min at R² 0.71 (measured): one speed does not pin the yield against the viscosity."""
    path = tmp_path / "effects.yaml"
    path.write_text(REFERENCE_DIAGNOSIS)
    held = tmp_path / "held"
    result = CliRunner().invoke(cli.app, ["calibrate", "shyshko", "--effects", str(path),
                                          "--out", str(held)])
    assert result.exit_code == 0, result.output
    summary = json.loads((held / "calibration.json").read_text())
    assert not summary["effects_refitted"]
    assert summary["effects"]["film_yield"]["yield_stress_Pa"] == 31.5
    assert min(summary["r2_with_effects"].values()) >= 0.95, summary["r2_with_effects"]
    assert "held at the file's values" in (held / "report.md").read_text()


def _effects_file(tmp_path, text):
    path = tmp_path / "effects.yaml"
    path.write_text(text)
    return ["calibrate", "shyshko", "--effects", str(path)]


@pytest.mark.parametrize("text, message", [
    ("contact:\n  effects:\n    glue: {}\n", "contact.effects.glue: unknown effect; allowed: "),
    ("effects:\n  wall_adhesion: {shear_base_N_per_m3: 1.0}\n",
     "effects.wall_adhesion: does not apply to the two-sphere test"),
    ("effects:\n  lubrication: {viscosity_Pa_s: -1.0}\n",
     "effects.lubrication.viscosity_Pa_s: Input should be greater than 0"),
    ("contact:\n  burger: {}\n", "contact.effects: expected a mapping of effects"),
    ("contact:\n  burger: {beta: abc}\n  effects: {capillary: {surface_tension_N_per_m: 0.01}}\n",
     "contact.burger.beta: Input should be a valid number"),
])
def test_bad_effects_files_exit_2_with_one_line(monkeypatch, capsys, tmp_path, text, message):
    code, _, err = pcdem_main(monkeypatch, capsys, *_effects_file(tmp_path, text), "--out",
                              tmp_path / "x")
    assert code == 2
    assert len(err) == 1 and message in err[0], err


@pytest.mark.parametrize("args, message", [
    (["synth", "shyshko", "--effect", "glue=1"], "--effect 'glue=1': unknown effect 'glue'"),
    (["synth", "shyshko", "--effect", "capillary=-1"],
     "--effect: capillary.surface_tension_N_per_m: Input should be greater than 0"),
    (["synth", "shyshko", "--effect", "capillary"], "expected NAME=VALUE"),
    (["synth", "shyshko", "--meniscus", "0.05", "--model", "pcdem"],
     "--meniscus is the squeeze-flow model's"),
    (["synth", "shyshko", "--flow-index", "0.5", "--model", "pcdem"],
     "--flow-index, --consistency and --yield-stress are the squeeze-flow model's"),
    (["synth", "shyshko", "--effect", "capillary.contact_angle_rad=2"],
     "contact_angle_rad: Input should be less than"),
    (["diagnose", "shyshko", "--fit-speed", "33"], "--fit-speed 33 not in the data"),
    (["diagnose", "shyshko", "--candidate", "glue"], "--candidate 'glue': allowed "),
    (["diagnose", "shyshko", "--layers", "half"], "--layers 'half': allowed volume, rupture"),
    (["calibrate", "shyshko", "--layers", "half"], "--layers 'half': allowed volume, rupture"),
    (["synth", "shyshko", "--model", "pcdem", "--layers", "half"],
     "--layers 'half': allowed volume, rupture"),
    (["synth", "shyshko", "--layers", "rupture"], "--layers is pcdem's mapping of the test"),
])
def test_user_mistakes_exit_2_with_one_line(monkeypatch, capsys, tmp_path, args, message):
    code, _, err = pcdem_main(monkeypatch, capsys, *args, "--out", tmp_path / "x")
    assert code == 2
    assert len(err) == 1 and message in err[0], err


def test_pcdem_s_own_data_are_the_law_on_the_mapping_asked_for(tmp_path):
    """``--layers rupture`` makes the data a diagnosis with ``--layers rupture`` fits: the law
    and the effect on that mapping (its thicker layers and the films held to the bridge), not
    the default one's."""
    runner = CliRunner()
    args = ["synth", "shyshko", "--effect", "film_yield=0.3", "--seed", "4", "--noise", "0"]
    recipe = ModelRecipe(effects={"film_yield": {"yield_stress_Pa": 0.3}}, noise_fraction=0.0,
                         seed=4)
    histories = make_reference(ReferenceRecipe())
    written = {}
    for layers in ("volume", "rupture"):
        out = tmp_path / layers
        result = runner.invoke(cli.app, [*args, "--layers", layers, "--out", str(out)])
        assert result.exit_code == 0, result.output
        assert json.loads((out / "recipe.json").read_text())["setup"]["layers"] == layers
        written[layers] = read_two_sphere(out / "shyshko_reference.csv")
        expected = make_model_data(recipe, histories, TwoSphereSetup(layers=layers))
        for speed in expected.speeds():
            assert written[layers].curves[speed].force_N == pytest.approx(
                expected.curves[speed].force_N, rel=1e-6, abs=1e-9), (layers, speed)
    thin, thick = (abs(written[m].curves[200.0].force_N).max() for m in ("volume", "rupture"))
    assert thick > 1.05 * thin  # the mappings differ
