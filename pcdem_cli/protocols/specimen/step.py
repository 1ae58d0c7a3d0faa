"""The step of a stage chosen from its contacts: before every sample (the rest, the compaction)
or every chunk of steps (the pour, the strike-off).

With ``StageNumerics.contact_safety`` set (``numerics.time_step.from_contacts``, the default),
the step is that fraction of the stable step of the contacts that exist
(``engine.contact_step``), each evaluated where it may be by the end of a horizon of
``CLOSING_MARGIN`` sampling intervals at its present closing speed (so a core contact that may
form before the next check is counted before it forms), and no longer than two guards allow:

* travel: no listed pair (or particle and wall) closes by more than ``TRAVEL_FRACTION`` of its
  paste layers in one step, so the paste force, which grows with the overlap, is walked in
  small increments whatever the stiffness says (LIGGGHTS' check/timestep/gran, PFC's kinematic
  limit);
* skin: no particle moves more than ``SKIN_FRACTION`` of the Verlet skin in one step, half of
  it at its present speed and half under its weight (g·m/m_inertial: a particle that has lost
  its contacts falls), so the rebuild test (half the skin, checked every step) is never jumped
  over.

With ``StageNumerics.worst_case_floor`` (``numerics.time_step.worst_case_floor``, default) the
step is never shorter than the worst-case step, which was measured stable and converged over six
seeds: the bound is an upper bound on the network's largest eigenvalue (such per-particle sums
were about three times the exact one in a loaded G0.22 bed, measured before without the yield
springs: benchmarks/stability_margin.py, 0.49-0.60 against 0.30-0.34 of the limit at the
worst-case step), so under the press, where the yield springs at their
cap make it shorter than the worst case, it would only add steps (docs/run.md, "Numerics").

The interval is then cut into equal steps no longer than that, so samples stay on the press's
acquisition times.

The settling stages (``advance_settling``) cannot look a whole sample ahead: particles fall at
up to 2 m/s, and three 0.01 s samples of closing at that speed would reach core contact for
every listed pair. They choose the step again after about ``SETTLING_CHUNK_STEPS`` steps, the
horizon three chunks (the stable step counts what may close within three chunks' spans), and
let it grow by at most ``SETTLING_GROWTH`` from one chunk's chosen step to the next, so that a
chunk holds about ``SETTLING_CHUNK_STEPS`` steps.

Without ``contact_safety``, ``StageNumerics.dt_s`` (the worst-case bound) throughout.
"""

import math

import numpy as np

from ...config.mix import MixConfig
from ...engine.contact_step import ContactTables, contact_step_limit
from ...laws import registry
from ...laws.effects.registry import step_limits
from ...laws.geometry import paste_overlap_volume
from .numerics import StageNumerics
from .scene import law_params, stage_contact

#: the horizon over which contacts are evaluated: this many sampling intervals of closing
CLOSING_MARGIN = 3.0
#: a step closes no pair by more than this fraction of its paste layers
TRAVEL_FRACTION = 0.05
#: a step moves no particle by more than this fraction of the Verlet skin
SKIN_FRACTION = 0.1
#: nodes of the spring and dashpot tables over the paste volume
TABLE_NODES = 257
#: a settling stage chooses its step again after about this many steps
SETTLING_CHUNK_STEPS = 20
#: and lengthens it by at most this factor from one chunk to the next
SETTLING_GROWTH = 2.0


def stage_params(ctx) -> None:
    """Give the simulation of ``ctx`` the compaction's contact row (core stiffness, yield cap),
    which the rest and the compaction share."""
    n = ctx.numerics
    ctx.sim.params[:] = law_params(ctx.cfg, n.core_stiffness_N_per_m,
                                   n.compaction.frequency_rad_per_s)


def contact_tables(cfg: MixConfig, stage: StageNumerics, core_stiffness: float,
                   particles) -> ContactTables:
    """The tables ``engine.contact_step`` takes for a stage's contacts (``stage``: its
    ``StageNumerics``, whose ω caps the yield springs; ``core_stiffness``: the cores' spring
    then): the stiffest normal spring and the explicit dashpot of the law and its uncapped
    effects, and the capped effects' springs before their cap (their ``step_limits``), at
    V_u = k·dv up to full paste overlap of the largest of ``particles`` (pair or wall)."""
    contact = stage_contact(cfg, core_stiffness, stage.frequency_rad_per_s)
    law = registry.get_law(contact.law)
    row = law.pack(contact)
    big = int(np.argmax(particles.outer_radius))
    r, t = float(particles.core_radius[big]), float(particles.layer_thickness[big])
    v_max = max(paste_overlap_volume(2.0 * t, r, t, r, t, False),
                paste_overlap_volume(t, r, t, 0.0, 0.0, True))
    volumes = np.linspace(0.0, v_max, TABLE_NODES)
    spring, dashpot, capped = (np.zeros(TABLE_NODES) for _ in range(3))
    for k, v in enumerate(volumes):
        k_law, c_law = law.step_limits(row, float(v))
        # R* of the cores at a wall (the particle's radius): the largest a contact has
        k_eff, c_eff = step_limits(contact.effects, float(v), r, contact.scaling_K)
        k_cap, c_cap = step_limits(contact.effects, float(v), r, contact.scaling_K, capped=True)
        spring[k], dashpot[k], capped[k] = k_law + k_eff, c_law + c_eff + c_cap, k_cap
    return ContactTables(float(volumes[1]), spring, dashpot, capped,
                         stage.frequency_rad_per_s**2, float(core_stiffness))


def compaction_tables(ctx) -> ContactTables:
    """``contact_tables`` of the rest and the compaction (the compaction's numerics)."""
    n = ctx.numerics
    return contact_tables(ctx.cfg, n.compaction, n.core_stiffness_N_per_m, ctx.sim.particles)


def contact_step(sim, stage: StageNumerics, tables, interval_s: float) -> float:
    """``stage.contact_safety`` times the contacts' stable step, within the guards and the
    interval, and, with ``stage.worst_case_floor``, never shorter than the worst-case step
    (module docstring)."""
    stable, travel = contact_step_limit(sim, tables, CLOSING_MARGIN * interval_s,
                                        TRAVEL_FRACTION)
    dt = min(stage.contact_safety * stable, travel, skin_step(sim), interval_s)
    return max(dt, stage.dt_s) if stage.worst_case_floor else dt


def skin_step(sim) -> float:
    """The longest step in which no particle moves more than ``SKIN_FRACTION`` of the skin:
    half of it at the present speeds (v·dt), half under the weight (a·dt²)."""
    p = sim.particles
    if p.n == 0:
        return math.inf
    budget = 0.5 * SKIN_FRACTION * sim.skin
    fastest = float(np.sqrt((p.velocity**2).sum(axis=1).max()))
    accel = float(np.linalg.norm(sim.gravity)) * float((p.mass_gravity / p.mass_inertial).max())
    by_speed = budget / fastest if fastest > 0.0 else math.inf
    by_weight = math.sqrt(budget / accel) if accel > 0.0 else math.inf
    return min(by_speed, by_weight)


def quasi_static_step(sim, stage: StageNumerics, tables, interval_s: float) -> float:
    """The step for the next ``interval_s``: from the contacts when the stage says so, else
    the stage's worst-case step."""
    if stage.contact_safety is None:
        return stage.dt_s
    return interval_s / math.ceil(interval_s / contact_step(sim, stage, tables, interval_s))


def advance_settling(ctx, clock, stage: StageNumerics, tables, interval_s: float) -> float:
    """Run ``interval_s`` of a settling stage (the pour, the strike-off) on ``ctx``'s clock:
    from the contacts when the stage says so, in chunks of about ``SETTLING_CHUNK_STEPS`` steps,
    each chunk's step chosen before it over a horizon of ``CLOSING_MARGIN`` chunks (module
    docstring); else at the stage's worst-case step. Returns the interval's mean step (s)."""
    steps, start = clock.steps, clock.time_s
    if stage.contact_safety is None:
        ctx.tick(clock, interval_s)
    else:
        _settle_by_contacts(ctx, clock, stage, tables, start + interval_s)
    return (clock.time_s - start) / (clock.steps - steps)


def _settle_by_contacts(ctx, clock, stage: StageNumerics, tables, end: float) -> None:
    sim = ctx.sim
    while clock.time_s < end - 1e-3 * stage.dt_s:
        # grown from the last chunk's choice, not from the step that ended the last interval
        longest = SETTLING_GROWTH * (clock.chosen_step_s or sim.dt)
        span = min(end - clock.time_s, SETTLING_CHUNK_STEPS * longest)
        clock.chosen_step_s = min(contact_step(sim, stage, tables, span), longest)
        sim.dt = span / math.ceil(span / clock.chosen_step_s)
        ctx.tick(clock, span)
