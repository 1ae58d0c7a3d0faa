"""Where simulated and measured compaction curves disagree, beyond the specimen scatter.

The common axis is the strain; the compared quantity is ln(stress), because a compaction curve
spans two decades (the pre-load, 0.0127 MPa, to the stop load, 1.27 MPa) and a researcher
reads its gaps as ratios ("30 % too soft"). Each specimen is put on a strain grid from 0 to
the median final strain of the measured specimens; a curve that ended earlier (the stop load
reached sooner) holds its last stress there, a lower bound of what it would carry, so a model
that is too stiff still shows as "stronger than measured". An ensemble's value at a grid
point is the mean of ln(stress) over its specimens (a geometric mean), and its standard error
comes from their scatter; the residual's noise combines both ensembles' errors, or a stated
relative measurement error where only one specimen was measured.

In the abrupt rise ln(stress) at a fixed strain is ill-conditioned: a strain shift of 0.002,
which the chaotic onset of the rise gives from one specimen to the next, doubles it. So the
residual is read across the curve rather than up it: at each grid point the log gap is
divided by sqrt(1 + (m/``RISE_SLOPE``)²), m = d ln σ/dε of the measured curve. In the
low-slope stretch that is the log gap itself; in the rise it tends to RISE_SLOPE × the strain
shift between the curves (a shift of 0.01 counts as a log gap of 0.2). The noise is weighted
alike. Each grid point's distance is then about the curves' distance in the (strain/0.05,
ln stress) plane.

The strain range is split in thirds, named as a researcher reads the curve (initial, middle
and final stretch). A stretch is systematic when the mean residual exceeds ``MEAN_SE`` noise
standard errors and at least ``SAME_SIGN`` of its points lie on the same side.
"""

import math
from dataclasses import dataclass

import numpy as np

from ..measure.press_curve import StressStrain

GRID_POINTS = 60
STRETCHES = ("initial stretch", "middle stretch", "final stretch")
MEAN_SE = 2.0
SAME_SIGN = 0.8
DECORRELATION_STRAIN = 0.01  # neighbouring grid points closer than this are not independent
RISE_SLOPE = 20.0  # d ln σ/dε where reading up the curve turns into reading across it


@dataclass(frozen=True)
class LogEnsemble:
    """Mean and standard error of ln(stress / Pa) over specimens, on a strain grid."""

    mean: np.ndarray
    se: np.ndarray
    count: int


def strain_grid(measured: list[StressStrain], points: int = GRID_POINTS) -> np.ndarray:
    end = float(np.median([c.strain[-1] for c in measured]))
    return np.linspace(0.0, end, points)


def on_grid(curve: StressStrain, grid: np.ndarray) -> np.ndarray:
    """ln(stress) at ``grid``; past the curve's end its last stress (module docstring)."""
    return np.log(np.interp(grid, curve.strain, curve.stress_Pa,
                            right=float(curve.stress_Pa[-1])))


def log_ensemble(curves: list[StressStrain], grid: np.ndarray,
                 stated_error: float | None = None) -> LogEnsemble:
    """The ensemble of ``curves``; ``stated_error`` (relative) replaces the scatter when set,
    and is what a single specimen needs."""
    values = np.array([on_grid(c, grid) for c in curves])
    mean = values.mean(axis=0)
    if stated_error is not None:
        se = np.full(grid.size, math.log1p(stated_error) / math.sqrt(len(curves)))
    elif len(curves) > 1:
        se = values.std(axis=0, ddof=1) / math.sqrt(len(curves))
    else:
        se = np.zeros(grid.size)
    return LogEnsemble(mean, se, len(curves))


@dataclass(frozen=True)
class Residual:
    """ln(measured / model) on the grid read across the curve (module docstring), with its
    noise (standard error); ``slope`` is the measured d ln σ/dε there."""

    strain: np.ndarray
    value: np.ndarray
    noise: np.ndarray
    slope: np.ndarray

    @property
    def gap(self) -> float:
        """rms of the log ratio: about the typical relative gap (0 is perfect)."""
        return float(np.sqrt(np.mean(self.value**2)))

    @property
    def noise_level(self) -> float:
        return float(np.sqrt(np.mean(self.noise**2)))

    @property
    def independent_points(self) -> int:
        return max(1, round(float(self.strain[-1]) / DECORRELATION_STRAIN))

    def chi2(self) -> float:
        """Σ (r/σ)² scaled to the independent points (the grid oversamples a smooth curve)."""
        noise = np.maximum(self.noise, 1e-3)  # a noise-free grid point would dominate the sum
        return float(self.independent_points * np.mean((self.value / noise) ** 2))

    def score(self, n_params: int) -> float:
        """χ² + k·ln(n): the information criterion with a known noise (lower is better)."""
        return self.chi2() + n_params * math.log(self.independent_points)


def residual(measured: LogEnsemble, model: LogEnsemble, grid: np.ndarray) -> Residual:
    slope = np.gradient(measured.mean, grid)
    across = 1.0 / np.sqrt(1.0 + (np.maximum(slope, 0.0) / RISE_SLOPE) ** 2)
    return Residual(grid, across * (measured.mean - model.mean),
                    across * np.hypot(measured.se, model.se), slope)


def stretches(strain: np.ndarray):
    """(name, index mask) of the thirds of the strain range."""
    edges = np.linspace(0.0, strain[-1], len(STRETCHES) + 1)
    for k, name in enumerate(STRETCHES):
        upper = strain <= edges[k + 1] if k == len(STRETCHES) - 1 else strain < edges[k + 1]
        yield name, (strain >= edges[k]) & upper, (float(edges[k]), float(edges[k + 1]))


def disagreement_map(res: Residual, mix: str) -> list[dict]:
    """One row per stretch: mean log ratio, its noise, the sign share, and the verdict."""
    rows = []
    for name, mask, (low, high) in stretches(res.strain):
        r, noise = res.value[mask], res.noise[mask]
        mean = float(r.mean())
        same = float(max(np.mean(r > 0), np.mean(r < 0)))
        systematic = abs(mean) > MEAN_SE * float(noise.mean()) and same >= SAME_SIGN
        steep = float(np.median(res.slope[mask])) > RISE_SLOPE
        rows.append({"mix": mix, "stretch": name, "strain_from": low, "strain_to": high,
                     "samples": int(r.size), "mean_log_ratio": mean,
                     "reading": "strain shift" if steep else "stress ratio",
                     "noise_log": float(noise.mean()), "same_sign_share": same,
                     "systematic": bool(systematic),
                     "measured": "stronger" if mean > 0 else "weaker"})
    return rows


def describe(rows: list[dict]) -> list[dict]:
    """The systematic stretches, each with a sentence."""
    return [{"stretch": r["stretch"], "mix": r["mix"], "strain_from": r["strain_from"],
             "strain_to": r["strain_to"], "mean_log_ratio": r["mean_log_ratio"],
             "description": sentence(r)} for r in rows if r["systematic"]]


def sentence(row: dict) -> str:
    where = (f"{row['stretch']} of {row['mix']} (strain {row['strain_from']:.3f}-"
             f"{row['strain_to']:.3f})")
    if row.get("reading") == "strain shift":
        shift = abs(row["mean_log_ratio"]) / RISE_SLOPE
        soft = row["mean_log_ratio"] > 0
        return (f"{where}: model too {'soft' if soft else 'stiff'}, its rise {shift:.3f} of "
                f"strain {'later' if soft else 'earlier'} than measured")
    ratio = math.exp(row["mean_log_ratio"])  # measured / model
    if ratio > 1.0:
        return f"{where}: model {100 * (1 - 1 / ratio):.0f} % too soft (measured stress " \
               f"{ratio:.2f}× the model's)"
    return f"{where}: model {100 * (1 / ratio - 1):.0f} % too stiff (measured stress " \
           f"{ratio:.2f}× the model's)"
