"""How stiff the aggregate cores are, as elastic spheres: the Hertz overlap at the force the
automatic core stiffness is sized for, against the shipped bound of 1 % of the mean diameter.

    PYTHONPATH=. python benchmarks/hertz_core.py [CONFIG ...]

For each mix: the largest expected contact force F = 2·σ_stop·d̄² (the rule of
``numerics.core_stiffness: auto``, protocols/specimen/numerics.py), the overlap two equal
Hertzian cores of the mean core radius R take under it, δ = (3F / (4E*·√R*))^(2/3) with
R* = R/2 and E* = E / (2(1 − ν²)), and δ/d̄, the ``max_core_overlap_fraction`` a linear core
spring at the Hertz secant F/δ would be given. Also the modulus at which the Hertz overlap is
the shipped 1 %: δ ∝ E*^(−2/3), so E_1% = E·(δ/d̄ / 0.01)^(3/2).

Moduli (intact rock and glass; a range, not a measurement of the paper's aggregates):
limestone E 9-80 GPa, ν 0.2-0.3, the range engineering tables quote for intact limestone
(not checked here against a primary source); 50 GPa and 0.25 below. Soda-lime glass
E ≈ 70 GPa, ν ≈ 0.22. δ ∝ E^(−2/3), so over 9-80 GPa the limestone overlap spans 0.21-0.90 %
of d̄, all below the shipped 1 %. At equal stress F ∝ d̄², so the Hertz secant grows as d̄·σ^(1/3):
the automatic rule's stiffness ∝ d̄ has the scaling of elastic cores, one value for every mix
(Table 3's k_n,inner) does not.
"""

import math
import sys

from pcdem_cli.config.loader import load_config
from pcdem_cli.mix import build_population
from pcdem_cli.protocols.specimen.numerics import choose_numerics, mean_outer_diameter

MODULI = {"limestone": (50.0e9, 0.25), "glass": (70.0e9, 0.22)}  # Pa, Poisson's ratio
SHIPPED_FRACTION = 0.01


def hertz_overlap(force_N: float, radius_m: float, modulus_Pa: float, poisson: float) -> float:
    """Overlap of two equal elastic spheres of radius ``radius_m`` pressed by ``force_N``."""
    e_star = modulus_Pa / (2.0 * (1.0 - poisson**2))
    r_star = 0.5 * radius_m
    return (3.0 * force_N / (4.0 * e_star * math.sqrt(r_star))) ** (2.0 / 3.0)


def material(cfg) -> str:
    return "glass" if "glass" in cfg.aggregate.name.lower() else "limestone"


def row(path: str) -> str:
    cfg = load_config(path)
    pop = build_population(cfg)
    num = choose_numerics(cfg, pop)
    d_mean = mean_outer_diameter(pop)
    total = sum(c.count_fraction for c in pop.classes)
    r_core = sum(c.count_fraction * c.core_radius_m for c in pop.classes) / total
    modulus, poisson = MODULI[material(cfg)]
    force = num.largest_contact_force_N
    delta = hertz_overlap(force, r_core, modulus, poisson)
    fraction = delta / d_mean
    e_one = modulus * (fraction / SHIPPED_FRACTION) ** 1.5
    return (f"| {cfg.name} | {material(cfg)} | {1e3 * d_mean:.2f} | {force:.0f} | "
            f"{1e6 * delta:.1f} | {fraction:.4f} | {force / delta:.3g} | "
            f"{num.core_stiffness_N_per_m:.3g} | {1e-9 * e_one:.1f} |")


def main(paths: list[str]) -> None:
    print("| mix | cores | d̄ (mm) | F (N) | Hertz δ (µm) | δ/d̄ | Hertz secant (N/m) "
          "| shipped auto (N/m) | E at 1 % (GPa) |")
    print("|---|---|---|---|---|---|---|---|---|")
    for path in paths:
        print(row(path))


if __name__ == "__main__":
    main(sys.argv[1:] or ["configs/Ca029.yaml", "configs/Cb029.yaml", "configs/G022.yaml"])
