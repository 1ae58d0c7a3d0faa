"""The shared "pour-cylinder" benchmark (benchmarks/pour_cylinder.md), run with the engine.

5000 spheres (20000 in the "big" variant) start on a jittered cubic lattice in a vertical
cylinder, fall under gravity and settle (stage A, not timed), then run 20000 more steps on
the settled packing (stage B, timed). Contact law: Hooke (linear spring-dashpot + Coulomb),
identical for particle-particle and particle-wall contacts. The same scenario is run with
LIGGGHTS and YADE by the scripts in ``benchmarks/`` so the figures compare side by side.
"""

import time
from dataclasses import dataclass

import numba
import numpy as np

from ..config.contact import ContactConfig
from ..engine import state, walls
from ..engine.simulation import Simulation
from ..jit import threading_layer
from ..laws import hooke, registry

DIAMETER = 0.008  # m, particle diameter d
DENSITY = 2640.0  # kg/m^3
STIFFNESS = 1.0e4  # N/m, k_n
RESTITUTION = 0.5
FRICTION = 0.5
TANGENTIAL_RATIO = 2.0 / 7.0  # k_t / k_n
GRAVITY = (0.0, 0.0, -9.81)
DT = 1.0e-5  # s
STEPS_A = 60_000  # fall and settle, not timed
STEPS_B = 20_000  # timed
WALL_HEIGHT = 0.6  # m, cylinder from z = 0 up
LATTICE_SPACING = 1.15  # x d
LATTICE_MARGIN = 0.6  # x d: centres within D/2 - margin, lowest layer at z = margin
JITTER = 0.05  # x d, amplitude of the deterministic horizontal shift
PLASTIC_NUMBER = 1.32471795724474602596
SLAB = (0.02, 0.10)  # m, slab of the packing fraction
#: Verlet skin as a fraction of d (tuned: see docs/engine.md)
SKIN_FRACTION = 0.1


@dataclass(frozen=True)
class Variant:
    n: int
    cylinder_diameter: float  # m


STANDARD = Variant(5000, 0.100)
BIG = Variant(20000, 0.200)


def initial_positions(variant: Variant) -> np.ndarray:
    """Start positions of the recipe (jittered cubic lattice, layer by layer), (n, 3) m."""
    d = DIAMETER
    s = LATTICE_SPACING * d
    r_max = variant.cylinder_diameter / 2 - LATTICE_MARGIN * d
    half = int(np.ceil(r_max / s)) + 1
    centres = (np.arange(-half, half) + 0.5) * s
    yy, xx = np.meshgrid(centres, centres, indexing="ij")  # ascending y, then ascending x
    inside = xx**2 + yy**2 <= r_max**2
    layer_xy = np.column_stack([xx[inside], yy[inside]])
    n_layers = -(-variant.n // len(layer_xy))
    xy = np.tile(layer_xy, (n_layers, 1))[: variant.n]
    z = (LATTICE_MARGIN * d + s * np.repeat(np.arange(n_layers), len(layer_xy)))[: variant.n]
    k = np.arange(variant.n)
    g = PLASTIC_NUMBER
    jitter_x = JITTER * d * (np.modf(0.5 + k / g)[0] - 0.5)
    jitter_y = JITTER * d * (np.modf(0.5 + k / g**2)[0] - 0.5)
    return np.column_stack([xy[:, 0] + jitter_x, xy[:, 1] + jitter_y, z])


def hooke_contact() -> ContactConfig:
    return ContactConfig(law="hooke", hooke=hooke.Params(
        stiffness_N_per_m=STIFFNESS, restitution=RESTITUTION, friction=FRICTION,
        tangential_stiffness_ratio=TANGENTIAL_RATIO))


def build(variant: Variant, law: str = "hooke", params=None) -> Simulation:
    """The benchmark system at t = 0 (``params`` defaults to the benchmark's Hooke row)."""
    particles = state.spheres(initial_positions(variant), DIAMETER / 2, DENSITY)
    mould = [walls.plane((0.0, 0.0, 0.0), (0.0, 0.0, 1.0)),
             walls.cylinder((0.0, 0.0, 0.0), (0.0, 0.0, 1.0), variant.cylinder_diameter / 2,
                            WALL_HEIGHT)]
    if params is None:
        params = registry.get_law(law).pack(hooke_contact())
    return Simulation(particles, mould, law=law, params=params, dt=DT,
                      skin=SKIN_FRACTION * DIAMETER, gravity=GRAVITY)


def settled(variant: Variant) -> Simulation:
    """The benchmark system after stage A (fallen and settled), ready for stage B."""
    sim = build(variant)
    sim.run(STEPS_A)
    return sim


def sphere_volume_between(zc, r, z_lo, z_hi):
    """Volume of the spheres (centres zc, radii r) between the planes z_lo < z < z_hi."""
    a = np.clip(z_lo - zc, -r, r)
    b = np.clip(z_hi - zc, -r, r)
    return np.pi * (r * r * (b - a) - (b**3 - a**3) / 3.0)


def packing_fraction(sim: Simulation, cylinder_diameter: float) -> float:
    p = sim.particles
    solid = sphere_volume_between(p.position[:, 2], p.outer_radius, *SLAB).sum()
    return float(solid / (np.pi * (cylinder_diameter / 2) ** 2 * (SLAB[1] - SLAB[0])))


def coordination_number(sim: Simulation) -> float:
    """Particle-particle contacts per particle, over particles with at least one contact."""
    owner, partner = sim.contact_pairs()
    per_particle = np.bincount(np.concatenate([owner, partner]), minlength=sim.particles.n)
    touching = np.count_nonzero(per_particle)
    return float(per_particle.sum() / touching) if touching else 0.0


def run(big: bool = False, threads: int | None = None, law: str = "hooke", params=None,
        steps_a: int = STEPS_A, steps_b: int = STEPS_B, progress=None) -> dict:
    """Run both stages and return the benchmark figures (see pour_cylinder.md)."""
    if threads is not None:
        numba.set_num_threads(threads)
    variant = BIG if big else STANDARD
    t0 = time.perf_counter()
    sim = build(variant, law, params)
    sim.run(1)  # compiles (or loads from the cache) every kernel
    compile_s = time.perf_counter() - t0
    t0 = time.perf_counter()
    sim.run(steps_a - 1)
    wall_a = time.perf_counter() - t0
    if progress:
        progress(f"stage A done in {wall_a:.1f} s ({sim.rebuilds} rebuilds)")
    rebuilds_a = sim.rebuilds
    t0 = time.perf_counter()
    sim.run(steps_b)
    wall_b = time.perf_counter() - t0
    return {
        "n": variant.n,
        "threads": numba.get_num_threads(),
        "threading_layer": threading_layer(),
        "law": law,
        "particle_steps_per_s": variant.n * steps_b / wall_b,
        "packing_fraction_slab": packing_fraction(sim, variant.cylinder_diameter),
        "coordination_number": coordination_number(sim),
        "kinetic_energy_J": sim.kinetic_energy(),
        "top_z_m": float(sim.particles.position[:, 2].max()),
        "compile_s": compile_s,
        "wall_stage_a_s": wall_a,
        "wall_stage_b_s": wall_b,
        "rebuilds_stage_b": sim.rebuilds - rebuilds_a,
        "pairs_listed": int(sim.owner.shape[0]),
    }
