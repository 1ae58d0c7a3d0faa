"""Calibration: parameters recovered from data the law itself made; the command's outputs."""

import json
import math
import subprocess
import sys

import numpy as np
import pytest
import yaml

from pcdem_cli.calibrate.burger_fit import NAMES, fit_curve, model_force, r_squared
from pcdem_cli.calibrate.shyshko import TABLE2, calibrate_shyshko
from pcdem_cli.calibrate.two_sphere_setup import TwoSphereSetup
from pcdem_cli.config.contact import ContactConfig
from pcdem_cli.data import shyshko_reference_csv
from pcdem_cli.errors import UserError
from pcdem_cli.io.two_sphere_csv import TwoSphereCurve, TwoSphereData, read_two_sphere
from pcdem_cli.laws import burger

SETUP = TwoSphereSetup()
TEMPLATE = burger.pack(ContactConfig(scaling_K=1.0))


def _synthetic(params, speed=200.0, noise=0.01, seed=3, setup=SETUP):
    """A curve made by the Burger law on the reference protocol, plus Gaussian noise."""
    ref = read_two_sphere(shyshko_reference_csv()).curves[speed]
    clean = model_force(params, ref, setup, TEMPLATE)
    rng = np.random.default_rng(seed)
    noisy = clean + rng.normal(0.0, noise * np.abs(clean).max(), clean.size)
    return TwoSphereCurve(speed, ref.time_s, ref.separation_m, noisy)


@pytest.mark.parametrize("layers, unseen", [
    # the record reaches s = 3 mm, past the layers' edge (u = 0 at 2.35 mm): the law's
    # rupture at u_β < 0 (Table 2's β > 0.8) is in it
    ("volume", ("psi", "alpha")),
    # the layers part where the record ends (u = 0 at 3 mm): u_β < 0 lies beyond it, so β
    # leaves no trace either
    pytest.param("rupture", ("psi", "alpha", "beta"), marks=pytest.mark.slow),
])
def test_table2_parameters_are_recovered_within_their_uncertainty(layers, unseen):
    setup = TwoSphereSetup(layers=layers)
    curve = _synthetic(TABLE2, setup=setup)
    start = {**TABLE2, **{n: 3.0 * TABLE2[n] for n in NAMES[3:]}}  # start far from the truth
    fit = fit_curve(curve, setup, TEMPLATE, start, starts=12, seed=1)
    assert fit.r2 >= r_squared(model_force(TABLE2, curve, setup, TEMPLATE), curve.force_N) - 1e-4
    determined = [n for n in NAMES if math.isfinite(fit.std_error[n])]
    # with Table 2 the tension peaks below ψ·F_c,max, so ψ leaves no trace in the data; and
    # the unloading recovers at least the Maxwell spring's elastic part, so an α below that
    # share (Table 2: 0) changes nothing either: the fit must say so rather than report them
    assert determined == [n for n in NAMES if n not in unseen]
    for name in determined:
        assert abs(fit.params[name] - TABLE2[name]) <= 3.0 * fit.std_error[name] + 1e-3, name


def test_unknown_fit_speed_is_a_user_error():
    data = read_two_sphere(shyshko_reference_csv())
    with pytest.raises(UserError, match="--fit-speed 150 mm/min is not in the data"):
        calibrate_shyshko(data, fit_speed=150.0)


def test_calibration_of_its_own_output_is_deterministic():
    curve = _synthetic(TABLE2, noise=0.02)
    data = TwoSphereData({200.0: curve}, "synthetic")
    a = calibrate_shyshko(data, starts=4, seed=5)
    b = calibrate_shyshko(data, starts=4, seed=5)
    assert a.fit.params == b.fit.params and a.r2 == b.r2


def test_command_writes_every_output(tmp_path):
    result = subprocess.run(
        [sys.executable, "-m", "pcdem_cli", "calibrate", "shyshko", "--out", str(tmp_path),
         "--starts", "6"],
        capture_output=True, text=True, timeout=300,
    )  # fmt: skip
    assert result.returncode == 0, result.stderr
    summary = json.loads((tmp_path / "calibration.json").read_text())
    assert set(summary["params"]) == set(NAMES)
    assert set(summary["r2"]) == {"200", "100", "50", "20", "10"}
    assert summary["fit_speed_mm_per_min"] == 200.0 and summary["data"] == "reference"
    assert summary["paper_r2"]["200"] == 0.975
    assert summary["paper_params"]["beta"] == 1.333
    block = yaml.safe_load((tmp_path / "calibrated.yaml").read_text())
    assert block["contact"]["burger"]["beta"] == pytest.approx(summary["params"]["beta"], rel=1e-5)
    ContactConfig.model_validate(block["contact"])  # ready to extend from a mix config
    for name in ("report.md", "params.csv", "r2.csv", "branch_gaps.csv"):
        assert (tmp_path / name).stat().st_size > 100
    for name in ("curves.png", "r2.png"):
        assert (tmp_path / name).stat().st_size > 20_000


def test_one_start_is_the_given_start_alone():
    # --starts 1 (allowed by the commands) used to end in scipy's "zero-size array" error
    from pcdem_cli.calibrate.burger_fit import start_points, to_vector

    points = start_points(TABLE2, 1)
    assert len(points) == 1
    np.testing.assert_allclose(points[0], to_vector(TABLE2))
    assert len(start_points(TABLE2, 4)) == 4


def test_more_starts_than_the_default_extend_its_set():
    """Nested beyond the default 16: a longer multi-start keeps every start of a shorter one,
    so its best cost cannot be worse; up to 16 the points are the hypercube of their count."""
    from scipy.stats import qmc

    from pcdem_cli.calibrate.burger_fit import BLOCK, LOWER, NAMES, UPPER, start_points

    sixteen = np.array(start_points(TABLE2, BLOCK + 1, seed=3))
    own = qmc.scale(qmc.LatinHypercube(len(NAMES), seed=3).random(BLOCK), LOWER, UPPER)
    np.testing.assert_array_equal(sixteen[1:], own)
    for shorter, longer in ((16, 20), (20, 32), (32, 48), (48, 97)):
        a = np.array(start_points(TABLE2, shorter, seed=3))
        b = np.array(start_points(TABLE2, longer, seed=3))
        assert len(b) == longer
        np.testing.assert_array_equal(b[:shorter], a)
    wide = np.array(start_points(TABLE2, 97, seed=3))[1:]
    assert np.all(wide >= LOWER) and np.all(wide <= UPPER)
    assert len(np.unique(wide, axis=0)) == 96  # each added hypercube is a new one
