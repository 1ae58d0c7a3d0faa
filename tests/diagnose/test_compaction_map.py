"""The specimen-level disagreement map on curves with known gaps: log-stress ensembles, the
held stress past a curve's end, the residual and its noise, the stretches and their words."""

import math

import numpy as np
import pytest

from pcdem_cli.diagnose import compaction_map as cmap
from pcdem_cli.measure.press_curve import StressStrain

STRAIN = np.linspace(0.0, 0.15, 151)


def _curve(scale=1.0, end=0.15, soft_from=None, soft=1.0, rate=2.0, shift=0.0):
    """A compaction-like curve: 0.0127 MPa, exponential rise at ``rate`` (d ln σ/dε) from
    strain ``shift``; ``soft`` multiplies the stress from strain ``soft_from`` on."""
    keep = STRAIN <= end + 1e-12
    e = STRAIN[keep]
    stress = scale * 0.0127e6 * np.exp(rate * np.maximum(e - shift, 0.0))
    if soft_from is not None:
        stress = np.where(e >= soft_from, soft * stress, stress)
    return StressStrain(e, stress, "load")


def test_a_curve_that_ended_early_holds_its_last_stress():
    grid = np.linspace(0.0, 0.15, 16)
    short = _curve(end=0.10)
    values = cmap.on_grid(short, grid)
    last = math.log(short.stress_Pa[-1])
    assert np.allclose(values[grid > 0.10], last)
    assert values[0] == pytest.approx(math.log(0.0127e6))


def test_ensemble_is_the_geometric_mean_with_the_scatter_as_its_error():
    grid = cmap.strain_grid([_curve()], 31)
    ens = cmap.log_ensemble([_curve(0.8), _curve(1.25)], grid)
    assert np.allclose(ens.mean, np.log(0.0127e6) + 2.0 * grid)  # ln 0.8 + ln 1.25 = 0
    sd = np.std([math.log(0.8), math.log(1.25)], ddof=1)
    assert np.allclose(ens.se, sd / math.sqrt(2))
    stated = cmap.log_ensemble([_curve()], grid, stated_error=0.1)
    assert np.allclose(stated.se, math.log1p(0.1))


def test_a_uniformly_softer_model_gives_its_log_ratio_as_the_gap():  # in the low-slope part
    grid = cmap.strain_grid([_curve()], 31)
    measured = cmap.log_ensemble([_curve(0.9), _curve(1.1), _curve(1.0)], grid)
    model = cmap.log_ensemble([_curve(0.63), _curve(0.77), _curve(0.7)], grid)
    res = cmap.residual(measured, model, grid)
    # a low-slope curve (d ln σ/dε = 2) is read up the curve, nearly unweighted
    assert res.gap == pytest.approx(-math.log(0.7) / math.hypot(1.0, 2.0 / cmap.RISE_SLOPE),
                                    rel=1e-9)
    assert res.noise_level > 0.0
    same = cmap.residual(measured, measured, grid)
    assert same.gap == 0.0 and same.score(1) < res.score(1)
    assert res.independent_points == 15  # strain 0.15 / 0.01


def test_only_the_final_stretch_is_systematic_and_said_so():
    grid = cmap.strain_grid([_curve()], 61)
    measured = cmap.log_ensemble([_curve(s) for s in (0.97, 1.0, 1.03)], grid)
    model = cmap.log_ensemble([_curve(s, soft_from=0.10, soft=0.7) for s in (0.98, 1.02)],
                              grid)
    rows = cmap.disagreement_map(cmap.residual(measured, model, grid), "G0.22")
    assert [r["stretch"] for r in rows] == list(cmap.STRETCHES)
    assert [r["systematic"] for r in rows] == [False, False, True]
    (said,) = cmap.describe(rows)
    assert said["description"].startswith("final stretch of G0.22 (strain 0.100-0.150): "
                                          "model 30 % too soft")
    stiff = cmap.disagreement_map(cmap.residual(model, measured, grid), "G0.22")
    assert "too stiff" in cmap.describe(stiff)[0]["description"]


def test_in_the_rise_the_gap_is_read_as_a_strain_shift():
    """A model whose steep rise (d ln σ/dε = 60) comes 0.01 of strain later: the log gap of
    0.6 is read across the curve, 0.6/sqrt(1 + 3²), and said as a strain shift."""
    grid = cmap.strain_grid([_curve()], 151)
    measured = cmap.log_ensemble([_curve(s, rate=60.0) for s in (0.99, 1.01)], grid)
    model = cmap.log_ensemble([_curve(s, rate=60.0, shift=0.01) for s in (0.99, 1.01)], grid)
    res = cmap.residual(measured, model, grid)
    inside = grid > 0.02
    assert np.allclose(res.value[inside], 0.6 / np.sqrt(10.0), rtol=1e-6)
    rows = cmap.disagreement_map(res, "Ca0.29")
    final = rows[-1]
    assert final["reading"] == "strain shift" and final["systematic"]
    assert cmap.sentence(final).endswith("model too soft, its rise 0.009 of strain later than "
                                         "measured")
