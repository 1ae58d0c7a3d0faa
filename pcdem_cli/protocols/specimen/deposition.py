"""Deposition (§6.1): the placed particles fall by gravity into mould and funnel and settle.

True masses (inertia scaling would only slow the fall), the settling time step, and the
config's local non-viscous damping as a settling aid. Settled means: the kinetic energy per
particle is below ``settled_kinetic_ratio`` · m̄·g·d̄ after at least ``min_time_s``. A bed that has
not settled by ``max_time_s`` goes on to the strike-off, and the stage result says so.
"""

from .stage import RunContext, StageClock, base_sample

NAME = "deposition"


def run(ctx: RunContext) -> dict:
    dep = ctx.cfg.protocol.deposition
    sim = ctx.sim
    sim.damping = ctx.cfg.numerics.deposition_damping
    sim.dt = ctx.numerics.settling.dt_s
    clock = StageClock()
    progress = ctx.progress_for(NAME)
    ctx.snapshot(NAME)
    settled = False
    while clock.time_s < dep.max_time_s:
        ctx.tick(clock, dep.sampling_interval_s)
        sample = base_sample(sim, clock.time_s, ctx.time_s)
        ctx.record(NAME, sample)
        settled = (clock.time_s >= dep.min_time_s
                   and sample["kinetic_ratio"] < dep.settled_kinetic_ratio)
        if progress is not None:
            progress.update(1.0 if settled else clock.time_s / dep.max_time_s, clock.steps,
                            t_s=clock.time_s, kinetic_ratio=sample["kinetic_ratio"])
        if settled:
            break
    if progress is not None:
        progress.done()
    ctx.snapshot(NAME)
    return {"settled": settled, "time_s": clock.time_s, "steps": clock.steps,
            "kinetic_ratio": sample["kinetic_ratio"]}
