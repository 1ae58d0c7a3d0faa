"""What the paper publishes about the specimens, checked against a run (§3.1, §3.2, §6.2).

Per run only single-mix facts can be checked: the deposited specimen mass and initial porosity
of the glass mixes (§3.1: 2.02 ± 0.07 kg, about 50 %), and the curve shape of every mix (a long
low-slope stretch, then an abrupt rise). The cross-mix facts (limestone 9-20 needing less
pressure than 5-12 in the final stretch, §3.2; the small influence of P/A on the glass mixes,
§6.2) compare runs: ``compare_final_stretch`` serves them (benchmarks/validate_paper.py).
"""

import numpy as np

from .envelope import Ensemble

GLASS_MASS_KG = (2.02, 0.07)  # §3.1, mean ± s.d. of the measured glass specimens
GLASS_POROSITY = 0.50  # §3.1, "about 50 %"
POROSITY_TOLERANCE = 0.05
#: the final stretch is steeper than the first half by at least this factor ("abrupt rise")
ABRUPT_RISE_FACTOR = 3.0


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
    return rows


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
