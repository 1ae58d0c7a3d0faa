"""What the paper publishes about the specimens, checked against a run (§3.1, §3.2, §6.2).

Per run only single-mix facts can be checked: the deposited specimen mass and initial porosity
of the glass mixes (§3.1: 2.02 ± 0.07 kg, about 50 %), and the curve shape of every mix (a long
low-slope stretch, then an abrupt rise); and the facts of a fresh pervious concrete that the
paper takes for granted: it stands in the mould (near-zero slump, ACI 522R-10: settlement at
rest ≤ 1 mm, the plate meets the pre-load once the rough struck-off top is seated, within
``SEATING_DIAMETERS`` of the largest particle's diameter) and stays pervious (final porosity
≥ 0.15, ACI 522R-10's lower end, beside the mix's design void content). The cross-mix facts
(limestone 9-20 needing less pressure than 5-12 in the final stretch, §3.2; the small
influence of P/A on the glass mixes, §6.2) compare runs: ``compare_final_stretch`` serves them
(``pcdem paper``).
"""

import numpy as np

from ..config.mix import MixConfig
from ..mix.population import build_population
from .envelope import Ensemble

GLASS_MASS_KG = (2.02, 0.07)  # §3.1, mean ± s.d. of the measured glass specimens
GLASS_POROSITY = 0.50  # §3.1, "about 50 %"
POROSITY_TOLERANCE = 0.05
#: the final stretch is steeper than the first half by at least this factor ("abrupt rise")
ABRUPT_RISE_FACTOR = 3.0
SETTLEMENT_AT_REST_MM = 1.0  # a bed that stands
SEATING_DIAMETERS = 1.5  # plate travel to the pre-load: the rough top, about one aggregate
PERVIOUS_POROSITY = 0.15  # ACI 522R-10: hardened void content 15-35 %


def is_glass(cfg: dict) -> bool:
    return "glass" in cfg["aggregate"]["name"].lower()


def slope_ratio(ens: Ensemble) -> float | None:
    """Mean slope over the last 20 % of the strain range / mean slope over the first half."""
    ok = ~np.isnan(ens.mean_Pa)
    strain, stress = ens.strain[ok], ens.mean_Pa[ok]
    if strain.size < 10 or strain[-1] <= 0.0:
        return None
    end = strain[-1]

    def slope(lo, hi):
        a, b = np.interp([lo, hi], strain, stress)
        return (b - a) / (hi - lo)

    first = slope(0.0, 0.5 * end)
    last = slope(0.8 * end, end)
    return float(last / first) if first > 0.0 else None


def validation_rows(cfg: dict, summaries: list[dict], ens: Ensemble | None) -> list[dict]:
    mass = np.array([s["specimen_mass_kg"] for s in summaries])
    porosity = np.array([s["initial_porosity"] for s in summaries])
    rows = []
    glass = is_glass(cfg)
    m_ref, m_sd = GLASS_MASS_KG
    rows.append(_row(
        "specimen mass (kg)", "§3.1", f"{m_ref} ± {m_sd}" if glass else "not published",
        _mean_sd(mass, ".3f"),
        _verdict(abs(mass.mean() - m_ref) <= 2.0 * m_sd) if glass else "n/a"))
    rows.append(_row(
        "initial porosity", "§3.1", f"about {GLASS_POROSITY:.2f}" if glass else "not published",
        _mean_sd(porosity, ".3f"),
        _verdict(abs(porosity.mean() - GLASS_POROSITY) <= POROSITY_TOLERANCE) if glass
        else "n/a"))
    ratio = slope_ratio(ens) if ens is not None else None
    rows.append(_row(
        "curve shape: final-stretch slope / first-half slope", "§3.1-3.2, Figs. 15-16",
        f"abrupt rise (≥ {ABRUPT_RISE_FACTOR:g})", "n/a" if ratio is None else f"{ratio:.2f}",
        "n/a" if ratio is None else _verdict(ratio >= ABRUPT_RISE_FACTOR)))
    return rows + standing_rows(cfg, summaries)


def standing_rows(cfg: dict, summaries: list[dict]) -> list[dict]:
    """The bed stands and stays pervious (module docstring); rows with "n/a" where a run has
    no rest or never reached the pre-load."""
    pop = build_population(MixConfig.model_validate(cfg))
    d_max = max(2.0 * c.outer_radius_m for c in pop.classes) * 1e3
    design = pop.design_void_content
    rows = []

    def values(key):
        return np.array([s[key] for s in summaries if s.get(key) is not None], dtype=float)

    settled, travel, final = (values(k) for k in ("settlement_at_rest_mm",
                                                  "plate_travel_to_preload_mm",
                                                  "final_porosity"))
    rows.append(_row("settlement at rest (mm)", "stands: near-zero slump (ACI 522R-10)",
                     f"≤ {SETTLEMENT_AT_REST_MM:g}", _or_na(settled, ".2f"),
                     _verdict(settled.max() <= SETTLEMENT_AT_REST_MM) if settled.size else "n/a"))
    seat = SEATING_DIAMETERS * d_max
    rows.append(_row("plate travel to the pre-load (mm)", "the rough top seated",
                     f"≤ {seat:.1f} ({SEATING_DIAMETERS:g} largest diameters)",
                     _or_na(travel, ".1f"),
                     _verdict(travel.max() <= seat) if travel.size else "n/a"))
    rows.append(_row("final porosity", "pervious (ACI 522R-10: 15-35 %)",
                     f"≥ {PERVIOUS_POROSITY:g}; design void content {design:.3f}",
                     _or_na(final, ".3f"),
                     _verdict(final.min() >= PERVIOUS_POROSITY) if final.size else "n/a"))
    return rows


def _or_na(values: np.ndarray, spec: str) -> str:
    return _mean_sd(values, spec) if values.size else "n/a"


def compare_final_stretch(softer: Ensemble, stiffer: Ensemble) -> tuple[float, float] | None:
    """Mean stress over the last 20 % of the common strain range of two runs (Pa each)."""
    a, b = _valid(softer), _valid(stiffer)
    end = min(a[0][-1], b[0][-1])
    if end <= 0.0:
        return None
    grid = np.linspace(0.8 * end, end, 20)
    return float(np.interp(grid, *a).mean()), float(np.interp(grid, *b).mean())


def _valid(ens: Ensemble):
    ok = ~np.isnan(ens.mean_Pa)
    return ens.strain[ok], ens.mean_Pa[ok]


def _row(quantity, source, paper, simulated, verdict) -> dict:
    return {"quantity": quantity, "source": source, "paper": paper, "simulated": simulated,
            "agrees": verdict}


def _mean_sd(values: np.ndarray, spec: str) -> str:
    if values.size > 1:
        return f"{format(values.mean(), spec)} ± {format(values.std(ddof=1), spec)}"
    return format(values.mean(), spec)


def _verdict(ok: bool) -> str:
    return "yes" if ok else "no"
