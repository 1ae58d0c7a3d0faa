"""The simulated test set-up: particles from the mix's population, mould, funnel and plate.

Coordinates: the mould axis is z, its bottom at z = 0, its top at z = H (200 mm). Wall slots are
fixed for the whole run (the engine compiles nothing per wall): a wall that leaves the scene
(the funnel at the strike-off) is replaced by ``walls.retired()``, and the plate waits, retired,
until the compaction puts it in place.
"""

from dataclasses import dataclass

import numpy as np

from ...config.contact import ContactConfig, CoreParams
from ...config.mix import MixConfig
from ...engine import walls
from ...engine.numerics import FIXED_STEP_FIELD, SAFETY_FIELD, HealthLimits
from ...engine.simulation import Simulation
from ...engine.state import Particles, spheres
from ...laws.contact_force import packed_params
from ...laws.effects.registry import with_frequency_caps
from ...mix.population import Population
from ..placement import Placement
from .numerics import inertia_factors

# Wall slots.
BOTTOM, MOULD, FUNNEL, PLATE = 0, 1, 2, 3
WALL_NAMES = ("bottom", "mould", "funnel", "plate")


@dataclass(frozen=True)
class Scene:
    particles: Particles
    walls: list  # (kind, row) per slot, in the order of WALL_NAMES
    size_class: np.ndarray  # by particle id


def build_scene(cfg: MixConfig, pop: Population, placement: Placement) -> Scene:
    """Particles at rest at the placement, with true masses (stages set the inertia)."""
    particles = spheres(
        placement.positions_m,
        placement.core_radius_m,
        cfg.aggregate.density_kg_per_m3,
        layer_thickness=placement.paste_thickness_m,
        layer_density=pop.paste_density,
    )
    return Scene(particles, initial_walls(cfg), placement.size_class.copy())


def initial_walls(cfg: MixConfig) -> list:
    g = cfg.geometry
    r, h = g.mould.radius_m, g.mould.height_m
    up = (0.0, 0.0, 1.0)
    return [
        walls.disk((0.0, 0.0, 0.0), up, 2.0 * g.funnel.top_radius_m),
        walls.cylinder((0.0, 0.0, 0.0), up, r, h),
        walls.cone_frustum((0.0, 0.0, h), up, r, g.funnel.top_radius_m, g.funnel.height_m),
        walls.retired(),
    ]


def plate(cfg: MixConfig, z: float, speed: float):
    """The press plate at height z, moving down at ``speed`` (m/s), its reaction recorded."""
    return walls.disk((0.0, 0.0, z), (0.0, 0.0, 1.0), cfg.geometry.plate.radius_m,
                      velocity=(0.0, 0.0, -speed), record=True)


#: Verlet skin as a fraction of the smallest outer diameter: wide while particles fall (a thin
#: skin would rebuild the list every few dozen steps), thin while the press creeps
SETTLING_SKIN_FRACTION = 0.5
COMPACTION_SKIN_FRACTION = 0.1


#: no particle of a pour or a press moves this fast (a 0.5 m free fall reaches 3 m/s): faster
#: means the integration creates energy, and the engine's health check stops the run
MAX_SPEED_M_PER_S = 10.0


def skin(particles: Particles, fraction: float) -> float:
    return fraction * 2.0 * float(particles.outer_radius.min())


def stage_contact(cfg: MixConfig, core_stiffness: float, cap_frequency: float) -> ContactConfig:
    """The contact config of a stage: the core stiffness the run uses
    (numerics.choose_numerics), and the yield springs capped at m_eff·ω² with the stage's ω,
    ``cap_frequency`` (rad/s; ``StageNumerics.frequency_rad_per_s``, paste_yield)."""
    return cfg.contact.model_copy(update={
        "core": CoreParams(stiffness_N_per_m=core_stiffness),
        "effects": with_frequency_caps(cfg.contact.effects, cap_frequency)})


def law_params(cfg: MixConfig, core_stiffness: float, cap_frequency: float) -> np.ndarray:
    """The engine's packed row (the law's, then its effects') of the stage's contact config."""
    return packed_params(stage_contact(cfg, core_stiffness, cap_frequency))


def set_inertia_scaling(sim, factor: float, reference_diameter_m: float | None = None) -> None:
    """Inertial mass and moment = factor × true ones (the weight keeps the true mass); with a
    reference diameter d̄, each particle's own factor max(1, factor·(d̄/d)²) (``numerics.
    inertia_factors``: every size at the same inertial number).

    Momentum is kept: the velocities scale by old / new inertia. Keeping the velocities instead
    would hand a particle still settling at a few mm/s 190-1100 times its momentum (G0.22,
    Ca0.29) while gravity decelerates it only at g / factor, so it would coast upwards out of a
    bed at rest (seen at the switch from the strike-off's scaling to the compaction's)."""
    p = sim.particles
    factors = inertia_factors(factor, reference_diameter_m, 2.0 * p.outer_radius)
    ratio = p.mass_inertial / (p.mass_gravity * factors)
    p.velocity *= ratio[:, None]
    p.angular_velocity *= ratio[:, None]
    p.mass_inertial[:] = p.mass_gravity * factors
    p.moment_of_inertia[:] = 0.4 * p.mass_gravity * p.outer_radius**2 * factors


def build_simulation(cfg: MixConfig, scene: Scene, core_stiffness: float, stage):
    """The simulation of ``scene`` at the settling ``stage``'s step and yield cap
    (``numerics.StageNumerics``)."""
    p = scene.particles
    return Simulation(p, scene.walls, law=cfg.contact.law,
                      params=law_params(cfg, core_stiffness, stage.frequency_rad_per_s),
                      dt=stage.dt_s,
                      skin=skin(p, SETTLING_SKIN_FRACTION),
                      limits=HealthLimits(max_overlap_fraction=0.5,
                                          max_speed_m_per_s=MAX_SPEED_M_PER_S,
                                          step_field=step_field(cfg)))


def step_field(cfg: MixConfig) -> str:
    """The config field a blow-up message tells the user to change to get a smaller step."""
    fixed = cfg.numerics.time_step.policy == "fixed"
    return FIXED_STEP_FIELD if fixed else SAFETY_FIELD
