"""Rolling resistance in the engine: a sphere on a slope holds below tan α = μ_r and rolls on
at 5/7·g·(sin α − μ_r·cos α) above, a rolling sphere stops where its energy is spent against
μ_r·R·m·g, the pair couple ±M conserves angular momentum, μ_r = 0 changes no array, and a run
stays reproducible bit for bit."""

import numba
import numpy as np
import pytest

from pcdem_cli.config.contact import ContactConfig
from pcdem_cli.engine import walls
from pcdem_cli.laws import contact_force, hooke

from .helpers import MASS, RADIUS, STIFFNESS, contact_time, simulation
from .test_bookkeeping import _pile

G = 9.81
MU_R = 0.2
RATIO = 2.0 / 7.0  # k_t / k_n of the Hooke law; the rolling spring uses the same k_t
N_LAW = len(hooke.HISTORY)


def params(mu_r=MU_R, friction=0.5, effects=True):
    rolling = {"rolling_resistance": {"coefficient": mu_r,
                                      "tangential_stiffness_N_per_m": RATIO * STIFFNESS}}
    cfg = ContactConfig(law="hooke", hooke=hooke.Params(
        stiffness_N_per_m=STIFFNESS, restitution=0.5, friction=friction,
        tangential_stiffness_ratio=RATIO), effects=rolling if effects else {})
    return contact_force.packed_params(cfg)


FLOOR = walls.plane((0.0, 0.0, 0.0), (0.0, 0.0, 1.0))
DT = contact_time(MASS, 0.5) / 60


def on_slope(tan_alpha):
    """A sphere at rest on the plane z = 0, gravity tilted by α towards +x."""
    alpha = np.arctan(tan_alpha)
    gravity = (G * np.sin(alpha), 0.0, -G * np.cos(alpha))
    rest = RADIUS - MASS * G * np.cos(alpha) / STIFFNESS
    return simulation([[0.0, 0.0, rest]], walls=[FLOOR], params=params(), dt=DT,
                      gravity=gravity), alpha


def test_without_effects_the_moment_array_keeps_three_columns():
    plain = simulation([[0.0, 0.0, RADIUS], [2 * RADIUS, 0, RADIUS]], params=params(
        effects=False), dt=DT)
    rolling = simulation([[0.0, 0.0, RADIUS], [2 * RADIUS, 0, RADIUS]], params=params(), dt=DT)
    assert plain.moment.shape[1] == 3 and rolling.moment.shape[1] == 6


def test_sphere_on_a_slope_holds_while_tan_alpha_is_below_mu_r():
    """Torque balance about the centre: R·F_t = M_r, with F_t = m·g·sin α, so the rolling
    spring holds the sphere while m·g·R·sin α ≤ μ_r·R·m·g·cos α. The sphere only settles into
    its elastic deflections: the tangential spring's F_t/k_t and the rolling spring's R·θ."""
    sim, alpha = on_slope(0.25 * MU_R)
    sim.run(int(round(0.1 / DT)))
    k_t = RATIO * STIFFNESS
    elastic = MASS * G * np.sin(alpha) / k_t * (1.0 + 1.0)  # F_t/k_t + R·(M/k_r), k_r = k_t R²
    assert abs(sim.particles.position[0, 0]) < 2.0 * elastic  # an undamped ring: up to twice
    free = 0.5 * 5.0 / 7.0 * G * np.sin(alpha) * sim.time**2  # without rolling resistance
    assert free > 100.0 * elastic


def test_sphere_on_a_slope_rolls_on_when_tan_alpha_exceeds_mu_r():
    """m·a = m·g·sin α − F_t, I·ω̇ = R·F_t − μ_r·R·m·g·cos α, a = R·ω̇:
    a = 5/7·g·(sin α − μ_r·cos α), the torque at its limit and no slip.

    The contact starts in that state (friction F_t = 2/7·m·g·sin α + 5/7·μ_r·m·g·cos α up the
    slope, rolling torque at its limit): released from unloaded springs, the undamped
    tangential spring rings, the spin rocks and the rolling spring unloads on every back
    swing, which lowers the mean torque (the sphere ran 1.3 % ahead)."""
    sim, alpha = on_slope(2.0 * MU_R)
    weight = MASS * G
    friction = weight * (2.0 / 7.0 * np.sin(alpha) + 5.0 / 7.0 * MU_R * np.cos(alpha))
    sim.wall_history[0, 0, :N_LAW] = [hooke.IN_CONTACT, -friction, 0.0, 0.0]
    sim.wall_history[0, 0, N_LAW + 1] = -MU_R * RADIUS * weight * np.cos(alpha)
    sim.run(int(round(0.1 / DT)))
    t = sim.time
    a = 5.0 / 7.0 * G * (np.sin(alpha) - MU_R * np.cos(alpha))
    assert sim.particles.position[0, 0] == pytest.approx(0.5 * a * t * t, rel=1e-2)
    assert sim.particles.velocity[0, 0] == pytest.approx(a * t, rel=1e-2)
    spin = sim.particles.velocity[0, 0] / RADIUS
    assert sim.particles.angular_velocity[0, 1] == pytest.approx(spin, rel=1e-2)
    torque = sim.wall_history[0, 0, N_LAW:N_LAW + 3]
    np.testing.assert_allclose(torque, [0.0, -MU_R * RADIUS * MASS * G * np.cos(alpha), 0.0],
                               rtol=2e-3, atol=1e-12)  # R* = R on a wall; F_n ≈ m·g·cos α


def test_rolling_sphere_stops_where_its_kinetic_energy_is_spent():
    """Rolling without slip on the flat at v0: (m + I/R²)·v·v̇ = −μ_r·R·m·g·ω, so it slows at
    a = 5/7·μ_r·g and stops after t = v0/a, s = 7·v0²/(10·μ_r·g), then only rings elastically."""
    v0 = 0.05
    sim = simulation([[0.0, 0.0, RADIUS - MASS * G / STIFFNESS]], [[v0, 0.0, 0.0]],
                     walls=[FLOOR], params=params(), dt=DT, gravity=(0.0, 0.0, -G))
    sim.particles.angular_velocity[0, 1] = v0 / RADIUS
    a = 5.0 / 7.0 * MU_R * G
    t_stop, s_stop = v0 / a, 7.0 * v0**2 / (10.0 * MU_R * G)
    chunk = 20
    times, xs, vs = [], [], []
    while sim.time < 1.5 * t_stop:
        sim.run(chunk)
        times.append(sim.time)
        xs.append(sim.particles.position[0, 0])
        vs.append(sim.particles.velocity[0, 0])
    times, xs, vs = np.array(times), np.array(xs), np.array(vs)
    first = np.argmax(vs <= 0.0)
    assert vs[first] <= 0.0 < vs[first - 1]
    assert times[first] == pytest.approx(t_stop, rel=1e-2)
    assert xs[first] == pytest.approx(s_stop, rel=1e-2)
    ring = MU_R * MASS * G / (RATIO * STIFFNESS)  # R·θ_y at the limit torque, k_r = k_t·R²
    assert np.abs(xs[first:] - s_stop).max() < 0.01 * s_stop + 4.0 * ring
    assert ring < 0.01 * s_stop


#: a direction off the line of the velocities, for oblique impacts
OBLIQUE = np.array([0.9, 0.3, 0.2]) / np.linalg.norm([0.9, 0.3, 0.2])


def _oblique_collision(row):
    """Two spinning spheres collide off-centre in free space, with friction."""
    sim = simulation([[0.0, 0.0, 0.0], 2.02 * RADIUS * OBLIQUE],
                     [[0.3, 0.0, 0.0], [-0.1, 0.05, 0.0]], params=row, dt=DT)
    sim.particles.angular_velocity[:] = [[20.0, -300.0, 150.0], [-80.0, 40.0, 10.0]]
    return sim


def _angular_momentum(sim):
    p = sim.particles
    orbital = np.cross(p.position, p.mass_inertial[:, None] * p.velocity).sum(axis=0)
    return orbital + (p.moment_of_inertia[:, None] * p.angular_velocity).sum(axis=0)


def test_the_pair_couple_conserves_angular_momentum():
    """±M on the two bodies is a couple: with the friction's lever arms the total angular
    momentum is conserved (leapfrog keeps it exactly for internal forces); and the rolling
    resistance did act: the spins differ from a run without it."""
    runs = {}
    for name, row in (("rolling", params(mu_r=0.3)), ("plain", params(effects=False))):
        sim = _oblique_collision(row)
        before = _angular_momentum(sim)
        in_contact = 0
        for _ in range(1500):
            sim.run(1)
            in_contact += bool(sim.contact_pairs()[0].size)
        assert in_contact > 30
        after = _angular_momentum(sim)
        np.testing.assert_allclose(after, before, rtol=0, atol=1e-12 * np.abs(before).max())
        runs[name] = sim.particles.angular_velocity[np.argsort(sim.particles.ids)]
    assert np.abs(runs["rolling"] - runs["plain"]).max() > 1e-3


def test_zero_rolling_coefficient_gives_the_arrays_of_a_run_without_the_effect():
    """A spinning pair bouncing on a floor with friction: μ_r = 0 adds exact zeros."""
    def run(row):
        below = np.array([0.0, 0.0, RADIUS - MASS * G / STIFFNESS])  # resting on the floor
        sim = simulation([below, below + 2.02 * RADIUS * OBLIQUE[[1, 2, 0]]],
                         [[0.2, 0.0, 0.0], [-0.1, 0.0, -0.3]], walls=[FLOOR], params=row,
                         dt=DT, gravity=(0.0, 0.0, -G))
        sim.particles.angular_velocity[:] = [[30.0, -50.0, 5.0], [0.0, 80.0, -20.0]]
        touched = 0
        for _ in range(30):
            sim.run(100)
            touched += bool(sim.contact_pairs()[0].size)
        assert touched and sim.wall_history[:, 0, 0].any()  # the pair and the floor touched
        return sim

    a, b = run(params(effects=False)), run(params(mu_r=0.0))
    for name in ("position", "velocity", "angular_velocity", "ids"):
        assert np.array_equal(getattr(a.particles, name), getattr(b.particles, name)), name
    assert np.array_equal(a.history, b.history[:, :N_LAW])
    assert np.array_equal(a.wall_history, b.wall_history[..., :N_LAW])
    assert not b.history[:, N_LAW:].any() and not b.wall_history[..., N_LAW:].any()


def test_runs_with_rolling_resistance_are_reproducible_bit_for_bit():
    def settled():
        pos, box = _pile()
        sim = simulation(pos, walls=box, params=params(), dt=contact_time(MASS / 2, 0.5) / 30,
                         gravity=(0.0, 0.0, -G), damping=0.3)
        sim.run(1500)
        return sim

    threads = numba.get_num_threads()
    numba.set_num_threads(min(2, numba.config.NUMBA_NUM_THREADS))
    try:
        a, b = settled(), settled()
    finally:
        numba.set_num_threads(threads)
    assert a.particles.n >= 1000  # big enough to run on all threads
    for name in ("position", "velocity", "angular_velocity", "ids"):
        assert np.array_equal(getattr(a.particles, name), getattr(b.particles, name))
    assert np.array_equal(a.history, b.history)
    assert np.abs(a.history[:, N_LAW:]).max() > 0.0  # the rolling springs were loaded
