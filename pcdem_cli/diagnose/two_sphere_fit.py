"""The Burger law (seven parameters, as in calibrate.burger_fit) plus any number of effects,
fitted jointly on several two-sphere curves.

Each curve's residual is scaled by its own largest |F|, so a slow speed (small forces) counts
as much as a fast one. The law alone: a multi-start from Table 2 and a Latin hypercube of
starts. With one more effect: from the previous optimum (the law and the effects already
added), with the new effect's values at a few starting levels, so the comparison with the
previous model is on equal footing.
"""

import math
from dataclasses import dataclass
from types import SimpleNamespace

import numpy as np
from scipy.optimize import least_squares

from ..calibrate import burger_fit as bf
from ..calibrate.shyshko import TABLE2
from ..calibrate.two_sphere_setup import TwoSphereSetup
from ..config.contact import ContactConfig
from ..io.two_sphere_csv import TwoSphereCurve
from ..laws import burger
from ..laws.effects import registry as effect_registry
from .candidates import Candidate

TEMPLATE = burger.pack(ContactConfig(scaling_K=1.0))  # Table 2 is absolute: K = 1
N_BURGER = len(bf.NAMES)


@dataclass(frozen=True)
class JointFit:
    candidates: tuple[Candidate, ...]  # the effects with the law, in the order added
    x: np.ndarray  # Burger coordinates, then each effect's
    cost: float  # ½ Σ scaled residuals² over the fitted curves
    n_samples: int

    @property
    def burger(self) -> dict:
        return bf.to_params(self.x[:N_BURGER])

    @property
    def effects(self) -> dict[str, dict]:
        """{effect: its Params fields}, in the order added."""
        tails = _tails(self.candidates, self.x)
        return {c.effect: c.fields(x) for c, x in zip(self.candidates, tails, strict=True)}

    @property
    def n_params(self) -> int:
        return self.x.size

    def effects_row(self):
        return effects_row(self.candidates, self.x)

    def force(self, curve: TwoSphereCurve, setup: TwoSphereSetup) -> np.ndarray:
        return bf.model_force(self.burger, curve, setup, TEMPLATE, self.effects_row())


def _tails(candidates, x) -> list[np.ndarray]:
    """Each candidate's coordinates of the joint vector ``x``."""
    out, k = [], N_BURGER
    for c in candidates:
        out.append(x[k:k + len(c.fitted)])
        k += len(c.fitted)
    return out


def effects_row(candidates, x):
    """The packed effect row of ``candidates`` at the joint coordinates ``x`` (None: none)."""
    if not candidates:
        return None
    return effect_registry.pack_effects({
        c.effect: effect_registry.get_effect(c.effect).Params.model_validate(c.fields(t))
        for c, t in zip(candidates, _tails(candidates, x), strict=True)})


def scaled_residuals(x, curves, setup, candidates):
    effects = effects_row(candidates, x)
    params = bf.to_params(x[:N_BURGER])
    return np.concatenate([
        (bf.model_force(params, c, setup, TEMPLATE, effects) - c.force_N)
        / float(np.abs(c.force_N).max()) for c in curves])  # fmt: skip


#: model evaluations a fit may take, its finite-difference Jacobians included: the fits that
#: converge take at most 465 (measured over a whole diagnosis); one that crawls along a flat
#: valley (measured: 3,000 evaluations in 80 s, a dashpot's coordinate moving 0.05 on its log
#: scale, the cost by 3 %) is cut here, at the best point it evaluated
MAX_EVALUATIONS = 600


class _OutOfBudget(Exception):
    pass


def _solve(x0, lower, upper, curves, setup, candidates):
    """least_squares with the calibration's coarse finite-difference step (1e-3), within
    ``MAX_EVALUATIONS``. A start it does not move from at all (``xtol`` met after its first
    trial steps: measured on a shear-thinning start next to the optimum, left at a cost 28
    times the optimum's) is solved again at scipy's own step, which reaches the optimum from
    there."""
    r = _budgeted(x0, lower, upper, (curves, setup, candidates), 1e-3)
    if np.array_equal(r.x, x0):
        r = _budgeted(x0, lower, upper, (curves, setup, candidates), None)
    return r


def _budgeted(x0, lower, upper, args, diff_step):
    """least_squares' result, or at ``MAX_EVALUATIONS`` the best point evaluated (x, cost)."""
    best = {"x": x0, "cost": math.inf, "n": 0}

    def residuals(x):
        if best["n"] == MAX_EVALUATIONS:
            raise _OutOfBudget
        best["n"] += 1
        r = scaled_residuals(x, *args)
        cost = 0.5 * float(r @ r)
        if cost < best["cost"]:
            best.update(x=np.array(x), cost=cost)
        return r

    try:
        return least_squares(residuals, x0, bounds=(lower, upper), x_scale=upper - lower,
                             diff_step=diff_step)
    except _OutOfBudget:
        return SimpleNamespace(x=best["x"], cost=best["cost"], nfev=best["n"])


def fit_base(curves: list[TwoSphereCurve], setup: TwoSphereSetup, starts: int,
             seed: int = 0) -> JointFit:
    best = min((_solve(x0, bf.LOWER, bf.UPPER, curves, setup, ())
                for x0 in bf.start_points(TABLE2, starts, seed)), key=lambda r: r.cost)
    return JointFit((), best.x, float(best.cost), _samples(curves))


def fit_with(candidate: Candidate, base: JointFit, curves: list[TwoSphereCurve],
             setup: TwoSphereSetup, extra_start: dict | None = None) -> JointFit:
    """``base`` (the law and the effects it has) with ``candidate`` added, refitted together
    from ``base``'s optimum; ``extra_start``: the candidate's Params fields to start from too
    (clipped into its bounds)."""
    cands = (*base.candidates, candidate)
    lower = np.concatenate([bf.LOWER, *(c.lower for c in cands)])
    upper = np.concatenate([bf.UPPER, *(c.upper for c in cands)])
    starts = candidate.starts()
    if extra_start is not None:
        starts = [np.clip(candidate.coordinates(extra_start), candidate.lower,
                          candidate.upper), *starts]
    pairs = [(base.x, start) for start in starts]
    reset = _reset_secondary(base)
    if reset is not None:
        pairs.append((reset, starts[len(starts) // 2]))
    best = min((_solve(np.concatenate([x0, start]), lower, upper, curves, setup, cands)
                for x0, start in pairs), key=lambda r: r.cost)
    return JointFit(cands, best.x, float(best.cost), _samples(curves))


def _reset_secondary(base: JointFit) -> np.ndarray | None:
    """``base``'s optimum with its effects' secondary fields (a cut-off, a yield's travel, a
    flow index) back at their starts, or None if they are there: fitted with one effect,
    they can sit where they mimic the next one (a thinning index for a meniscus, measured),
    and a new effect's fit from the optimum alone need not leave that valley. ``fit_with``
    starts from it once, with the new effect at its middle start."""
    reset, k = base.x.copy(), N_BURGER
    for c in base.candidates:
        for f in c.fitted:
            if f.start is not None:
                reset[k] = f.start
            k += 1
    return None if np.array_equal(reset, base.x) else reset


def without(fit: JointFit, effect: str) -> JointFit:
    """``fit``'s law and effects at its optimum, ``effect`` dropped (its cost unknown: nan)."""
    keep, x = [], [fit.x[:N_BURGER]]
    for c, t in zip(fit.candidates, _tails(fit.candidates, fit.x), strict=True):
        if c.effect != effect:
            keep.append(c)
            x.append(t)
    return JointFit(tuple(keep), np.concatenate(x), float("nan"), fit.n_samples)


def _samples(curves) -> int:
    return int(sum(c.force_N.size for c in curves))


def fit_effects(candidates: tuple[Candidate, ...], values: dict[str, dict],
                starts: list[dict], curves: list[TwoSphereCurve],
                setup: TwoSphereSetup) -> JointFit:
    """The law and ``candidates`` fitted together, from each Burger start of ``starts`` with
    the effects at ``values`` ({effect: Params fields}, clipped into the fitted bounds)."""
    lower = np.concatenate([bf.LOWER, *(c.lower for c in candidates)])
    upper = np.concatenate([bf.UPPER, *(c.upper for c in candidates)])
    tail = np.concatenate([c.coordinates(values[c.effect]) for c in candidates])
    best = min((_solve(np.clip(np.concatenate([bf.to_vector(b), tail]), lower, upper), lower,
                       upper, curves, setup, candidates) for b in starts),
               key=lambda r: r.cost)
    return JointFit(candidates, best.x, float(best.cost), _samples(curves))


def refit_from(fit: JointFit, other: JointFit, curves: list[TwoSphereCurve],
               setup: TwoSphereSetup) -> JointFit:
    """``fit``'s model refitted from ``other``'s optimum (``other`` is ``fit`` with effects
    added: their coordinates are dropped), kept only if it is better."""
    cands = fit.candidates
    lower = np.concatenate([bf.LOWER, *(c.lower for c in cands)])
    upper = np.concatenate([bf.UPPER, *(c.upper for c in cands)])
    r = _solve(np.clip(other.x[:fit.x.size], lower, upper), lower, upper, curves, setup, cands)
    return JointFit(cands, r.x, float(r.cost), fit.n_samples) if r.cost < fit.cost else fit
