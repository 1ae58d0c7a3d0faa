"""Rest: the struck-off specimen stands in its mould, under its own weight, before the press.

The lab moves the mould from the table to the press; the paper gives no wait time, so the
duration is ``protocol.rest_s`` (default 60 s, an assumption; 0 skips the stage), sampled
every press acquisition interval (the last sample at or just past ``rest_s``). Nothing is
imposed and nothing moves but what creeps, so the stage runs with the compaction's numerics
(its step and inertia scaling: the quasi-static argument of the compaction holds a fortiori)
and no damping but the paste's own. What it
measures is the fact a fresh pervious concrete must show: it stands. ``settlement_at_rest_m``
is how far the top of the bed drops over the rest: the mean height of the surface layer (the
particles whose centre lies within one mean outer diameter of the highest centre at the
start), followed particle by particle, so one particle rolling off the top does not count as
the bed sinking.
"""

import numpy as np

from ...engine.simulation import Simulation
from .scene import set_inertia_scaling
from .stage import RunContext, StageClock, base_sample
from .step import compaction_tables, quasi_static_step, stage_params

NAME = "rest"


def surface_layer(sim: Simulation) -> np.ndarray:
    """Ids of the particles whose centre lies within one mean outer diameter of the top."""
    p = sim.particles
    z = p.position[:, 2]
    return p.ids[z > z.max() - 2.0 * float(p.outer_radius.mean())].copy()


def surface_height(sim: Simulation, ids: np.ndarray) -> float:
    """Mean centre height of the particles ``ids`` still in the scene (m)."""
    p = sim.particles
    keep = np.isin(p.ids, ids)
    return float(p.position[keep, 2].mean()) if keep.any() else float("nan")


def run(ctx: RunContext) -> dict:
    sim, cfg = ctx.sim, ctx.cfg
    duration = cfg.protocol.rest_s
    layer = surface_layer(sim)
    start = surface_height(sim, layer)
    clock = StageClock()
    ctx.snapshot(NAME)
    if duration > 0.0:
        stage_numerics = ctx.numerics.compaction
        sim.damping = 0.0
        sim.dt = stage_numerics.dt_s
        set_inertia_scaling(sim, stage_numerics.mass_scaling, stage_numerics.scaling_diameter_m)
        interval = cfg.protocol.compaction.sampling_interval_s
        progress = ctx.progress_for(NAME)
        stage_params(ctx)
        tables = compaction_tables(ctx)
        while clock.time_s < duration - 1e-9:
            sim.dt = quasi_static_step(sim, stage_numerics, tables, interval)
            ctx.tick(clock, interval)
            sample = base_sample(sim, clock.time_s, ctx.time_s)
            sample["dt_s"] = sim.dt
            sample["surface_height_m"] = surface_height(sim, layer)
            sample["settlement_m"] = start - sample["surface_height_m"]
            ctx.record(NAME, sample)
            if progress is not None:
                progress.update(min(clock.time_s / duration, 1.0), clock.steps,
                                t_s=clock.time_s, settlement_mm=sample["settlement_m"] * 1e3)
        if progress is not None:
            progress.done()
    ctx.snapshot(NAME)
    end = surface_height(sim, layer)
    return {"time_s": clock.time_s, "steps": clock.steps,
            "surface_layer": int(layer.size),
            "surface_height_start_m": start, "surface_height_end_m": end,
            "settlement_at_rest_m": start - end}
