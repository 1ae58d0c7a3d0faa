"""Mass balance of a mix → the population of bi-phasic particles (paper §4.1, Fig. 6).

Everything is per m³ of fresh concrete (the basis of Table 1), in SI. Each class of aggregate
cores (``grading.discretise``) gets the same relative paste layer t_eq = α_eq · R_ag (Eq. 1),
so the shells together hold exactly the mix's paste volume (``paste_layer``). The population
also says how many particles to pour so that mould + funnel overfill at an assumed loose
packing fraction (struck off afterwards, §6.1).
"""

import math
from dataclasses import dataclass

import numpy as np

from ..config.mix import MixConfig
from ..units import MM
from .filling import funnel_volume_m3, mould_volume_m3
from .grading import discretise
from .paste_layer import alpha_eq, alpha_eq_printed_eq2, shell_volume_factor


@dataclass(frozen=True)
class ParticleClass:
    """One size class of coated particles (SI)."""

    core_diameter_m: float
    min_core_diameter_m: float
    max_core_diameter_m: float
    mass_fraction: float  # share of the aggregate mass
    count_fraction: float  # share of the number of particles
    paste_thickness_m: float
    core_mass_kg: float
    paste_mass_kg: float
    count_per_m3: float  # particles per m³ of concrete
    count_to_generate: int  # particles poured in the deposition stage

    @property
    def core_radius_m(self) -> float:
        return 0.5 * self.core_diameter_m

    @property
    def outer_radius_m(self) -> float:
        return self.core_radius_m + self.paste_thickness_m

    @property
    def particle_mass_kg(self) -> float:
        return self.core_mass_kg + self.paste_mass_kg


@dataclass(frozen=True)
class Population:
    mix: str
    aggregate_volume_per_m3: float  # m³ of cores per m³ of concrete
    paste_volume_per_m3: float  # m³ of paste per m³ of concrete
    aggregate_mass_per_m3: float
    paste_mass_per_m3: float  # cement + water
    alpha_eq: float  # Eq. 1, t_eq = α_eq R_ag
    alpha_eq_overridden: bool
    alpha_eq_printed_eq2: float  # for comparison only (paste_layer docstring)
    p_over_a: float  # cement mass / aggregate mass, the P/A of Table 1
    classes: tuple[ParticleClass, ...]
    fill_volume_m3: float  # mould + funnel up to the fill height
    loose_packing_fraction: float
    mould_volume_m3: float

    @property
    def paste_density(self) -> float:
        return self.paste_mass_per_m3 / self.paste_volume_per_m3

    @property
    def particles_to_generate(self) -> int:
        return sum(c.count_to_generate for c in self.classes)

    @property
    def coated_density(self) -> float:
        """Mean density of core + paste (kg/m³), the solid phase of the specimen."""
        total_mass = self.aggregate_mass_per_m3 + self.paste_mass_per_m3
        return total_mass / (self.aggregate_volume_per_m3 + self.paste_volume_per_m3)

    @property
    def design_void_content(self) -> float:
        """1 − aggregate − paste per m³ of the mix design: what a fully consolidated specimen
        would keep."""
        return 1.0 - self.aggregate_volume_per_m3 - self.paste_volume_per_m3

    @property
    def expected_specimen_mass_kg(self) -> float:
        """Mass in the struck-off mould at the assumed loose packing fraction."""
        return self.loose_packing_fraction * self.mould_volume_m3 * self.coated_density

    @property
    def expected_initial_porosity(self) -> float:
        return 1.0 - self.loose_packing_fraction


def build_population(cfg: MixConfig) -> Population:
    agg, paste = cfg.aggregate, cfg.paste
    v_ag = agg.content_kg_per_m3 / agg.density_kg_per_m3
    cement = paste.cement_kg_per_m3
    water = paste.water_cement_ratio * cement
    v_p = cement / paste.cement_density_kg_per_m3 + water / paste.water_density_kg_per_m3
    alpha = paste.alpha_eq_override if paste.alpha_eq_override is not None else alpha_eq(v_p, v_ag)
    paste_density = (cement + water) / v_p

    sizes = discretise(agg.grading.sieves_m(), agg.grading.passing_fractions(), agg.n_classes)
    number_weights = np.array([s.inverse_cube_integral for s in sizes])
    count_fractions = number_weights / number_weights.sum()
    # cores per m³: aggregate mass × ∫ d⁻³ dP × 6/(πρ)  (grading module docstring)
    counts_per_m3 = agg.content_kg_per_m3 * number_weights * 6.0 / (math.pi * agg.density_kg_per_m3)

    fill_height = cfg.protocol.deposition.fill_height_above_mould_mm * MM
    fill_volume = mould_volume_m3(cfg.geometry) + funnel_volume_m3(cfg.geometry, fill_height)
    outer_volumes = np.array([math.pi / 6.0 * (s.diameter_m * (1.0 + alpha)) ** 3 for s in sizes])
    mean_outer_volume = float(np.dot(count_fractions, outer_volumes))
    n_total = cfg.protocol.deposition.loose_packing_fraction * fill_volume / mean_outer_volume
    to_generate = _largest_remainder(n_total * count_fractions)

    classes = tuple(
        _particle_class(s, cf, n, ng, alpha, agg.density_kg_per_m3, paste_density)
        for s, cf, n, ng in zip(sizes, count_fractions, counts_per_m3, to_generate, strict=True)
    )
    return Population(
        mix=cfg.name,
        aggregate_volume_per_m3=v_ag,
        paste_volume_per_m3=v_p,
        aggregate_mass_per_m3=agg.content_kg_per_m3,
        paste_mass_per_m3=cement + water,
        alpha_eq=alpha,
        alpha_eq_overridden=paste.alpha_eq_override is not None,
        alpha_eq_printed_eq2=alpha_eq_printed_eq2(v_p, v_ag),
        p_over_a=cement / agg.content_kg_per_m3,
        classes=classes,
        fill_volume_m3=fill_volume,
        loose_packing_fraction=cfg.protocol.deposition.loose_packing_fraction,
        mould_volume_m3=mould_volume_m3(cfg.geometry),
    )


def _particle_class(size, count_fraction, count_per_m3, to_generate, alpha, rho_ag, rho_paste):
    core_volume = math.pi / 6.0 * size.diameter_m**3
    return ParticleClass(
        core_diameter_m=size.diameter_m,
        min_core_diameter_m=size.min_diameter_m,
        max_core_diameter_m=size.max_diameter_m,
        mass_fraction=size.mass_fraction,
        count_fraction=float(count_fraction),
        paste_thickness_m=alpha * 0.5 * size.diameter_m,
        core_mass_kg=rho_ag * core_volume,
        paste_mass_kg=rho_paste * core_volume * shell_volume_factor(alpha),
        count_per_m3=float(count_per_m3),
        count_to_generate=int(to_generate),
    )


def _largest_remainder(quotas: np.ndarray) -> np.ndarray:
    """Round ``quotas`` to integers whose sum is round(sum): the largest remainders round up."""
    floors = np.floor(quotas).astype(int)
    missing = int(round(quotas.sum())) - int(floors.sum())
    order = np.argsort(-(quotas - floors), kind="stable")
    floors[order[:missing]] += 1
    return floors
