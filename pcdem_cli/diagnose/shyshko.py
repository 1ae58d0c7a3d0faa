"""``pcdem diagnose shyshko``: the two-sphere curves at several speeds against the Burger law.

1. Fit the law alone on the fit speeds (default: the fastest and the slowest, as the paper's
   range ends) and map where it misses on every speed (``disagreement``).
2. For every candidate effect that applies to the two-sphere test, fit the law and the effect
   together on the fit speeds, and score both on the held-out speeds (``select``).
3. Name the winner, or none.
"""

from dataclasses import dataclass

import numpy as np

from ..calibrate.burger_fit import r_squared
from ..calibrate.two_sphere_setup import TwoSphereSetup
from ..errors import UserError
from ..io.two_sphere_csv import TwoSphereData
from . import disagreement as dis
from .candidates import two_sphere_candidates
from .select import bic, decide, gap
from .two_sphere_fit import JointFit, fit_base, fit_with


@dataclass
class Diagnosis:
    data: TwoSphereData
    fit_speeds: list[float]
    heldout_speeds: list[float]
    noise: float  # mean noise σ / peak over the curves
    base: JointFit
    fits: dict[str, JointFit]  # candidate effect -> its fit
    candidates: list[dict]
    disagreements: list[dict]
    disagreement_rows: list[dict]
    named_effect: str | None
    r2: dict[str, dict[float, float]]  # "no effect" / effect -> speed -> R²
    gap_before: float  # held out, the law alone
    gap_after: float  # held out, with the named effect (= gap_before when none)
    models: dict  # None (the law alone) or effect -> speed -> force at every sample
    setup: TwoSphereSetup = TwoSphereSetup()

    def model(self, effect: str | None) -> dict[float, np.ndarray]:
        """Force at every sample of every speed: the law alone (None) or with ``effect``."""
        return self.models[effect]


def choose_speeds(data: TwoSphereData, fit_speeds: list[float] | None):
    speeds = data.speeds()
    if len(speeds) < 3:
        raise UserError(f"{data.source}: the diagnosis needs at least three speeds (fit on "
                        f"some, judge on the others); found {len(speeds)}")
    fit = sorted(fit_speeds or [speeds[0], speeds[-1]], reverse=True)
    missing = [s for s in fit if s not in data.curves]
    if missing:
        raise UserError(f"{data.source}: --fit-speed {', '.join(f'{s:g}' for s in missing)} "
                        f"not in the data; speeds present: {', '.join(f'{s:g}' for s in speeds)}")
    held = [s for s in speeds if s not in fit]
    if not held:
        raise UserError(f"{data.source}: --fit-speed leaves no speed to judge on")
    return fit, held


def diagnose_shyshko(data: TwoSphereData, fit_speeds: list[float] | None = None,
                     starts: int = 12, seed: int = 0,
                     setup: TwoSphereSetup = TwoSphereSetup()) -> Diagnosis:
    fit_s, held_s = choose_speeds(data, fit_speeds)
    fit_curves = [data.curves[s] for s in fit_s]
    held_curves = [data.curves[s] for s in held_s]
    noise = float(np.mean([dis.noise_sigma(c.force_N) / np.abs(c.force_N).max()
                           for c in data.curves.values()]))
    base = fit_base(fit_curves, setup, starts, seed)
    base_model = {s: base.force(data.curves[s], setup) for s in data.speeds()}
    rows_map = dis.disagreement_map(data.curves, base_model)
    base_gap_fit = gap(fit_curves, [base_model[s] for s in fit_s])
    base_gap_held = gap(held_curves, [base_model[s] for s in held_s])
    base_bic = bic(base.cost, base.n_samples, base.n_params)
    fits, rows, r2 = {}, [], {"no effect": _r2(data, base_model)}
    models = {None: base_model}
    for cand in two_sphere_candidates():
        fit = fit_with(cand, base, fit_curves, setup)
        fits[cand.effect] = fit
        model = models[cand.effect] = {s: fit.force(data.curves[s], setup)
                                       for s in data.speeds()}
        r2[cand.effect] = _r2(data, model)
        rows.append({
            "effect": cand.effect, "params": fit.effect_fields,
            "gap_fit_before": base_gap_fit, "gap_fit_after": gap(fit_curves,
                                                                  [model[s] for s in fit_s]),
            "gap_heldout_before": base_gap_held,
            "gap_heldout_after": gap(held_curves, [model[s] for s in held_s]),
            "bic": bic(fit.cost, fit.n_samples, fit.n_params),
        })  # fmt: skip
    named = decide(rows, base_bic, base_gap_held, noise)
    for row in rows:
        row["score"] = row["bic"] - base_bic  # ΔBIC on the fit data (negative: better)
    rows.sort(key=lambda r: r["gap_heldout_after"])
    after = next((r["gap_heldout_after"] for r in rows if r["effect"] == named), base_gap_held)
    return Diagnosis(data, fit_s, held_s, noise, base, fits, rows, dis.describe(rows_map),
                     rows_map, named, r2, base_gap_held, after, models, setup)


def _r2(data: TwoSphereData, model: dict[float, np.ndarray]) -> dict[float, float]:
    return {s: r_squared(model[s], data.curves[s].force_N) for s in data.speeds()}
