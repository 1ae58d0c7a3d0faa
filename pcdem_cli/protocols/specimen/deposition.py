"""Deposition (§6.1): the placed particles fall by gravity into mould and funnel and settle.

True masses (inertia scaling would only slow the fall), the settling time step (the worst-case
bound, or the step of the contacts that exist, ``step.advance_settling``), and the config's local
non-viscous damping as a settling aid. Settled means: the kinetic energy per
particle is below ``settled_kinetic_ratio`` · m̄·g·d̄ after at least ``min_time_s``. A bed that has
not settled by ``max_time_s`` goes on to the strike-off, and the stage result says so.

Placed in lifts (``protocol.deposition.placement: lifts``, the lab's three layers of §2.3), every
lift but the first is held in place (fixed) and released in turn once the bed below has settled:
shifted down, at rest, until its lowest particle clears the bed's top by ``LIFT_CLEARANCE`` of the
smallest outer diameter, then let fall and settle as the first one did. Each lift has its own
``max_time_s``; the stage result counts the lifts that settled.
"""

import numpy as np

from ...engine.state import FLAG_FIXED
from .stage import RunContext, StageClock, base_sample
from .step import advance_settling, contact_tables

NAME = "deposition"
#: gap between a released lift's lowest particle and the bed's top, in smallest outer diameters
LIFT_CLEARANCE = 0.05


def run(ctx: RunContext, lifts: np.ndarray | None = None) -> dict:
    """Pour and settle; ``lifts``: the lift of each particle id (``Placement.lift``), or None
    for the funnel pour."""
    sim = ctx.sim
    sim.damping = ctx.cfg.numerics.deposition_damping
    sim.dt = ctx.numerics.settling.dt_s
    clock = StageClock()
    progress = ctx.progress_for(NAME)
    ctx.snapshot(NAME)
    n_lifts = 1 if lifts is None else int(lifts.max()) + 1
    if n_lifts > 1:
        sim.particles.flags[lifts[sim.particles.ids] > 0] |= FLAG_FIXED
    n = ctx.numerics
    tables = contact_tables(ctx.cfg, n.settling, n.core_stiffness_settling_N_per_m, sim.particles)
    settled_lifts = 0
    for k in range(n_lifts):
        if k > 0:
            _release(sim, lifts, k)
        settled, sample = _settle(ctx, clock, progress, tables, k, n_lifts)
        settled_lifts += settled
    if progress is not None:
        progress.done()
    ctx.snapshot(NAME)
    return {"settled": settled_lifts == n_lifts, "lifts": n_lifts,
            "lifts_settled": settled_lifts, "time_s": clock.time_s, "steps": clock.steps,
            "kinetic_ratio": sample["kinetic_ratio"]}


def _settle(ctx, clock, progress, tables, k, n_lifts) -> tuple[bool, dict]:
    """Run until the bed has settled or the lift's time is up (``tables``: the settling
    contacts', ``step.contact_tables``)."""
    dep = ctx.cfg.protocol.deposition
    start = clock.time_s
    while True:
        dt = advance_settling(ctx, clock, ctx.numerics.settling, tables,
                              dep.sampling_interval_s)
        sample = base_sample(ctx.sim, clock.time_s, ctx.time_s)
        sample["dt_s"] = dt  # the sample's mean step
        ctx.record(NAME, sample)
        elapsed = clock.time_s - start
        settled = elapsed >= dep.min_time_s and sample["kinetic_ratio"] < dep.settled_kinetic_ratio
        if progress is not None:
            done = (k + (1.0 if settled else elapsed / dep.max_time_s)) / n_lifts
            progress.update(done, clock.steps, at_most=True, t_s=clock.time_s,
                            kinetic_ratio=sample["kinetic_ratio"])
        if settled or elapsed >= dep.max_time_s:
            return settled, sample


def _release(sim, lifts: np.ndarray, k: int) -> None:
    """Lift k moved down, at rest, to just above the bed, and let go."""
    p = sim.particles
    lift = lifts[p.ids]
    members, bed = lift == k, lift < k
    top = float((p.position[bed, 2] + p.outer_radius[bed]).max())
    bottom = float((p.position[members, 2] - p.outer_radius[members]).min())
    clearance = LIFT_CLEARANCE * 2.0 * float(p.outer_radius.min())
    sim.shift(members, (0.0, 0.0, top + clearance - bottom))
    p = sim.particles  # the shift reorders the slots
    p.flags[lifts[p.ids] == k] &= ~FLAG_FIXED
