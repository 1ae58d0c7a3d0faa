"""Squeeze-flow bridge model against direct numerical integration of its pressure field."""

import math

import numpy as np
import pytest
from scipy.integrate import quad

from pcdem_cli.synth import squeeze_flow as sf
from pcdem_cli.synth.shyshko_reference import ReferenceRecipe, clean_curve, make_reference

R, V, MU, TAU = 5e-3, 27e-9, 4.9, 42.0


def _gap(s, h):
    return h + s * s / R


def _pressure_force(h, dp_ds):
    """∫ 2πs p(s) ds with p(s) = ∫ₛᵃ dp_ds(σ) dσ: nested quadrature, no closed form used."""
    a = sf.wetted_radius(h, R, V)

    def pressure(s):
        return quad(dp_ds, s, a, epsabs=0, epsrel=1e-11)[0]

    return quad(lambda s: 2 * math.pi * s * pressure(s), 0, a, epsabs=0, epsrel=1e-10, limit=200)[0]


@pytest.mark.parametrize("h", [2e-5, 2e-4, 1e-3, 2.5e-3])
def test_wetted_radius_holds_the_bridge_volume(h):
    a = sf.wetted_radius(h, R, V)
    volume = quad(lambda s: 2 * math.pi * s * _gap(s, h), 0, a)[0]
    assert volume == pytest.approx(V, rel=1e-12)


@pytest.mark.parametrize("h", [5e-5, 5e-4, 2e-3])
def test_viscous_force_is_the_integrated_reynolds_pressure(h):
    v = 1e-3
    numeric = _pressure_force(h, lambda s: 6 * MU * v * s / _gap(s, h) ** 3)
    assert sf.viscous_force(h, v, R, V, MU) == pytest.approx(numeric, rel=1e-8)


def test_viscous_force_tends_to_reynolds_for_a_flooded_gap():
    h, v = 1e-4, 1e-3
    reynolds = 6 * math.pi * MU * (R / 2) ** 2 * v / h
    assert sf.viscous_force(h, v, R, 1.0, MU) == pytest.approx(reynolds, rel=1e-4)


@pytest.mark.parametrize("h", [5e-5, 5e-4, 2e-3])
def test_plastic_force_is_the_integrated_yield_pressure(h):
    numeric = _pressure_force(h, lambda s: 2 * TAU / _gap(s, h))
    assert sf.plastic_force(h, R, V, TAU) == pytest.approx(numeric, rel=1e-8)


@pytest.mark.parametrize("h, n", [(5e-5, 0.45), (5e-4, 0.7), (2e-3, 1.3)])
def test_power_law_force_is_the_integrated_pressure_of_its_flux(h, n):
    """The gradient from the power-law film's flux q = 2n/(2n+1)(G/k)^(1/n)(h/2)^((2n+1)/n)
    equated to s·v/2, solved for G here by root finding (not the module's closed gradient)."""
    from scipy.optimize import brentq

    k, v = 20.0, 1e-3

    def gradient(s):
        def flux(g):
            return 2 * n / (2 * n + 1) * (g / k) ** (1 / n) * (_gap(s, h) / 2) ** (
                (2 * n + 1) / n) - s * v / 2
        return brentq(flux, 0.0, 1e12, xtol=1e-300, rtol=1e-14) if s > 0 else 0.0

    numeric = _pressure_force(h, gradient)
    assert sf.power_law_force(h, v, R, V, k, n) == pytest.approx(numeric, rel=1e-7)


def test_a_newtonian_power_law_is_the_closed_form_and_thinning_grows_as_v_to_the_n():
    assert sf.power_law_force(3e-4, 1e-3, R, V, MU, 1.0) == sf.viscous_force(3e-4, 1e-3, R, V,
                                                                              MU)
    slow, fast = (sf.power_law_force(3e-4, v, R, V, 20.0, 0.45) for v in (1e-4, 1e-3))
    assert fast / slow == pytest.approx(10**0.45, rel=1e-9)
    # the shipped Bingham reference still takes the closed forms, bit for bit
    bingham = ReferenceRecipe()
    time, gap, force = clean_curve(bingham, 50.0)
    v = 50.0 * 1e-3 / 60.0
    h_r = bingham.roughness_m
    closed = [-math.copysign(sf.viscous_force(h + h_r, v, R, V, MU)
                             + sf.plastic_force(h + h_r, R, V, TAU), dh)
              for h, dh in zip(gap, np.where(time < time[gap.argmax()] + 1e-12, 1.0, -1.0),
                               strict=True)]
    assert np.array_equal(force, np.array(closed))


def test_forces_resist_the_motion_and_vanish_at_rest():
    assert sf.bridge_force(1e-4, +1e-3, R, V, MU, TAU, 0.0) < 0  # separating: tension
    assert sf.bridge_force(1e-4, -1e-3, R, V, MU, TAU, 0.0) > 0  # approaching: pushes apart
    assert sf.bridge_force(1e-4, 0.0, R, V, MU, TAU, 0.0) == 0.0


def test_rupture_gap_lian_1993():
    assert sf.rupture_gap(27e-9) == pytest.approx(3e-3, rel=1e-12)
    assert sf.rupture_gap(27e-9, 0.2) == pytest.approx(1.1 * 3e-3, rel=1e-12)


def test_slow_speeds_are_dominated_by_the_rate_independent_yield_stress():
    # the signature a rate-dependent law cannot produce: halving the speed from 20 to 10 mm/min
    # changes the force by far less than half
    recipe = ReferenceRecipe()
    _, gap, f20 = clean_curve(recipe, 20.0)
    _, _, f10 = clean_curve(recipe, 10.0)
    mid = (gap > 0.2e-3) & (gap < 1.0e-3)
    ratio = np.abs(f10[mid]) / np.abs(f20[mid])
    assert np.all(ratio > 0.7) and np.all(ratio < 1.0)


def test_reference_is_deterministic_and_noise_is_as_stated():
    a, b = make_reference(), make_reference()
    other = make_reference(ReferenceRecipe(seed=7))
    recipe = ReferenceRecipe()
    for speed in recipe.speeds_mm_per_min:
        np.testing.assert_array_equal(a.curves[speed].force_N, b.curves[speed].force_N)
        assert not np.array_equal(a.curves[speed].force_N, other.curves[speed].force_N)
        _, _, clean = clean_curve(recipe, speed)
        residual = a.curves[speed].force_N - clean
        sigma = max(recipe.noise_fraction * np.abs(clean).max(), recipe.noise_floor_N)
        assert residual.std() == pytest.approx(sigma, rel=0.15)


def test_shipped_copy_is_what_the_recipe_makes():
    from pcdem_cli.data import shyshko_reference_csv
    from pcdem_cli.io.two_sphere_csv import read_two_sphere

    shipped = read_two_sphere(shyshko_reference_csv())
    fresh = make_reference()
    assert shipped.speeds() == fresh.speeds()
    for speed in fresh.speeds():
        np.testing.assert_allclose(
            shipped.curves[speed].force_N, fresh.curves[speed].force_N, rtol=1e-6, atol=1e-12
        )


def test_the_meniscus_pulls_on_both_branches_with_willetts_force():
    gamma = 0.065
    # Willett et al. (2000): 2πRγ at contact; ŝ = (h/2)√(R/V) = 0.645 at the 3 mm rupture
    assert sf.meniscus_force(0.0, R, V, gamma) == pytest.approx(2 * math.pi * R * gamma)
    s_hat = 1.5e-3 * math.sqrt(R / V)
    assert sf.meniscus_force(3e-3, R, V, gamma) == pytest.approx(
        2 * math.pi * R * gamma / (1 + 2.1 * s_hat + 10 * s_hat**2), rel=1e-12)
    assert sf.bridge_force(1e-3, 0.0, R, V, MU, TAU, 5e-5, gamma) == pytest.approx(
        -sf.meniscus_force(1e-3, R, V, gamma))
    plain = ReferenceRecipe()
    with_meniscus = ReferenceRecipe(surface_tension_N_per_m=gamma)
    for speed in (200.0, 10.0):
        _, gap, f0 = clean_curve(plain, speed)
        _, _, f1 = clean_curve(with_meniscus, speed)
        pull = np.array([sf.meniscus_force(h, R, V, gamma) for h in gap])
        np.testing.assert_allclose(f1, f0 - pull, rtol=1e-12, atol=1e-15)
        assert np.all(f1 < f0)  # separation (tension) and approach alike
