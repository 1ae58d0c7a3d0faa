"""Strike-off (§6.1): a plate slides across the mould top; what lies above goes with the funnel.

Every particle whose centre is above the mould top is removed (the sliding plate pushes it
off), the funnel leaves the scene, and the specimen settles again (same criterion and damping
as the deposition, at least ``settle_min_time_s``). Over the first ``stiffening_time_s`` the
cores stiffen gradually from the settling value to the compaction's (``numerics``: the inertia
is scaled with the stiffness, so the step stays that of the settling): the overlaps the soft
cores took under the weight relax quasi-statically instead of kicking the bed apart, and the
plate meets a bed at rest under the stiffness it will be pressed with. The specimen's mass and
initial porosity are measured here, in the 200 mm mould.
"""

import numpy as np

from ...engine.walls import retired
from . import observe
from .scene import FUNNEL, law_params, set_inertia_scaling
from .stage import RunContext, StageClock, base_sample
from .step import advance_settling, contact_tables

NAME = "strike_off"


def stiffen(ctx: RunContext, fraction: float) -> float:
    """Core stiffness a ``fraction`` (0-1) of the way, geometrically, from the settling value
    to the compaction's, the inertia scaled with it so that the step stays the same; returns
    the stiffness (N/m)."""
    n = ctx.numerics
    k0, k1 = n.core_stiffness_settling_N_per_m, n.core_stiffness_N_per_m
    k = k0 * (k1 / k0) ** min(max(fraction, 0.0), 1.0)
    # the scaling reaches strike_off.mass_scaling with k = k1 and keeps k / scaling at or
    # below the stiffness the settling step was chosen for
    reference = k1 / n.strike_off.mass_scaling
    set_inertia_scaling(ctx.sim, min(max(1.0, k / reference), n.strike_off.mass_scaling))
    ctx.sim.params[:] = law_params(ctx.cfg, k, n.strike_off.frequency_rad_per_s)
    return k


def run(ctx: RunContext) -> dict:
    sim, cfg = ctx.sim, ctx.cfg
    top = cfg.geometry.mould.height_m
    bed_before = observe.bed_height(sim)
    above = sim.particles.position[:, 2] > top
    removed = int(np.count_nonzero(above))
    sim.remove(above)
    sim.set_wall(FUNNEL, retired())
    stage = ctx.numerics.strike_off
    sim.dt = stage.dt_s
    tables = contact_tables(cfg, stage, ctx.numerics.core_stiffness_N_per_m, sim.particles)
    so, dep = cfg.protocol.strike_off, cfg.protocol.deposition
    clock = StageClock()
    while clock.time_s < so.stiffening_time_s + so.settle_max_time_s:
        k = stiffen(ctx, clock.time_s / so.stiffening_time_s)
        dt = advance_settling(ctx, clock, stage, tables._replace(core_stiffness=k),
                              dep.sampling_interval_s)
        sample = base_sample(sim, clock.time_s, ctx.time_s)
        sample["dt_s"] = dt  # the sample's mean step
        ctx.record(NAME, sample)
        if (clock.time_s >= so.stiffening_time_s + so.settle_min_time_s
                and sample["kinetic_ratio"] < dep.settled_kinetic_ratio):
            break
    ctx.snapshot(NAME)
    p = sim.particles
    return {
        "removed": removed,
        "bed_height_before_m": bed_before,
        "underfilled": bed_before < top,
        "n_particles": p.n,
        "specimen_mass_kg": float(p.mass_gravity.sum()),
        "initial_porosity": observe.porosity_below(sim, cfg.geometry.mould.radius_m, top),
        "time_s": clock.time_s,
        "steps": clock.steps,
    }
