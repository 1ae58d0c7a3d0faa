"""The Burger law (seven parameters, as in calibrate.burger_fit) plus at most one effect,
fitted jointly on several two-sphere curves.

Each curve's residual is scaled by its own largest |F|, so a slow speed (small forces) counts
as much as a fast one. Without an effect: a multi-start from Table 2 and a Latin hypercube of
starts. With an effect: from the no-effect optimum, with the effect's magnitude at a few
starting levels, so the comparison with "no effect" is on equal footing.
"""

from dataclasses import dataclass

import numpy as np
from scipy.optimize import least_squares

from ..calibrate import burger_fit as bf
from ..calibrate.shyshko import TABLE2
from ..calibrate.two_sphere_setup import TwoSphereSetup
from ..config.contact import ContactConfig
from ..io.two_sphere_csv import TwoSphereCurve
from ..laws import burger
from .candidates import Candidate

TEMPLATE = burger.pack(ContactConfig(scaling_K=1.0))  # Table 2 is absolute: K = 1
N_BURGER = len(bf.NAMES)


@dataclass(frozen=True)
class JointFit:
    candidate: Candidate | None
    x: np.ndarray  # Burger coordinates, then the effect's
    cost: float  # ½ Σ scaled residuals² over the fitted curves
    n_samples: int

    @property
    def burger(self) -> dict:
        return bf.to_params(self.x[:N_BURGER])

    @property
    def effect_fields(self) -> dict:
        return {} if self.candidate is None else self.candidate.fields(self.x[N_BURGER:])

    @property
    def n_params(self) -> int:
        return self.x.size

    def effects_row(self):
        return None if self.candidate is None else self.candidate.row(self.x[N_BURGER:])

    def force(self, curve: TwoSphereCurve, setup: TwoSphereSetup) -> np.ndarray:
        return bf.model_force(self.burger, curve, setup, TEMPLATE, self.effects_row())


def scaled_residuals(x, curves, setup, candidate):
    effects = None if candidate is None else candidate.row(x[N_BURGER:])
    params = bf.to_params(x[:N_BURGER])
    return np.concatenate([
        (bf.model_force(params, c, setup, TEMPLATE, effects) - c.force_N)
        / float(np.abs(c.force_N).max()) for c in curves])  # fmt: skip


def _solve(x0, lower, upper, curves, setup, candidate):
    return least_squares(scaled_residuals, x0, bounds=(lower, upper), x_scale=upper - lower,
                         diff_step=1e-3, args=(curves, setup, candidate))


def fit_base(curves: list[TwoSphereCurve], setup: TwoSphereSetup, starts: int,
             seed: int = 0) -> JointFit:
    best = min((_solve(x0, bf.LOWER, bf.UPPER, curves, setup, None)
                for x0 in bf.start_points(TABLE2, starts, seed)), key=lambda r: r.cost)
    return JointFit(None, best.x, float(best.cost), _samples(curves))


def fit_with(candidate: Candidate, base: JointFit, curves: list[TwoSphereCurve],
             setup: TwoSphereSetup) -> JointFit:
    lower = np.concatenate([bf.LOWER, candidate.lower])
    upper = np.concatenate([bf.UPPER, candidate.upper])
    best = min((_solve(np.concatenate([base.x, start]), lower, upper, curves, setup, candidate)
                for start in candidate.starts()), key=lambda r: r.cost)
    return JointFit(candidate, best.x, float(best.cost), _samples(curves))


def _samples(curves) -> int:
    return int(sum(c.force_N.size for c in curves))
