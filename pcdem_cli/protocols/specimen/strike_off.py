"""Strike-off (§6.1): a plate slides across the mould top; what lies above goes with the funnel.

Every particle whose centre is above the mould top is removed (the sliding plate pushes it
off), the funnel leaves the scene, and the specimen settles again (same criterion and damping
as the deposition, at least ``settle_min_time_s``). The specimen's mass and initial porosity
are measured here, in the 200 mm mould.
"""

import numpy as np

from ...engine.walls import retired
from . import observe
from .scene import FUNNEL
from .stage import RunContext, StageClock, base_sample

NAME = "strike_off"


def run(ctx: RunContext) -> dict:
    sim, cfg = ctx.sim, ctx.cfg
    top = cfg.geometry.mould.height_m
    bed_before = observe.bed_height(sim)
    above = sim.particles.position[:, 2] > top
    removed = int(np.count_nonzero(above))
    sim.remove(above)
    sim.set_wall(FUNNEL, retired())
    so, dep = cfg.protocol.strike_off, cfg.protocol.deposition
    clock = StageClock()
    while clock.time_s < so.settle_max_time_s:
        ctx.tick(clock, dep.sampling_interval_s)
        sample = base_sample(sim, clock.time_s, ctx.time_s)
        ctx.record(NAME, sample)
        if (clock.time_s >= so.settle_min_time_s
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
