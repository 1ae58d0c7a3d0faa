"""What one specimen of a config will cost, before it runs (``pcdem sweep --dry-run``, the
diagnosis's plan).

wall ≈ c · Σ_stages (particles × steps), steps = simulated time / the stage's time step. The time
steps and the particle count are exact (the run's own numerics and mass balance); the simulated
times and c are typical values measured on the shipped mixes (docs/sweep.md), so the estimate
is good to about a factor of two. Once variants have finished the progress display's ETA uses
their measured times instead.
"""

import dataclasses
from dataclasses import dataclass

from ...config.mix import MixConfig
from ...mix.population import build_population
from .numerics import choose_numerics, mean_outer_diameter
from .run import poured_population

#: wall seconds per particle-step, one Numba thread on this class of machine: the 26 specimens
#: of the committed full run (docs/paper/, two workers of one thread each) took 0.71 µs in all,
#: G0.22 0.58, Ca0.29 0.76 (Σ stage wall / Σ particle-steps of their summaries); 1.0 before
SECONDS_PER_PARTICLE_STEP = 0.7e-6
#: simulated time the poured bed takes to settle (s, G0.22 and Ca0.29: 0.62, 0.73)
DEPOSITION_S = 0.7
#: settling after the cores stiffened (s; G0.22 and Ca0.29: 0.19, 0.30 after 0.1 s stiffening)
STRIKE_OFF_SETTLE_S = 0.25
#: the plate travels about this many mean diameters from the highest particle to the pre-load
#: (the standing bed's rough top seated; G0.22 1.1), then to the displacement stop (the standing
#: G0.22 specimens reach the 40 mm stop)
SEATING_DIAMETERS = 1.1
#: particles left after the strike-off per particle poured (G0.22 0.66, Ca0.29 0.60)
KEPT_FRACTION = 0.65


@dataclass(frozen=True)
class CostEstimate:
    n_poured: int
    dt_compaction_s: float
    steps: int
    wall_s: float  # one specimen, one thread
    #: the same with the quasi-static stages at the worst-case step of the effects' springs
    #: and dashpots (their full paste overlap): an upper bound where they set it
    wall_worst_case_s: float = 0.0


def estimate(cfg: MixConfig, rest: bool = True) -> CostEstimate:
    """``rest``: the specimen rests before the press (a full run); a specimen run for its
    curve only (``curves``) does not.

    The pour and the strike-off are priced at their worst-case step, which the effects'
    springs and dashpots shorten at their full paste overlap: an upper bound with
    ``time_step.settling_from_contacts`` (their step then follows the contacts too; measured,
    ``benchmarks/settling_step.py``: the same mean step for the shipped model's pour and the
    films', 1.3-1.9 times longer in the shipped strike-off, 2.2 and 6.3 times longer in the pour
    and the strike-off of the diagnosis's stiffest wall-shear trial; no rule found that prices
    both the films and the wall shear, so the bound stays). The rest and the compaction take
    the step of the contacts that exist (``step.py``, with ``time_step.from_contacts``), where
    an effect's spring is that of its actual, mostly small overlap: priced at the step of the
    model without the effects (measured on the diagnosis's G0.22 trials with a wall shear of
    10^9.75 and 10^11.5 N/m³: 0.61-0.70 and 0.86-1.13 of the particle-steps they ran, against
    0.93-1.06 and 2.2-2.9 at the worst-case step; docs/diagnose.md), with the worst case
    beside it."""
    pop = build_population(cfg)
    numerics = choose_numerics(cfg, pop)
    worst = _wall_s(cfg, pop, numerics, numerics.compaction.dt_s, rest)
    if not cfg.numerics.time_step.from_contacts or not cfg.contact.effects:
        return dataclasses.replace(worst, wall_worst_case_s=worst.wall_s)
    bare = cfg.model_copy(update={"contact": cfg.contact.model_copy(update={"effects": {}})})
    dt = max(numerics.compaction.dt_s, choose_numerics(bare, pop).compaction.dt_s)
    return dataclasses.replace(_wall_s(cfg, pop, numerics, dt, rest),
                               wall_worst_case_s=worst.wall_s)


def _wall_s(cfg: MixConfig, pop, numerics, dt_quasi_static_s: float,
            rest: bool) -> CostEstimate:
    n_poured = poured_population(cfg, pop).particles_to_generate
    dep, so, comp = cfg.protocol.deposition, cfg.protocol.strike_off, cfg.protocol.compaction
    t_dep = min(max(DEPOSITION_S, dep.min_time_s), dep.max_time_s)
    t_so = so.stiffening_time_s + min(max(STRIKE_OFF_SETTLE_S, so.settle_min_time_s),
                                      so.settle_max_time_s)
    approach = max(comp.approach_speed_m_per_s, comp.speed_m_per_s)
    seating = SEATING_DIAMETERS * mean_outer_diameter(pop)
    t_comp = seating / approach + comp.stop_displacement_m / comp.speed_m_per_s
    stages = ((n_poured, t_dep, numerics.settling.dt_s),
              (KEPT_FRACTION * n_poured, t_so, numerics.strike_off.dt_s),
              (KEPT_FRACTION * n_poured, cfg.protocol.rest_s if rest else 0.0,
               dt_quasi_static_s),
              (KEPT_FRACTION * n_poured, t_comp, dt_quasi_static_s))
    steps = sum(t / dt for _, t, dt in stages)
    particle_steps = sum(n * t / dt for n, t, dt in stages)
    return CostEstimate(n_poured, dt_quasi_static_s, int(steps),
                        SECONDS_PER_PARTICLE_STEP * particle_steps)
