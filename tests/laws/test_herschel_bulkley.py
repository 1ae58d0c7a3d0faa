"""The Herschel-Bulkley squeeze film against its pressure integrated numerically (the flux of a
power-law film under a pressure gradient, the plastic gradient 2τ_y/h added), and its two
limits against the effects it joins: the Newtonian film (``lubrication``) and the plastic film
(``film_yield``)."""

import math

import numpy as np
import pytest
from scipy.integrate import quad

from pcdem_cli.config.contact import ContactConfig
from pcdem_cli.laws.contract import contact
from pcdem_cli.laws.effects import film_yield, herschel_bulkley, lubrication, registry
from pcdem_cli.laws.effects.common import film_edge
from pcdem_cli.synth import squeeze_flow as sf
from tests.laws.test_effects_library import UNCAPPED, ZERO

R, T = 5e-3, 1e-3  # equal cores (R* = R/2), layers T: the film ends at H = 2T
H_MIN, DELTA, FLOOR = 1e-6, 1e-5, 1e-6


def integrated_force(h, speed, tau, k, n, r_star=R / 2, h_edge=2 * T):
    """∫₀ᵃ 2πs p(s) ds with p(s) = ∫ₛᵃ G(σ) dσ, the gradient G of a power-law film's flux
    q = 2n/(2n+1)·(G/k)^(1/n)·(h/2)^((2n+1)/n) = σv/2 plus the plastic 2τ_y/h (numerically)."""
    edge = math.sqrt(2.0 * r_star * (h_edge - h))

    def local(x):
        return h + x * x / (2 * r_star)

    def gradient(x):
        flux = x * speed / 2.0
        viscous = k * (flux * (2 * n + 1) / (2 * n) * (local(x) / 2) ** (-(2 * n + 1) / n)) ** n
        return viscous + 2.0 * tau / local(x)

    def pressure(s):
        return quad(gradient, s, edge, epsabs=0.0, epsrel=1e-11, limit=200)[0]

    return quad(lambda s: 2.0 * math.pi * s * pressure(s), 0.0, edge, epsabs=0.0,
                epsrel=1e-10, limit=200)[0]


def film_force(gap, speed, tau, k, n, steps=1, dt=1e-4):
    """The effect's force at core gap ``gap`` after ``steps`` steps at approach speed
    ``speed`` (enough steps build the yield force over δ)."""
    row = np.array(herschel_bulkley.pack(herschel_bulkley.Params(
        consistency_Pa_s_n=k, flow_index=n, yield_stress_Pa=tau, min_gap_m=H_MIN,
        yield_displacement_m=DELTA, rate_floor_m_per_s=FLOOR)))
    hist = np.zeros(1)
    for _ in range(steps):
        fn = herschel_bulkley.apply(contact(2 * T - gap, speed, dt, R, T, R, T), ZERO, row,
                                    hist)[0]
    return fn


@pytest.mark.parametrize("tau, k, n, gap", [
    (0.0, 20.0, 0.45, 2e-4),   # a thinning power-law film
    (42.0, 4.9, 1.0, 5e-4),    # Bingham: the shipped reference's Carbopol
    (300.0, 8.0, 0.7, 1e-4),   # a cement paste's yield with a thinning film
])
def test_the_film_is_its_pressure_integrated_over_the_paste_film(tau, k, n, gap):
    speed = 8e-4  # 50 mm/min
    # 200 steps of 80 nm against δ = 10 µm: the yield force is reached and held
    got = film_force(gap, speed, tau, k, n, steps=200)
    assert got == pytest.approx(integrated_force(gap, speed, tau, k, n), rel=1e-6)


@pytest.mark.parametrize("gap, speed", [(1e-5, 3e-3), (3e-4, 1.7e-4), (1.9e-3, 8e-4)])
def test_newtonian_without_yield_is_lubrication(gap, speed):
    mu = 4.9
    want = lubrication.apply(contact(2 * T - gap, speed, 1e-4, R, T, R, T), ZERO,
                             np.array([mu, H_MIN, 0.0]), np.zeros(0))[0]
    assert film_force(gap, speed, 0.0, mu, 1.0) == pytest.approx(want, rel=1e-12)
    assert film_force(gap, -speed, 0.0, mu, 1.0) == pytest.approx(-want, rel=1e-12)


@pytest.mark.parametrize("speeds", [[1e-3] * 300, [1e-3] * 300 + [-1e-3] * 150,
                                    [1e-4] * 50 + [-2e-3] * 40])
def test_without_consistency_it_is_film_yield_along_any_path(speeds):
    row_hb = np.array(herschel_bulkley.pack(herschel_bulkley.Params(
        consistency_Pa_s_n=0.0, yield_stress_Pa=40.0, yield_displacement_m=DELTA)))
    row_fy = np.array([40.0, DELTA, UNCAPPED, 0.0])
    h_hb, h_fy = np.zeros(1), np.zeros(1)
    for v in speeds:
        c = contact(1.5e-3, v, 1e-4, R, T, R, T)
        assert herschel_bulkley.apply(c, ZERO, row_hb, h_hb)[0] == film_yield.apply(
            c, ZERO, row_fy, h_fy)[0]


def test_the_film_thins_as_the_rate_to_the_power_n_and_opposes_the_motion():
    n, gap = 0.45, 2e-4
    slow, fast = (film_force(gap, v, 0.0, 20.0, n) for v in (1e-4, 1e-3))
    assert fast / slow == pytest.approx(10.0**n, rel=1e-12)
    assert film_force(gap, -1e-3, 0.0, 20.0, n) == pytest.approx(-fast, rel=1e-12)
    # below the rate floor the film is Newtonian at the floor's apparent viscosity
    crawl = [film_force(gap, v, 0.0, 20.0, n) for v in (1e-8, 1e-7)]
    assert crawl[1] / crawl[0] == pytest.approx(10.0, rel=1e-12)


def test_the_film_is_cut_off_at_the_roughness_and_vanishes_as_the_layers_part():
    at_cut = film_force(H_MIN, 1e-3, 0.0, 20.0, 0.45)
    for gap in (H_MIN / 2, 0.0, -1e-5):  # inside the roughness, at contact, overlapping
        assert film_force(gap, 1e-3, 0.0, 20.0, 0.45) == pytest.approx(at_cut, rel=1e-12)
    assert film_force(2 * T - 1e-12, 1e-3, 0.0, 20.0, 0.45) == pytest.approx(0.0, abs=1e-12)
    assert film_force(2 * T + 1e-4, 1e-3, 42.0, 20.0, 0.45) == 0.0  # layers apart


def test_the_film_is_per_area_in_the_pastes_own_units():
    """At equal strain and strain rate (lengths and speed ∝ s) the force grows as s²: the
    stress does not grow with the aggregate's size; and K does not scale it."""
    s, row = 2.0, np.array(herschel_bulkley.pack(herschel_bulkley.Params(
        consistency_Pa_s_n=20.0, flow_index=0.45, yield_stress_Pa=0.0, min_gap_m=1e-9)))
    forces = [herschel_bulkley.apply(contact(1.8 * T * k, 1e-3 * k, 1e-4, R * k, T * k, R * k,
                                             T * k), ZERO, row, np.zeros(1))[0]
              for k in (1.0, s)]
    assert forces[1] / forces[0] == pytest.approx(s**2, rel=1e-10)
    p = herschel_bulkley.Params(consistency_Pa_s_n=2.0, yield_stress_Pa=40.0)
    assert registry.scaled(herschel_bulkley, p, 1e5) == p


def test_its_step_limit_is_the_films_steepest_slope():
    p = herschel_bulkley.Params(consistency_Pa_s_n=20.0, flow_index=0.45, min_gap_m=4e-5)
    radius = 2.5e-3
    k_spring, dashpot = herschel_bulkley.step_limits(p, 2e-9, radius)
    assert k_spring == math.inf  # the yield spring, before its cap
    force = herschel_bulkley.power_law_film(4e-5, 2 * radius, radius, 20.0, 0.45, 1e-6, 1e-6)
    assert dashpot == pytest.approx(force / 1e-6, rel=1e-12)
    # at the floor and below, the film is the dashpot it states; faster, it is softer
    assert herschel_bulkley.power_law_film(4e-5, 2 * radius, radius, 20.0, 0.45, 1e-3,
                                           1e-6) < dashpot * 1e-3
    newtonian = herschel_bulkley.Params(consistency_Pa_s_n=2.0, min_gap_m=4e-5)
    assert herschel_bulkley.step_limits(newtonian, 2e-9, radius)[1] == pytest.approx(
        6 * math.pi * 2.0 * radius**2 / 4e-5 * (1 - 4e-5 / (2 * radius)) ** 2, rel=1e-12)


@pytest.mark.parametrize("field, value", [("flow_index", 0.1), ("flow_index", 2.0),
                                          ("yield_stress_Pa", -1.0),
                                          ("consistency_Pa_s_n", 5e4)])
def test_a_film_outside_a_pastes_range_is_refused(field, value):
    with pytest.raises(ValueError, match=field):
        ContactConfig(effects={"herschel_bulkley": {"consistency_Pa_s_n": 1.0, field: value}})


# A film of fixed volume: the two-sphere test's bridge (calibrate/two_sphere_setup.py,
# layers = "rupture"), against the squeeze-flow reference's own closed forms and quadrature
# (synth/squeeze_flow.py: equal spheres, the wetted disc of a bridge of volume V; a bridge
# between rough spheres measures its gap from the roughness's tops, h + h_r).
BRIDGE_V, BRIDGE_T = 27e-9, 1.5e-3


def _bridged(effect, fields, gap, speed, steps=1):
    row = np.array(effect.pack(effect.Params(bridge_volume_m3=BRIDGE_V, **fields)))
    hist = np.zeros(len(effect.HISTORY))
    for _ in range(steps):
        c = contact(2 * BRIDGE_T - gap, speed, 1e-4, R, BRIDGE_T, R, BRIDGE_T)
        fn = effect.apply(c, ZERO, row, hist)[0]
    return fn


@pytest.mark.parametrize("gap", [1e-4, 1e-3, 2.8e-3])
def test_a_bridge_film_ends_at_the_wetted_disc_of_its_volume(gap):
    """A bridge's squeeze film has its gap offset by the roughness h_r (the reference's too),
    its plastic film the true gap."""
    assert film_edge(gap, 2 * BRIDGE_T, R / 2, BRIDGE_V) == pytest.approx(
        sf.wetted_gap(gap, R, BRIDGE_V), rel=1e-14)
    assert film_edge(gap, 2 * BRIDGE_T, R / 2, 0.0) == 2 * BRIDGE_T  # no bridge: the layers
    speed, mu, tau, h_r = 8e-4, 4.9, 42.0, 5e-5
    assert _bridged(lubrication, {"viscosity_Pa_s": mu, "min_gap_m": h_r}, gap, speed) == \
        pytest.approx(sf.viscous_force(gap + h_r, speed, R, BRIDGE_V, mu), rel=1e-12)
    assert _bridged(film_yield, {"yield_stress_Pa": tau}, gap, speed, steps=200) == \
        pytest.approx(sf.plastic_force(gap, R, BRIDGE_V, tau), rel=1e-12)
    k, n = 18.0, 0.7
    want = sf.power_law_force(gap + h_r, speed, R, BRIDGE_V, k, n) + sf.plastic_force(
        gap, R, BRIDGE_V, tau)
    got = _bridged(herschel_bulkley, {"consistency_Pa_s_n": k, "flow_index": n,
                                      "yield_stress_Pa": tau, "min_gap_m": h_r}, gap, speed,
                   steps=200)
    assert got == pytest.approx(want, rel=1e-7)
