"""The fresh concrete stands: the rest stage, the paste yield that holds the bed, a particle
that does not bounce, the porosity with the overlaps discounted.

The standing test is a column of three G0.22 particles, against the yield element's closed
form; the rest stage's tests take the session's struck-off small specimen
(tests/protocols/conftest.py).
"""

import copy
import math

import numpy as np
import pytest
from scipy.optimize import brentq

from pcdem_cli.engine.simulation import Simulation
from pcdem_cli.engine.state import spheres
from pcdem_cli.engine.walls import disk
from pcdem_cli.laws.geometry import paste_overlap_volume
from pcdem_cli.protocols.specimen import observe, rest
from pcdem_cli.protocols.specimen.numerics import mean_outer_diameter
from pcdem_cli.protocols.specimen.scene import law_params, set_inertia_scaling
from pcdem_cli.protocols.specimen.stage import RunContext

RADIUS, LAYER = 9.0e-3, 0.92e-3  # G0.22's glass core and paste layer (m)


def _without_effects(cfg):
    return cfg.model_copy(update={"contact": cfg.contact.model_copy(update={"effects": {}})})


def _with_rest(cfg, seconds):
    return cfg.model_copy(update={"protocol": cfg.protocol.model_copy(update={"rest_s": seconds})})


def _column(cfg, n: int, seconds: float, dt: float = 1.0e-4):
    """A column of ``n`` coated G0.22 particles on the bottom, touching, left under gravity
    for ``seconds``, the yield springs capped where the step puts the stiffest spring
    (ω·Δt = 0.4); returns (the top particle's drop (m), one particle's weight (N))."""
    outer = RADIUS + LAYER
    z = outer + 2.0 * outer * np.arange(n)
    p = spheres(np.column_stack([np.zeros(n), np.zeros(n), z]), RADIUS, 2570.0,
                layer_thickness=LAYER, layer_density=2100.0)
    sim = Simulation(p, [disk((0.0, 0.0, 0.0), (0.0, 0.0, 1.0), 0.1)], law=cfg.contact.law,
                     params=law_params(cfg, 3.0e6, 0.4 / dt), dt=dt, skin=2.0e-3)
    sim.run(int(round(seconds / dt)))
    return z[-1] - float(sim.particles.position[:, 2].max()), float(p.mass_gravity[0]) * 9.81


def _holding_overlap(cfg, load: float, wall: bool) -> float:
    """Overlap u* at which the yield force Y·K·V_u(u*) carries ``load``."""
    y = cfg.contact.effects["paste_yield"].yield_base_N_per_m3 * cfg.contact.scaling_K
    r_j, t_j = (0.0, 0.0) if wall else (RADIUS, LAYER)
    return brentq(lambda u: y * paste_overlap_volume(u, RADIUS, LAYER, r_j, t_j, wall) - load,
                  1e-12, LAYER)


def test_a_column_with_the_paste_yield_stands_and_without_it_sinks(small_cfg):
    """Three particles on the bottom, 20 s under gravity. With the yield each contact stops
    once Y·V_u carries what lies above it, give or take the yield spring's travel (at most
    2δ, a full reversal): the column's drop is bounded by Σ (u*_k + 2δ). Without the yield the
    Maxwell dashpots creep on under the same loads and the column sinks far past that bound."""
    delta = small_cfg.contact.effects["paste_yield"].yield_displacement_m
    held, weight = _column(small_cfg, 3, 20.0)
    bound = (_holding_overlap(small_cfg, 3.0 * weight, wall=True)
             + _holding_overlap(small_cfg, 2.0 * weight, wall=False)
             + _holding_overlap(small_cfg, weight, wall=False) + 3 * 2.0 * delta)
    sinking, _ = _column(_without_effects(small_cfg), 3, 20.0)
    assert 0.0 < held < bound  # measured: 0.12 mm
    assert sinking > 4.0 * bound  # measured: 1.05 mm against a bound of 0.18 mm


def test_the_struck_off_bed_stands_through_its_rest(staged):
    """The small specimen's bed: after its first seconds (a few dozen spheres rearrange once
    the short strike-off ends) its surface layer moves less than 2δ per layer of particles."""
    cfg = staged.cfg
    delta = cfg.contact.effects["paste_yield"].yield_displacement_m
    layers = math.ceil(cfg.geometry.mould.height_m / mean_outer_diameter(staged.pop))
    sim = copy.deepcopy(staged.struck_sim)
    rest.run(RunContext(sim, _with_rest(cfg, 3.0), staged.numerics))
    result = rest.run(RunContext(sim, _with_rest(cfg, 20.0), staged.numerics))
    assert abs(result["settlement_at_rest_m"]) < 2.0 * delta * layers


def test_rest_records_the_settlement_of_the_surface_layer(staged):
    series = staged.record.arrays(rest.NAME)
    result = staged.results[rest.NAME]
    interval = staged.cfg.protocol.compaction.sampling_interval_s  # whole samples cover it
    assert 0.0 <= series["stage_time_s"][-1] - staged.cfg.protocol.rest_s < interval
    assert series["settlement_m"][-1] == result["settlement_at_rest_m"]
    np.testing.assert_allclose(series["settlement_m"],
                               result["surface_height_start_m"] - series["surface_height_m"],
                               rtol=0, atol=1e-15)
    assert 1 <= result["surface_layer"] < staged.results["strike_off"]["n_particles"]


def test_a_rest_of_zero_seconds_takes_no_step(staged):
    sim = copy.deepcopy(staged.struck_sim)
    result = rest.run(RunContext(sim, _with_rest(staged.cfg, 0.0), staged.numerics))
    assert result["steps"] == 0 and result["settlement_at_rest_m"] == 0.0


def test_a_coated_particle_dropped_at_pour_speed_does_not_bounce(small_cfg):
    """An 18 mm glass particle with G0.22's 0.92 mm paste layer hits the bottom at 1.5 m/s
    (a fall of 11 cm): it never leaves the bottom again; the paste gives back a little of its
    elastic deformation (below 20 % of the impact speed) and holds it."""
    radius, layer, speed = 9.0e-3, 0.92e-3, 1.5
    p = spheres(np.array([[0.0, 0.0, radius + layer + 2.0e-4]]), radius, 2570.0,
                layer_thickness=layer, layer_density=2100.0)
    p.velocity[0, 2] = -speed
    sim = Simulation(p, [disk((0.0, 0.0, 0.0), (0.0, 0.0, 1.0), 0.1)],
                     law=small_cfg.contact.law,
                     params=law_params(small_cfg, 1.2e4, 0.4 / 6.0e-6), dt=6.0e-6, skin=2.0e-3)
    overlap, rising = [], []
    for _ in range(5000):  # 0.3 s: the impact and what follows
        sim.run(10)
        overlap.append(radius + layer - float(sim.particles.position[0, 2]))
        rising.append(float(sim.particles.velocity[0, 2]))
    touched = int(np.argmax(np.array(overlap) > 0.0))
    assert touched > 0 and min(overlap[touched:]) > 0.0  # in contact from the impact on
    assert max(rising[touched:]) < 0.2 * speed


def test_discounted_porosity_removes_the_lens_of_two_overlapping_spheres():
    """Two spheres of radii a, b at distance d: the lens is
    π(a+b-d)²(d²+2db-3b²+2da+6ab-3a²)/(12d) (two spherical caps)."""
    a, b, d = 0.010, 0.008, 0.015
    h_a = (b - a + d) * (b + a - d) / (2.0 * d)  # cap heights, from the radical plane
    h_b = (a - b + d) * (a + b - d) / (2.0 * d)
    caps = observe.cap_volume(a, h_a) + observe.cap_volume(b, h_b)
    lens = observe.lens_volume(a, b, d)
    assert lens == pytest.approx(caps, rel=1e-12)
    assert observe.lens_volume(a, b, a + b + 1e-6) == 0.0
    assert observe.lens_volume(a, b, 0.001) == pytest.approx(4.0 / 3.0 * math.pi * b**3)

    class _Pair:  # what porosity_discounted reads of a simulation
        particles = spheres(np.array([[0.0, 0.0, 0.03], [0.0, 0.0, 0.03 + d]]),
                            np.array([a, b]), 2500.0)

        @staticmethod
        def contact_pairs():
            return np.array([0]), np.array([1])

    radius, height = 0.05, 0.1
    plain = observe.porosity_below(_Pair, radius, height)
    discounted = observe.porosity_discounted(_Pair, radius, height)
    assert discounted - plain == pytest.approx(lens / (math.pi * radius**2 * height), rel=1e-9)


def test_changing_the_inertia_scaling_keeps_momentum(staged):
    """A particle still settling at mm/s must not coast out of the bed when its inertia grows a
    thousandfold: the velocities scale by old / new inertia."""
    sim = copy.deepcopy(staged.struck_sim)
    p = sim.particles
    p.velocity[:] = 1e-3
    p.angular_velocity[:] = 1e-2
    momentum = p.mass_inertial[:, None] * p.velocity
    spin = p.moment_of_inertia[:, None] * p.angular_velocity
    set_inertia_scaling(sim, 1000.0)
    np.testing.assert_allclose(p.mass_inertial, 1000.0 * p.mass_gravity, rtol=1e-12)
    np.testing.assert_allclose(p.mass_inertial[:, None] * p.velocity, momentum, rtol=1e-12)
    np.testing.assert_allclose(p.moment_of_inertia[:, None] * p.angular_velocity, spin,
                               rtol=1e-12)
