"""The step of the contacts that exist (engine.contact_step) against numpy's eigenvalues of the
linearised network, its guards, and the step of a quasi-static stage that rests on it
(protocols.specimen.step): no core contact forms before the step has shrunk for it."""

import dataclasses
import math

import numpy as np
import pytest

from pcdem_cli.config.contact import ContactConfig
from pcdem_cli.engine.contact_step import ContactTables, contact_step_limit, pair_rates
from pcdem_cli.engine.simulation import Simulation
from pcdem_cli.engine.state import spheres
from pcdem_cli.engine.walls import disk
from pcdem_cli.laws.contact_force import packed_params
from pcdem_cli.laws.geometry import paste_overlap_volume
from pcdem_cli.protocols.specimen import step
from pcdem_cli.protocols.specimen.numerics import StageNumerics
from pcdem_cli.protocols.specimen.stage import RunContext, StageClock

CORE, LAYER = 4.0e-3, 0.4e-3
OUTER = CORE + LAYER
K_CORE = 5.0e6


def _tables(slope=2.0e13, capped=0.0, omega2=0.0, nodes=257):
    """A paste spring slope·V_u (N/m), no dashpot, capped springs capped·V_u."""
    v_max = paste_overlap_volume(2.0 * LAYER, CORE, LAYER, CORE, LAYER, False)
    volumes = np.linspace(0.0, v_max, nodes)
    return ContactTables(float(volumes[1]), slope * volumes, np.zeros(nodes), capped * volumes,
                         omega2, K_CORE)


def _cluster(seed=3, n=14):
    """``n`` coated spheres of two sizes in a jittered lattice, overlapping their neighbours'
    paste layers by up to 0.5 mm, some cores touching."""
    rng = np.random.default_rng(seed)
    grid = np.array([(i, j, k) for i in range(3) for j in range(3) for k in range(2)])[:n]
    x = grid * (2.0 * OUTER - 0.45e-3) + rng.normal(0.0, 0.12e-3, (n, 3))
    core = np.where(np.arange(n) % 3 == 0, 1.2 * CORE, CORE)
    x[:, 0] += np.cumsum(core - CORE)  # the larger cores do not swallow their neighbours
    p = spheres(x, core, 2600.0, layer_thickness=LAYER, layer_density=2100.0)
    p.mass_inertial[:] *= rng.uniform(1.0, 5.0, n)  # inertia scaled by size, here at random
    p.moment_of_inertia[:] = 0.4 * p.mass_inertial * p.outer_radius**2
    return p


def _all_pairs(p):
    owner, partner = np.triu_indices(p.n, 1)
    return owner.astype(np.int64), partner.astype(np.int64)


def _exact_largest_eigenvalue(p, owner, partner, tables):
    """λ_max of M^-1/2 K M^-1/2 over translations and rotations, every contact's springs
    k_n along the normal, k_t across it, at the contact point (arms on the radical plane)."""
    n = p.n
    k_big = np.zeros((6 * n, 6 * n))
    for i, j in zip(owner, partner, strict=True):
        d = p.position[j] - p.position[i]
        dist = float(np.linalg.norm(d))
        rti, rtj = p.outer_radius[i], p.outer_radius[j]
        u = rti + rtj - dist
        if u <= 0.0:
            continue
        u_core = p.layer_thickness[i] + p.layer_thickness[j]
        volume = paste_overlap_volume(min(u, u_core), p.core_radius[i], p.layer_thickness[i],
                                      p.core_radius[j], p.layer_thickness[j], False)
        k_t = tables.spring[min(int(math.ceil(volume / tables.dv)), tables.spring.size - 1)]
        k_n = k_t + (tables.core_stiffness if u >= u_core else 0.0)
        nrm = d / dist
        a_i = 0.5 * (dist + (rti**2 - rtj**2) / dist)
        a_j = dist - a_i
        cross = np.array([[0.0, -nrm[2], nrm[1]], [nrm[2], 0.0, -nrm[0]],
                          [-nrm[1], nrm[0], 0.0]])
        b = np.hstack([np.eye(3), -a_i * cross, -np.eye(3), -a_j * cross])
        outer = np.outer(nrm, nrm)
        local = k_n * outer + k_t * (np.eye(3) - outer)
        idx = np.r_[6 * i:6 * i + 6, 6 * j:6 * j + 6]
        k_big[np.ix_(idx, idx)] += b.T @ local @ b
    diag = np.repeat(np.stack([p.mass_inertial, p.moment_of_inertia], axis=1), 3, axis=1)
    scale = 1.0 / np.sqrt(diag.reshape(-1))
    return float(np.linalg.eigvalsh(scale[:, None] * k_big * scale[None, :])[-1])


def _bound(p, owner, partner, tables):
    lam_k, _, _ = pair_rates(owner, partner, p.position, p.velocity, p.core_radius,
                             p.layer_thickness, p.mass_inertial, p.moment_of_inertia, 0.0,
                             *tables, 0.05)
    n = p.n
    return float((np.bincount(owner, lam_k, n) + np.bincount(partner, lam_k, n)).max())


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_the_bound_lies_above_the_networks_largest_eigenvalue(seed):
    p = _cluster(seed)
    owner, partner = _all_pairs(p)
    tables = _tables()
    exact = _exact_largest_eigenvalue(p, owner, partner, tables)
    bound = _bound(p, owner, partner, tables)
    gaps = np.linalg.norm(p.position[partner] - p.position[owner], axis=1)
    cores = p.core_radius[owner] + p.core_radius[partner]
    assert (gaps < cores).any()  # some cores touch: the core spring is in the network
    assert exact <= bound * (1.0 + 1e-12)
    assert bound <= 8.0 * exact  # an upper bound, not a worst case: within the contact count


def test_one_contact_is_bound_exactly():
    """A single pair: the bound is the exact eigenvalue, max(k_n·μ_n, k_t·μ_t)."""
    x = np.array([[0.0, 0.0, 0.0], [2.0 * OUTER - 0.3e-3, 0.0, 0.0]])
    p = spheres(x, CORE, 2600.0, layer_thickness=LAYER, layer_density=2100.0)
    owner, partner = np.array([0], dtype=np.int64), np.array([1], dtype=np.int64)
    tables = _tables()
    exact = _exact_largest_eigenvalue(p, owner, partner, tables)
    assert _bound(p, owner, partner, tables) == pytest.approx(exact, rel=1e-9)


def test_capped_springs_add_at_most_their_frequency_squared():
    x = np.array([[0.0, 0.0, 0.0], [2.0 * OUTER - 0.3e-3, 0.0, 0.0]])
    p = spheres(x, CORE, 2600.0, layer_thickness=LAYER, layer_density=2100.0)
    owner, partner = np.array([0], dtype=np.int64), np.array([1], dtype=np.int64)
    plain = _bound(p, owner, partner, _tables(slope=0.0))
    weak = _bound(p, owner, partner, _tables(slope=0.0, capped=1e12, omega2=1e12))
    strong = _bound(p, owner, partner, _tables(slope=0.0, capped=1e18, omega2=4.0e4))
    mu_n = 2.0 / p.mass_inertial[0]
    volume = paste_overlap_volume(0.3e-3, CORE, LAYER, CORE, LAYER, False)
    assert plain == 0.0
    dv = _tables().dv
    # below its cap: as it is, read at the table's node at or above V_u (never less)
    assert 1e12 * volume * mu_n <= weak <= 1e12 * (volume + dv) * mu_n
    assert strong == 4.0e4  # at its cap: the pair rings at ω, whatever its masses


def _pair_sim(gap, speed=0.0, inertia_scaling=1.0, contact=None):
    """Two coated spheres on the x axis, their outer layers ``gap`` apart (negative:
    overlapping), closing at ``speed`` each; no gravity."""
    x = np.array([[0.0, 0.0, 0.05], [2.0 * OUTER + gap, 0.0, 0.05]])
    p = spheres(x, CORE, 2600.0, layer_thickness=LAYER, layer_density=2100.0,
                inertia_scaling=inertia_scaling)
    p.velocity[:] = [(speed, 0.0, 0.0), (-speed, 0.0, 0.0)]
    return Simulation(p, [disk((0.0, 0.0, 0.0), (0.0, 0.0, 1.0), 0.1)], law="burger",
                      params=packed_params(contact or ContactConfig()), dt=1e-5, skin=1e-3,
                      gravity=(0.0, 0.0, 0.0))


def test_the_travel_guard_limits_the_step_to_a_fraction_of_the_paste_layers():
    sim = _pair_sim(0.5e-3, speed=1.0e-3)  # listed but apart: no spring, only the guard
    stable, travel = contact_step_limit(sim, _tables(), 0.0, 0.05)
    assert stable == math.inf
    assert travel == pytest.approx(0.05 * 2.0 * LAYER / 2.0e-3, rel=1e-12)


def test_the_horizon_counts_the_core_spring_before_the_cores_touch():
    # cores 0.5 mm apart; closing at 2 mm/s they touch within a horizon of 0.3 s, not 0.2 s
    sim = _pair_sim(-0.3e-3, speed=1.0e-3)
    mu_n = 2.0 / sim.particles.mass_inertial[0]
    near, _ = contact_step_limit(sim, _tables(slope=0.0), 0.3, 0.05)
    far, _ = contact_step_limit(sim, _tables(slope=0.0), 0.2, 0.05)
    assert near == pytest.approx(2.0 / math.sqrt(K_CORE * mu_n), rel=1e-12)
    assert far == math.inf


def test_a_pair_driven_into_core_contact_at_the_press_speed_meets_it_at_the_core_step():
    """Two particles pushed together at the press speed, the step chosen before every
    sample as a quasi-static stage does: every sample that ends with the cores touching was
    walked at a step the core spring is stable at."""
    press = 20e-3 / 60.0
    # the Carbopol paste (K = 1) and scaled inertia: the paste does not stop the pair
    contact = ContactConfig(scaling_K=1.0, effects={}, core={"stiffness_N_per_m": K_CORE})
    sim = _pair_sim(-0.6e-3, speed=0.5 * press, inertia_scaling=1e4, contact=contact)
    stage = StageNumerics(dt_s=1e-6, mass_scaling=1.0, spring_limit_s=1.0,
                          viscous_limit_s=math.inf, contact_safety=0.8)
    tables = _tables()
    mu_n = 2.0 / sim.particles.mass_inertial[0]
    core_limit = 2.0 * 0.8 / math.sqrt(K_CORE * mu_n)
    touched = 0
    for _ in range(8):  # the cores, 0.2 mm apart, touch in the third interval
        sim.particles.velocity[:] = [(0.5 * press, 0.0, 0.0), (-0.5 * press, 0.0, 0.0)]
        dt = step.quasi_static_step(sim, stage, tables, 0.2)
        sim.dt = dt
        closest = math.inf
        for _ in range(int(round(0.2 / dt))):
            sim.run(1)
            x = sim.particles.position
            closest = min(closest, x[1, 0] - x[0, 0] - 2.0 * CORE)
            assert np.abs(sim.particles.velocity).max() < 2.0 * press  # no blow-up
        if closest < 0.0:
            touched += 1
            assert dt <= core_limit * (1.0 + 1e-12)
    assert touched > 0


class _WatchedChunks(RunContext):
    """A stage context that walks each chunk step by step and keeps, per chunk, its step, the
    step chosen for it and the closest the two cores came in it (m; negative: touching)."""

    def __init__(self, sim):
        super().__init__(sim, None, None)
        self.chunks = []

    def tick(self, clock, interval_s):
        steps = int(math.ceil(interval_s / self.sim.dt - 1e-9))
        closest = math.inf
        for _ in range(steps):
            self.sim.run(1)
            x = self.sim.particles.position
            closest = min(closest, x[1, 0] - x[0, 0] - 2.0 * CORE)
        clock.steps += steps
        clock.time_s += steps * self.sim.dt
        self.chunks.append((self.sim.dt, clock.chosen_step_s, closest))


def test_a_falling_pair_meets_core_contact_at_the_core_step_in_the_settling_chunks():
    """The pour's impacts: two particles of true mass closing at 2 m/s, their layers 1 mm
    apart, the step chosen before every chunk (``step.advance_settling``) as the pour does.
    Every chunk in which the cores touch was walked at a step the core spring is stable at;
    apart, the step is the guards' (longer), and it grows back by at most the growth factor
    per chunk."""
    contact = ContactConfig(scaling_K=1.0, effects={}, core={"stiffness_N_per_m": 50 * K_CORE})
    sim = _pair_sim(1.0e-3, speed=1.0, contact=contact)
    tables = _tables()._replace(core_stiffness=50 * K_CORE)
    stage = StageNumerics(dt_s=1e-8, mass_scaling=1.0, spring_limit_s=1.0,
                          viscous_limit_s=math.inf, contact_safety=0.5)
    mu_n = 2.0 / sim.particles.mass_inertial[0]
    core_limit = 2.0 * 0.5 / math.sqrt(50 * K_CORE * mu_n)
    ctx = _WatchedChunks(sim)
    step.advance_settling(ctx, StageClock(), stage, tables, 4.0e-3)
    steps = [dt for dt, _, _ in ctx.chunks]
    chosen = [c for _, c, _ in ctx.chunks]
    touching = [dt for dt, _, closest in ctx.chunks if closest < 0.0]
    assert touching and max(touching) <= core_limit * (1.0 + 1e-12)
    assert max(steps) > 2.0 * core_limit  # it is not the core's step throughout ...
    assert all(b <= step.SETTLING_GROWTH * a * (1.0 + 1e-12)
               for a, b in zip(chosen, chosen[1:], strict=False))  # ... and grows back slowly
    # no blow-up: the cores bounce, at most the leapfrog's few % of error on the rebound at
    # ω·dt = 1
    assert 0.5 < np.abs(sim.particles.velocity).max() < 1.05


def test_a_stage_without_the_contact_safety_keeps_its_worst_case_step():
    sim = _pair_sim(-0.3e-3)
    stage = StageNumerics(dt_s=1e-3, mass_scaling=1.0, spring_limit_s=5e-3,
                          viscous_limit_s=math.inf)
    assert step.quasi_static_step(sim, stage, _tables(), 0.2) == 1e-3
    on = dataclasses.replace(stage, contact_safety=0.5)
    dt = step.quasi_static_step(sim, on, _tables(), 0.2)
    assert 0.2 / dt == pytest.approx(round(0.2 / dt), rel=1e-12)  # whole steps per interval
    assert dt < 1e-3  # this stiff pair asks for less than the worst case gives ...
    floored = dataclasses.replace(on, worst_case_floor=True)
    assert step.quasi_static_step(sim, floored, _tables(), 0.2) == pytest.approx(1e-3)  # floor


def test_the_convergence_variants_scale_the_step_not_the_frequency():
    stage = StageNumerics(1e-4, 100.0, 5e-4, math.inf, frequency_rad_per_s=400.0,
                          contact_safety=0.8)
    half = stage.with_step(0.5)
    assert (half.dt_s, half.contact_safety, half.mass_scaling) == (5e-5, 0.4, 100.0)
    assert half.frequency_rad_per_s == 400.0  # the yield cap m_eff·ω² does not follow the step
    light = stage.with_inertia(0.5)
    assert light.mass_scaling == 50.0
    assert light.dt_s == pytest.approx(1e-4 / math.sqrt(2.0))
    assert light.contact_safety == 0.8  # the contacts' bound follows the masses by itself
    # half the masses, ω² doubled: the cap m_eff·ω² in N/m is the same
    assert 0.5 * light.frequency_rad_per_s**2 == pytest.approx(400.0**2, rel=1e-12)
