"""Automatic numerics of a specimen run: core stiffness, inertia scaling and time step per stage.

Orders of magnitude are in docs/design.md ("Numerics: orders of magnitude"); the rules, each
reported in the run's provenance:

Core stiffness (Eq. 17's k_n,inner). The paper's 5.5e10 N/m would need ~1e-7 s steps. It only has
to keep the cores from interpenetrating, so "auto" takes the smallest stiffness that keeps the
core overlap at the largest expected contact force below ``max_core_overlap_fraction`` of the
mean outer diameter d̄. The largest force is estimated as twice the mean contact force at the
stop load, F ≈ σ_stop·d̄² (a packing of volume fraction φ and coordination Z carries a mean force
σ·π·d̄²/(φ·Z) ≈ σ·d̄²; force chains carry about twice that). The same stiffness holds through the
compaction. While the bed settles (deposition, strike-off) the forces are far smaller, and the
core only has to stop what the paste layer does not: the core stiffness of the settling stages
keeps the core overlap below the same fraction (or ``settling_overlap_fraction``, where stiffer
cores are wanted in the press alone) under (a) the weight of the poured column,
F = 2·σ_col·d̄² with σ_col = ρ·φ_loose·g·h_fill, and (b) the impact of a particle of each class
falling from the top of the pour onto the bed (whose top is at the fill height), less the
energy its paste layer stores at full paste overlap, ∫ K·B_k,mn·V_u(u)·u du (the Maxwell
spring is what resists an impact). At the strike-off the cores stiffen gradually to the
compaction value (``strike_off.stiffen``) before the specimen settles for the last time, so the
overlaps the soft cores took under the weight (up to ~0.1 mm) relax quasi-statically and the
plate meets a bed at rest. That stage scales the inertia with the stiffness, by up to
f_s = k_compaction / max(k_settling, k_paste) (capped at the compaction's f), which keeps the
settling time step stable and the number of steps per oscillation period: the bed is at rest
and nothing is imposed, so the quasi-static argument holds as in the compaction.

Inertia scaling (rest and compaction). The compaction is quasi-static, so the inertial mass may
be scaled by f (the weight keeps the true mass). "auto" takes the largest f that keeps the
inertial number I = γ̇·d̄·sqrt(ρ·f/P) at the pre-load below ``max_inertial_number``, with
γ̇ = v/H. I is a particle's rearrangement time under the pressure, d·sqrt(ρ·f/P), over the
shear time: with one f for every size a mix's largest particles sit above the bound by d/d̄
and its smallest below it, and the smallest, which set the step, are the ones scaled least.
``by_size`` (default) gives each size its own factor f_d = max(1, f·(d̄/d)²), the one at which
its own inertial number is I (``inertia_factors``): the same for one size (the glass mixes),
for Ca0.29 the largest class at the bound instead of 1.5 times over it, and the lightest
particle 1.48 times heavier (the step 1.22 times longer). The
deposition falls under gravity: scaling their inertia would slow the fall by
sqrt(f) without saving a step (impact overlaps depend on the energy m·g·h only), so they keep
the true masses.

Time step. ``engine.numerics.stable_time_step`` from the stiffest contact (core or paste at full
paste overlap, plus the springs of the enabled contact effects), the smallest inertial mass and
the explicit dashpots of the law and the effects, times the safety factor; or the fixed step of
the config. The law and each effect state what they add at a given paste overlap (their
``step_limits``; ``laws.effects.registry.step_limits`` sums the effects').

The step of the contacts that exist (``numerics.time_step.from_contacts``, default). The bound
above is a worst case: the core spring on the lightest scaled particle, held for the whole
stage, although the core spring acts only where two cores (or a core and a wall) touch and a
paste spring grows with the paste overlapped. The rest and the compaction instead take, before
every sampling interval, ``contact_safety`` times the stable step of the contact network as it
is (``engine.contact_step``: a per-particle bound on its largest eigenvalue over the contacts
that exist or may form within the interval, core springs counted where cores may touch), no
longer than the travel guard allows and, by default, never shorter than the worst-case step
(``step.quasi_static_step``). The deposition and the strike-off do the same
(``time_step.settling_from_contacts``) in chunks of about 20 steps (``step.advance_settling``):
particles fall at up to 2 m/s onto the bed, so a horizon of three 0.01 s samples would reach
core contact everywhere, while a horizon of three chunks reaches only the contacts about to
form.
"""

import dataclasses
import math
from dataclasses import asdict, dataclass

import numpy as np

from ...config.mix import MixConfig
from ...engine.numerics import stable_time_step
from ...laws import registry
from ...laws.effects.registry import step_limits
from ...laws.geometry import paste_overlap_volume
from ...mix.population import Population

#: largest contact force / mean contact force in a loaded packing (force chains)
FORCE_CHAIN_FACTOR = 2.0
GRAVITY = 9.81


@dataclass(frozen=True)
class StageNumerics:
    dt_s: float
    mass_scaling: float
    spring_limit_s: float
    viscous_limit_s: float
    #: ω of the worst-case bound's stiffest spring on its lightest pair (rad/s): the yield
    #: springs of the stage are capped at m_eff·ω² (paste_yield), whatever step it takes
    frequency_rad_per_s: float = math.inf
    #: the fraction of the stable step of the contacts that exist that the stage takes
    #: (``step.quasi_static_step``); None: ``dt_s`` throughout
    contact_safety: float | None = None
    #: never shorter than ``dt_s`` while stepping from the contacts
    worst_case_floor: bool = False
    #: d̄ of the size-dependent inertia scaling: a particle of outer diameter d takes
    #: max(1, mass_scaling·(d̄/d)²) (``inertia_factors``); None: mass_scaling for every particle
    scaling_diameter_m: float | None = None

    def with_step(self, factor: float) -> "StageNumerics":
        """The step times ``factor`` (the convergence check's half step): the worst-case step
        and the fraction of the contacts' stable step alike."""
        safety = None if self.contact_safety is None else factor * self.contact_safety
        return dataclasses.replace(self, dt_s=factor * self.dt_s, contact_safety=safety)

    def with_inertia(self, factor: float) -> "StageNumerics":
        """The inertia scaling times ``factor``; the worst-case step times its square root (the
        contacts' step follows the masses by itself)."""
        return dataclasses.replace(self, dt_s=math.sqrt(factor) * self.dt_s,
                                   mass_scaling=factor * self.mass_scaling,
                                   frequency_rad_per_s=self.frequency_rad_per_s
                                   / math.sqrt(factor))


@dataclass(frozen=True)
class RunNumerics:
    core_stiffness_N_per_m: float
    core_stiffness_settling_N_per_m: float
    core_stiffness_paper_N_per_m: float
    stiffness_scaling: float  # used / paper
    largest_contact_force_N: float  # the estimate behind the auto core stiffness
    inertial_number_at_preload: float
    settling: StageNumerics  # deposition and the removal of the excess
    strike_off: StageNumerics  # the last settling, at the compaction's core stiffness
    compaction: StageNumerics

    def as_dict(self) -> dict:
        return asdict(self)


def mean_outer_diameter(pop: Population) -> float:
    """Number-weighted mean outer diameter of the poured particles, m."""
    total = sum(c.count_fraction for c in pop.classes)
    return sum(c.count_fraction * 2.0 * c.outer_radius_m for c in pop.classes) / total


def choose_numerics(cfg: MixConfig, pop: Population,
                    fall_height_m: float | None = None) -> RunNumerics:
    """fall_height_m: height of the highest poured particle (default: mould + funnel)."""
    n = cfg.numerics
    comp = cfg.protocol.compaction
    d_mean = mean_outer_diameter(pop)
    sigma_stop = comp.stop_load_N / (math.pi * cfg.geometry.mould.radius_m**2)
    f_max = FORCE_CHAIN_FACTOR * sigma_stop * d_mean**2
    k_paper = cfg.contact.core.stiffness_N_per_m
    policy = n.core_stiffness.policy
    if policy == "none":
        k_core = k_paper
    elif policy == "fixed":
        k_core = n.core_stiffness.stiffness_N_per_m
    else:
        k_core = min(k_paper, f_max / (n.core_stiffness.max_core_overlap_fraction * d_mean))
    if fall_height_m is None:
        fall_height_m = cfg.geometry.mould.height_m + cfg.geometry.funnel.height_m
    k_settle = k_core if policy != "auto" else min(
        k_core, settling_core_stiffness(cfg, pop, d_mean, fall_height_m))

    rate = comp.speed_m_per_s / cfg.geometry.mould.height_m
    rho = pop.coated_density
    f = _mass_scaling(n.mass_scaling, rate, d_mean, rho, comp.preload_Pa)
    inertial = rate * d_mean * math.sqrt(rho * f / comp.preload_Pa)

    k_paste, eta, k_effects = _paste_extremes(cfg, pop)
    m_min = min(c.particle_mass_kg for c in pop.classes)
    settling = _stage(n.time_step, max(k_settle, k_paste) + k_effects, m_min, 1.0, eta)
    # while the cores stiffen, inertia grows with the stiffness above the settling step's
    # reference, so the settling step stays stable (strike_off.stiffen)
    f_strike = min(max(1.0, k_core / max(k_settle, k_paste)), f)
    strike = dataclasses.replace(settling, mass_scaling=f_strike)
    by_size = n.mass_scaling.by_size and n.mass_scaling.policy != "none"
    d_ref = d_mean if by_size else None
    # the lightest scaled particle: the step's mass (f below is applied through m_scaled / m_min)
    m_scaled = min(c.particle_mass_kg * float(inertia_factors(f, d_ref, 2.0 * c.outer_radius_m))
                   for c in pop.classes)
    f_step = m_scaled / m_min
    compaction = _stage(n.time_step, max(k_core, k_paste) + k_effects, m_min, f_step, eta)
    compaction = dataclasses.replace(compaction, mass_scaling=f, scaling_diameter_m=d_ref)
    if n.time_step.policy == "auto" and n.time_step.from_contacts:
        from_contacts = {"contact_safety": n.time_step.contacts_safety_factor,
                         "worst_case_floor": n.time_step.worst_case_floor}
        compaction = dataclasses.replace(compaction, **from_contacts)
        if n.time_step.settling_from_contacts:
            settling = dataclasses.replace(settling, **from_contacts)
            strike = dataclasses.replace(strike, **from_contacts)
    return RunNumerics(k_core, k_settle, k_paper, k_core / k_paper, f_max, inertial, settling,
                       strike, compaction)


def inertia_factors(factor: float, reference_diameter_m: float | None, outer_diameter_m):
    """Inertia scaling of particles of outer diameter ``outer_diameter_m`` (array or float):
    ``factor`` for all without a reference diameter; else max(1, factor·(d̄/d)²), the factor
    that gives each size the inertial number a particle of d̄ has with ``factor``
    (I_d = γ̇·d·sqrt(ρ·f_d/P), module docstring)."""
    d = np.asarray(outer_diameter_m, dtype=np.float64)
    if reference_diameter_m is None:
        return np.full(d.shape, float(factor))
    return np.maximum(1.0, factor * (reference_diameter_m / d) ** 2)


def settling_core_stiffness(cfg: MixConfig, pop: Population, d_mean: float,
                            fall_height_m: float) -> float:
    """Core stiffness for the settling stages (module docstring: column weight and impact)."""
    cores = cfg.numerics.core_stiffness
    fraction = cores.settling_overlap_fraction or cores.max_core_overlap_fraction
    dep = cfg.protocol.deposition
    column = (pop.coated_density * dep.loose_packing_fraction * GRAVITY
              * (cfg.geometry.mould.height_m + dep.fill_height_above_mould_m))
    k_static = FORCE_CHAIN_FACTOR * column * d_mean**2 / (fraction * d_mean)
    k_impact = 0.0
    bed_top = cfg.geometry.mould.height_m + dep.fill_height_above_mould_m
    drop = max(fall_height_m - bed_top, d_mean)
    for c in pop.classes:
        energy = c.particle_mass_kg * GRAVITY * drop
        left = energy - paste_impact_energy(cfg, c.core_radius_m, c.paste_thickness_m)
        if left > 0.0:
            overlap = fraction * 2.0 * c.outer_radius_m
            k_impact = max(k_impact, 2.0 * left / overlap**2)
    return max(k_static, k_impact)


def paste_impact_energy(cfg: MixConfig, r: float, t: float, n: int = 64) -> float:
    """Energy the paste layer of one particle stores against a wall at full paste overlap as a
    spring k(u), the law's stiffest spring at the paste volume V_u(u) (its ``step_limits``;
    J, midpoint rule). A law without a paste layer stores none."""
    law = registry.get_law(cfg.contact.law)
    if not law.PASTE_LAYER:
        return 0.0
    row = law.pack(cfg.contact)
    u = [t * (k + 0.5) / n for k in range(n)]
    return sum(law.step_limits(row, paste_overlap_volume(x, r, t, 0.0, 0.0, True))[0] * x * t / n
               for x in u)


def _mass_scaling(policy_cfg, rate, d_mean, rho, preload_Pa) -> float:
    if policy_cfg.policy == "none":
        return 1.0
    if policy_cfg.policy == "fixed":
        return float(policy_cfg.factor)
    i_unscaled = rate * d_mean * math.sqrt(rho / preload_Pa)
    return max(1.0, (policy_cfg.max_inertial_number / i_unscaled) ** 2)


def _stage(step_cfg, stiffness, mass_min, scaling, eta) -> StageNumerics:
    bound = stable_time_step(stiffness, mass_min * scaling, step_cfg.safety_factor, eta)
    dt = step_cfg.fixed_s if step_cfg.policy == "fixed" else bound.dt
    omega = math.sqrt(stiffness / (0.5 * mass_min * scaling))
    return StageNumerics(float(dt), scaling, bound.spring_limit_s, bound.viscous_limit_s,
                         frequency_rad_per_s=omega)


def _paste_extremes(cfg: MixConfig, pop: Population) -> tuple[float, float, float]:
    """(stiffest paste spring of the law, strongest explicit dashpot of law and effects, the
    effects' springs) at full paste overlap of the largest particles, particle-particle or
    particle-wall (the wall takes one cap). The effects act in parallel with the law, on a
    core contact too, so their springs add to the core's."""
    c = max(pop.classes, key=lambda k: k.outer_radius_m)
    r, t = c.core_radius_m, c.paste_thickness_m
    volume = max(paste_overlap_volume(2.0 * t, r, t, r, t, False),
                 paste_overlap_volume(t, r, t, 0.0, 0.0, True))
    # R* of the cores at a wall (the particle's radius): the largest a contact of this class has
    k_effects, c_effects = step_limits(cfg.contact.effects, volume, r, cfg.contact.scaling_K)
    # a capped effect's dashpot is not capped (herschel_bulkley's film): it counts here too
    c_effects += step_limits(cfg.contact.effects, volume, r, cfg.contact.scaling_K,
                             capped=True)[1]
    law = registry.get_law(cfg.contact.law)
    k_law, c_law = law.step_limits(law.pack(cfg.contact), volume)
    return k_law, c_law + c_effects, k_effects
