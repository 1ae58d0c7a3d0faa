"""Reference two-sphere data set: the Shyshko et al. protocol run on the squeeze-flow model.

Shyshko's measured curves are not published as data. This module makes a stand-in from an
independent physical model (``squeeze_flow``): two 10 mm spheres with a Carbopol bridge
(plastic viscosity 4.9 Pa·s, yield stress 42 Pa, paper §5) start at contact, separate at the
test speed until the bridge ruptures, wait for nothing, and approach again at the same speed
until contact. The bridge is taken as whole again from the start of the approach: the drop
each sphere keeps after the rupture is taller than half the rupture gap for the stated volume
(a cap of V/2 on the wetted disc at rupture is 2.1 mm high, half the gap 1.5 mm), so the two
drops join at once.

With ``surface_tension_N_per_m`` > 0 the bridge's meniscus pulls too, on both branches until
the rupture (``squeeze_flow.meniscus_force``); 0, the default, is the stand-in the project
ships, which has none. With ``flow_index`` ≠ 1 the liquid thins (or thickens) with the shear
rate, a power law of consistency ``viscosity_Pa_s`` (then in Pa·sⁿ) plus the yield stress: a
Herschel-Bulkley bridge (``squeeze_flow.power_law_force``); 1, the default, is Bingham.

Every number of the recipe is a field of ``ReferenceRecipe``; ``make_reference`` is
deterministic for a given recipe (its noise comes from ``numpy.random.default_rng(seed)``).
"""

from dataclasses import asdict, dataclass, field

import numpy as np

from ..io.two_sphere_csv import TwoSphereCurve, TwoSphereData
from ..units import MM, PER_MIN
from . import squeeze_flow as sf

SPEEDS_MM_PER_MIN = (200.0, 100.0, 50.0, 20.0, 10.0)  # paper §5


@dataclass(frozen=True)
class ReferenceRecipe:
    sphere_radius_m: float = 5.0e-3  # 10 mm spheres (§5)
    viscosity_Pa_s: float = 4.9  # Carbopol 0.3 %, Bingham plastic viscosity (§5)
    yield_stress_Pa: float = 42.0  # Bingham yield stress (§5)
    bridge_volume_m3: float = 27.0e-9  # 27 µL: stated choice, rupture at 3 mm
    contact_angle_rad: float = 0.0  # fully wetting
    roughness_m: float = 50.0e-6  # surface roughness gap: keeps the force finite at contact
    surface_tension_N_per_m: float = 0.0  # γ cos θ of the meniscus; 0: no meniscus
    flow_index: float = 1.0  # n of a power-law liquid (viscosity_Pa_s is then k, Pa·sⁿ)
    samples_per_branch: int = 150  # per speed: tension branch, then compression branch
    noise_fraction: float = 0.01  # σ of the force noise, × the curve's largest |F|
    noise_floor_N: float = 1.0e-5  # load-cell resolution floor of σ
    seed: int = 2016
    speeds_mm_per_min: tuple[float, ...] = field(default=SPEEDS_MM_PER_MIN)

    def describe(self) -> dict:
        return asdict(self)


def make_reference(recipe: ReferenceRecipe = ReferenceRecipe()) -> TwoSphereData:
    rng = np.random.default_rng(recipe.seed)
    curves = {}
    for speed in recipe.speeds_mm_per_min:
        time, gap, force = clean_curve(recipe, speed)
        sigma = max(recipe.noise_fraction * np.abs(force).max(), recipe.noise_floor_N)
        noisy = force + rng.normal(0.0, sigma, force.size)
        curves[speed] = TwoSphereCurve(speed, time, gap, noisy)
    return TwoSphereData(curves=curves, source="reference (squeeze-flow model)")


def clean_curve(recipe: ReferenceRecipe, speed_mm_per_min: float):
    """Noise-free time (s), gap (m) and force (N) of one speed: separation, then approach."""
    v = speed_mm_per_min * MM * PER_MIN
    h_rupture = sf.rupture_gap(recipe.bridge_volume_m3, recipe.contact_angle_rad)
    t_branch = h_rupture / v
    n = recipe.samples_per_branch
    # sample midway through each interval so neither end sits exactly on a turning point
    t_out = (np.arange(n) + 0.5) * (t_branch / n)
    gaps = np.concatenate([v * t_out, h_rupture - v * t_out])
    times = np.concatenate([t_out, t_branch + t_out])
    forces = np.array(
        [
            sf.bridge_force(
                h,
                v if t < t_branch else -v,
                recipe.sphere_radius_m,
                recipe.bridge_volume_m3,
                recipe.viscosity_Pa_s,
                recipe.yield_stress_Pa,
                recipe.roughness_m,
                recipe.surface_tension_N_per_m,
                recipe.flow_index,
            )
            for h, t in zip(gaps, times, strict=True)
        ]
    )
    return times, gaps, forces
