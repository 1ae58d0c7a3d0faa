"""Fitting the seven Burger-law parameters (Table 2) to one two-sphere curve.

Parameters are fitted in a transformed vector x: α, β, ψ as they are, the four base coefficients
as log10 (they span decades). Bounds keep every trial physical. The fit is a multi-start
bounded least squares (trust-region reflective) from a seeded Latin-hypercube set of starts plus
Table 2 itself, so the answer does not hinge on one starting point; the spread of the starts'
results is reported. Uncertainty comes from the Jacobian at the optimum:
cov(x) = s² (JᵀJ)⁻¹, s² = SS_res / (m − p). A parameter the curve does not constrain (e.g. ψ
when the tension never reaches F_t,max) gets an infinite uncertainty: it is reported as not
determined, not as exact.
"""

import math
from dataclasses import dataclass

import numpy as np
from scipy.optimize import least_squares
from scipy.stats import qmc

from ..io.two_sphere_csv import TwoSphereCurve
from ..laws import burger
from .two_sphere_setup import TwoSphereSetup, imposed_history
from .two_sphere_sim import burger_response

#: the seven fitted values: alpha, beta, psi, then the four base coefficients (the switch
#: elastic_recovery is a choice of the law, not a fitted value)
NAMES = tuple(n for n, f in burger.Params.model_fields.items() if f.annotation is not bool)
LINEAR = 3  # the first three are fitted as they are, the rest as log10
LOWER = np.array([0.0, 0.05, 0.0, 2.0, 2.0, 2.0, 2.0])
UPPER = np.array([0.95, 8.0, 5.0, 12.0, 12.0, 12.0, 12.0])
UNDETERMINED = 1e-6  # singular value of J, relative to the largest, below which: unconstrained
NULL_SHARE = 1e-3  # a parameter with this share of an unconstrained direction is undetermined
_BASE_SLOTS = (burger.B_KK, burger.B_EK, burger.B_KM, burger.B_EM)


def to_vector(params: dict[str, float]) -> np.ndarray:
    values = [params[n] for n in NAMES]
    return np.array(values[:LINEAR] + [math.log10(v) for v in values[LINEAR:]])


def to_params(x: np.ndarray) -> dict[str, float]:
    values = list(x[:LINEAR]) + [10.0**v for v in x[LINEAR:]]
    return {n: float(v) for n, v in zip(NAMES, values, strict=True)}


def packed_row(params: dict[str, float], template: np.ndarray) -> np.ndarray:
    """The Burger parameter row for these seven values (K = 1: values are absolute)."""
    row = template.copy()
    row[burger.ALPHA], row[burger.BETA], row[burger.PSI] = (
        params["alpha"], params["beta"], params["psi"]
    )  # fmt: skip
    for slot, name in zip(_BASE_SLOTS, NAMES[LINEAR:], strict=True):
        row[slot] = params[name]
    return row


def model_force(params, curve: TwoSphereCurve, setup: TwoSphereSetup, template,
                effects=None) -> np.ndarray:
    """The law's force at every measured sample of ``curve`` (``effects``: a packed effect
    row, none by default)."""
    time, overlap, first = imposed_history(setup, curve)
    row = packed_row(params, template)
    force = burger_response(time, overlap, setup.core_radius_m, setup.paste_thickness_m, row,
                            effects)
    return force[first:]


def r_squared(model: np.ndarray, measured: np.ndarray) -> float:
    """1 − SS_res/SS_tot, model and measurement at equal displacements (paper §5)."""
    ss_res = float(np.sum((model - measured) ** 2))
    ss_tot = float(np.sum((measured - measured.mean()) ** 2))
    return 1.0 - ss_res / ss_tot


@dataclass(frozen=True)
class FitResult:
    params: dict[str, float]
    std_error: dict[str, float]  # 1 s.d., in the parameter's own units (SI)
    r2: float
    starts: int
    starts_at_best: int  # starts whose optimum is within 1 % of the best cost
    at_bound: tuple[str, ...]  # parameters that ended on a bound (poorly determined)


#: the Latin hypercube of the calibration's default 16 starts (``start`` and 15 more); a
#: longer multi-start adds whole hypercubes of the next seeds after it
BLOCK = 15


def start_points(start: dict, starts: int, seed: int = 0) -> list[np.ndarray]:
    """``start`` (clipped into the bounds) and a seeded Latin hypercube of ``starts`` − 1
    more: the multi-start of every Burger fit.

    Beyond ``BLOCK`` + 1 starts the set is nested: the first ``BLOCK`` + 1 are the default's,
    followed by hypercubes of ``BLOCK`` points of seeds ``seed`` + 1, + 2, ... (the last one
    cut), so more starts never find a worse optimum than fewer. Fewer starts are a hypercube
    of their own count, as before (one of 4 is not part of one of 16)."""
    first = np.clip(to_vector(start), LOWER, UPPER)
    if starts <= 1:  # scipy's scale refuses an empty sample
        return [first]
    more = starts - 1
    if more <= BLOCK:
        unit = qmc.LatinHypercube(len(NAMES), seed=seed).random(more)
    else:
        unit = np.vstack([qmc.LatinHypercube(len(NAMES), seed=seed + b).random(BLOCK)
                          for b in range(math.ceil(more / BLOCK))])[:more]
    return [first, *qmc.scale(unit, LOWER, UPPER)]


def fit_curve(
    curve: TwoSphereCurve, setup: TwoSphereSetup, template: np.ndarray, start: dict, starts: int,
    seed: int = 0,
) -> FitResult:  # fmt: skip
    scale = float(np.abs(curve.force_N).max())

    def residual(x):
        return (model_force(to_params(x), curve, setup, template) - curve.force_N) / scale

    results = [
        least_squares(residual, x0, bounds=(LOWER, UPPER), x_scale=UPPER - LOWER, diff_step=1e-3)
        for x0 in start_points(start, starts, seed)
    ]
    best = min(results, key=lambda r: r.cost)
    params = to_params(best.x)
    near = int(sum(r.cost <= 1.01 * best.cost for r in results))
    on_bound = tuple(
        n for n, x, lo, hi in zip(NAMES, best.x, LOWER, UPPER, strict=True)
        if min(x - lo, hi - x) < 1e-6 * (hi - lo)
    )  # fmt: skip
    return FitResult(
        params=params,
        std_error=_std_error(best, params),
        r2=r_squared(model_force(params, curve, setup, template), curve.force_N),
        starts=len(results),
        starts_at_best=near,
        at_bound=on_bound,
    )


def _std_error(best, params: dict[str, float]) -> dict[str, float]:
    """Linearised standard errors, mapped from x (log10 for the bases) to the parameters.

    cov = s² V S⁻² Vᵀ from the SVD J = U S Vᵀ. A singular value below ``UNDETERMINED`` × the
    largest is a direction the data do not constrain: every parameter with a share in it gets an
    infinite error (a pseudo-inverse would silently report it as exact). The residuals are
    scaled by the curve's largest |F|; that factor cancels between s² and S⁻².
    """
    jac = best.jac
    dof = max(jac.shape[0] - jac.shape[1], 1)
    s2 = 2.0 * best.cost / dof  # least_squares' cost is ½ Σ r²
    _, sing, vt = np.linalg.svd(jac, full_matrices=False)
    null = sing <= UNDETERMINED * sing.max()
    variance_x = (vt[~null].T ** 2) @ (s2 / sing[~null] ** 2)
    undetermined = np.any(np.abs(vt[null]) > NULL_SHARE, axis=0)
    sigma_x = np.where(undetermined, math.inf, np.sqrt(variance_x))
    out = {}
    for k, name in enumerate(NAMES):
        out[name] = float(sigma_x[k] if k < LINEAR else params[name] * math.log(10) * sigma_x[k])
    return out
