"""Compaction (§2.4, §6.1): the Ø95 mm plate descends at the press speed into the specimen.

The plate starts on the highest particle and, while it touches nothing, follows the top of
the bed down (the press's travel through air carries no load and is not simulated; without
the paste's yield the bed would still be sinking under its own weight). It moves at the press
speed throughout, as §2.4 describes, unless ``approach_speed_mm_per_min`` sets a faster
approach until the load reaches the pre-load (a deviation: the curve starts at the pre-load,
but the rate-dependent paste keeps the approach's trace). Every
``sampling_interval_s`` (0.2 s, the press's acquisition) the plate's load and position are
recorded with the state of the bed. Displacement is counted from the mould top (the struck-off
specimen height H = 200 mm), as the press's transducer would after zeroing on the specimen.
The base's load and the mould wall's vertical drag are recorded beside the plate's: at rest the
plate's load and the bed's weight are carried by the two, so the drag says how much of what the
press measures the mould's wall takes (Janssen's share; the lab's press measures it too).

Stops: the load reaches ``stop_load_kN``; or the displacement after the pre-load reaches
``stop_displacement_mm`` (the strain axis ends at stop/H); or, as a guard, the plate gets
within one largest particle of the mould bottom ("plate floor").

Quasi-static check, recorded per sample: the inertial number I = γ̇·d̄·sqrt(ρ·f/P), with the
inertia scaling f and P the plate stress (at least the pre-load), and the ratio of the kinetic
energy to the work done by the plate so far. After the pre-load a kinetic energy above the
plate's work (``BLOW_UP``) can only come from the integration: the run stops with
``EngineHealthError`` naming the config field to change.
"""

import math

import numpy as np

from ...engine.numerics import CORE_STIFFNESS_FIELD, SAFETY_FIELD, EngineHealthError
from ...engine.walls import ORIGIN, RECORD, VELOCITY
from ...units import MPA_PER_PA
from . import observe
from .numerics import mean_outer_diameter
from .scene import BOTTOM, COMPACTION_SKIN_FRACTION, MOULD, PLATE, plate, set_inertia_scaling, skin
from .stage import RunContext, StageClock, base_sample
from .step import compaction_tables, quasi_static_step, stage_params

NAME = "compaction"


#: kinetic energy above this fraction of the plate's work means the integration creates energy
#: (a quasi-static compaction stays near 1e-2, see specimen_state.png)
BLOW_UP = 10.0


def energy_blow_up(sample: dict, dt: float) -> str:
    return (f"energy blow-up in the compaction at strain {sample['strain']:.4f}: the kinetic "
            f"energy is {sample['kinetic_to_work']:.3g} times the work done by the plate "
            f"(quasi-static: ~1e-2); the time step {dt:.3g} s is too large for the contact "
            f"network: lower {SAFETY_FIELD} (or {CORE_STIFFNESS_FIELD}."
            "max_core_overlap_fraction up, which softens the cores)")


def follow_bed(sim) -> None:
    """Lower the plate, touching nothing, onto the top of the bed (the settling bed may sink
    away from it faster than the approach): the press's travel through air is not simulated."""
    top = observe.bed_height(sim)
    if top < float(sim.walls[PLATE, ORIGIN + 2]):
        sim.walls[PLATE, ORIGIN + 2] = top


def stop_criterion(comp, load: float, after_preload_m: float, z: float, floor: float):
    """Why the test stops now (the module docstring's order), or None."""
    if load >= comp.stop_load_N:
        return "load"
    if after_preload_m >= comp.stop_displacement_m:
        return "displacement"
    if z <= floor:
        return "plate floor"
    return None


def travel_done(travel_m: float, preload_displacement_m, z_start_m: float, height_m: float,
                comp) -> float:
    """The fraction of the plate's travel done, for the progress's ETA: the plate moves at a
    set speed, so its travel, not the strain (0 until the pre-load), measures the time left.
    Before the pre-load the travel still to come to it is unknown and counted as none: the
    estimate then errs short, by the approach left, never by hours."""
    if preload_displacement_m is None:
        return travel_m / (travel_m + comp.stop_displacement_m)
    to_preload = preload_displacement_m - (height_m - z_start_m)
    return travel_m / (to_preload + comp.stop_displacement_m)


def run(ctx: RunContext, pop, name: str = NAME) -> dict:
    """Compact the specimen of ``ctx``; ``name`` is the stage's name in the record."""
    sim, cfg = ctx.sim, ctx.cfg
    comp = cfg.protocol.compaction
    stage_numerics = ctx.numerics.compaction
    sim.damping = 0.0
    sim.dt = stage_numerics.dt_s
    set_inertia_scaling(sim, stage_numerics.mass_scaling, stage_numerics.scaling_diameter_m)
    sim.set_skin(skin(sim.particles, COMPACTION_SKIN_FRACTION))
    height = cfg.geometry.mould.height_m
    area = math.pi * cfg.geometry.mould.radius_m**2
    z_start = observe.bed_height(sim)
    sim.set_wall(PLATE, plate(cfg, z_start, comp.approach_speed_m_per_s))
    sim.walls[BOTTOM, RECORD] = sim.walls[MOULD, RECORD] = 1.0  # their reactions, summed only
    floor = 2.0 * float(sim.particles.outer_radius.max())
    d_mean, rho = mean_outer_diameter(pop), pop.coated_density

    clock = StageClock()
    progress = ctx.progress_for(name)
    next_snapshot = cfg.numerics.output.snapshot_interval_s
    work, z_prev, load_prev = 0.0, z_start, 0.0
    preload_displacement = None
    stop_reason = None
    ctx.snapshot(name)
    stage_params(ctx)
    tables = compaction_tables(ctx)
    while stop_reason is None:
        if preload_displacement is None and not np.any(sim.wall_history[:, PLATE, 0]):
            follow_bed(sim)
        sim.dt = quasi_static_step(sim, stage_numerics, tables, comp.sampling_interval_s)
        ctx.tick(clock, comp.sampling_interval_s)
        z = float(sim.walls[PLATE, ORIGIN + 2])
        load = float(sim.reaction[PLATE, 2])
        work += 0.5 * (load + load_prev) * (z_prev - z)
        z_prev, load_prev = z, load
        displacement = height - z
        stress = load / area
        speed = -float(sim.walls[PLATE, VELOCITY + 2])
        if preload_displacement is None and stress >= comp.preload_Pa:
            preload_displacement = displacement
            sim.walls[PLATE, VELOCITY + 2] = -comp.speed_m_per_s  # the test speed from here
        strain = ((displacement - preload_displacement) / height
                  if preload_displacement is not None else 0.0)
        sample = base_sample(sim, clock.time_s, ctx.time_s)
        sample.update({
            "plate_z_m": z,
            "displacement_m": displacement,
            "load_N": load,
            "base_load_N": -float(sim.reaction[BOTTOM, 2]),
            "wall_drag_N": -float(sim.reaction[MOULD, 2]),
            "stress_Pa": stress,
            "strain": strain,
            "porosity": observe.porosity_below(sim, cfg.geometry.mould.radius_m, z),
            "porosity_discounted": observe.porosity_discounted(sim, cfg.geometry.mould.radius_m,
                                                               z),
            "plate_speed_m_per_s": speed,
            "inertial_number": speed / height * d_mean * math.sqrt(
                rho * stage_numerics.mass_scaling / max(stress, comp.preload_Pa)),
            "kinetic_to_work": sample["kinetic_energy_J"] / work if work > 0.0 else np.nan,
            "dt_s": sim.dt,
        })
        ctx.record(name, sample)
        if preload_displacement is not None and sample["kinetic_to_work"] > BLOW_UP:
            raise EngineHealthError([energy_blow_up(sample, sim.dt)])
        stop_reason = stop_criterion(comp, load, strain * height, z, floor)
        if clock.time_s >= next_snapshot:
            ctx.snapshot(name)
            next_snapshot += cfg.numerics.output.snapshot_interval_s
        if progress is not None:
            done = travel_done(z_start - z, preload_displacement, z_start, height, comp)
            done = max(done, load / comp.stop_load_N)
            progress.update(1.0 if stop_reason else min(done, 0.999), clock.steps,
                            at_most=True, t_s=clock.time_s, strain=strain,
                            stress_MPa=stress * MPA_PER_PA)
    if progress is not None:
        progress.done()
    ctx.snapshot(name)
    return {"stop_reason": stop_reason, "time_s": clock.time_s, "steps": clock.steps,
            "plate_start_z_m": z_start, "preload_displacement_m": preload_displacement}
