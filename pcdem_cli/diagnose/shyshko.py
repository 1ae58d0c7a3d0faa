"""``pcdem diagnose shyshko``: the two-sphere curves at several speeds against the Burger law.

1. Fit the law alone on the fit speeds (default: the fastest and the slowest, as the paper's
   range ends) and map where it misses on every speed (``disagreement``).
2. Forward selection: for every candidate effect that applies to the two-sphere test, fit the
   current model (the law and the effects named so far) with the candidate added, on the fit
   speeds, and score it on the held-out speeds (``select``). Name the winner, add it to the
   model, map the residual again, and try the remaining candidates on what is left; stop when
   none passes. The richer forms (the Herschel-Bulkley film) are tried only when no simple
   candidate passes (``_groups``). After each naming, an earlier effect the new one made of
   nothing is dropped (``_backward``).
3. The patch guard: before a second effect is named, each effect named so far that has a
   richer form (``candidates.RICHER``: its shape parameters freed, e.g. the squeeze film as a
   Herschel-Bulkley film) is refitted in that form in its place. If the richer form explains
   the same held-out gap (within ``select.SAME_GAP`` of the two effects'), the second effect
   only patched the first one's shape: the richer form is named instead, and the report says
   so. Two effects that together are the form (``candidates.PARTS``) are refitted from the
   form's optimum first, and give way only if the form does better by the naming rule.
   Effects a named richer form contains are not offered again, nor the richer form of a named
   effect beside it (the same film twice).
4. Report the sequence: each named effect with its values and the gaps before and after it.

A round's candidate fits are independent: they run in worker processes (one per core; the
longest first), each fit the same computation as in one process, so the result does not
depend on the number of workers or the order they finish in.
"""

import math
import os
from contextlib import nullcontext
from dataclasses import dataclass

import numpy as np

from ..calibrate.burger_fit import r_squared
from ..calibrate.two_sphere_setup import TwoSphereSetup
from ..errors import UserError
from ..io.two_sphere_csv import TwoSphereData
from ..worker_pool import worker_pool
from . import disagreement as dis
from .candidates import (
    PARTS,
    RICHER,
    RICHER_FORMS,
    TWO_SPHERE,
    holding,
    redundant,
    two_sphere_candidates,
)
from .select import (
    MAX_HELDOUT_RATIO,
    MIN_GAP_OVER_NOISE_CONTACT,
    SAME_GAP,
    TIE,
    bic,
    decide,
    gap,
    named_step,
)
from .two_sphere_fit import JointFit, fit_base, fit_effects, fit_with, refit_from, without


@dataclass
class Diagnosis:
    data: TwoSphereData
    fit_speeds: list[float]
    heldout_speeds: list[float]
    noise: float  # mean noise σ / peak over the curves
    base: JointFit
    fits: dict[str, JointFit]  # first round: candidate effect -> the law with it
    candidates: list[dict]  # first round's rows (the law alone + each candidate)
    disagreements: list[dict]
    disagreement_rows: list[dict]
    named_effects: list[dict]  # the forward selection, in the order added (``select.named_step``)
    final: JointFit  # the law with every named effect
    r2: dict[str, dict[float, float]]  # "no effect" / effect (first round) / "final"
    models: dict  # None (the law alone), effect (first round) or "final" -> speed -> force
    rounds: list[list[dict]]  # every round's candidate rows
    final_heldout_gap: float
    setup: TwoSphereSetup = TwoSphereSetup()

    @property
    def named_effect(self) -> str | None:
        """The first named effect (what a single-effect diagnosis named)."""
        return self.named_effects[0]["effect"] if self.named_effects else None

    @property
    def gap_before(self) -> float:
        """Held-out gap of the law alone."""
        return self.candidates[0]["gap_heldout_before"] if self.candidates else math.nan

    @property
    def gap_after(self) -> float:
        """Held-out gap with every named effect (the law alone's when none is named)."""
        return self.final_heldout_gap

    def model(self, effect: str | None) -> dict[float, np.ndarray]:
        """Force at every sample of every speed: the law alone (None), with one effect
        (first round) or with every named effect ("final")."""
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


@dataclass
class _Split:
    data: TwoSphereData
    fit_s: list[float]
    held_s: list[float]
    setup: TwoSphereSetup

    def model(self, fit: JointFit) -> dict[float, np.ndarray]:
        return {s: fit.force(self.data.curves[s], self.setup) for s in self.data.speeds()}

    def gaps(self, model) -> tuple[float, float]:
        """(fit, held-out) gap of a model."""
        curves = self.data.curves
        return (gap([curves[s] for s in self.fit_s], [model[s] for s in self.fit_s]),
                gap([curves[s] for s in self.held_s], [model[s] for s in self.held_s]))


POLISH_ROUNDS = 3
#: a refit of the current model counts as better when it lowers the cost by this share
POLISH_GAIN = 0.01


def _fit_all(cands, current: JointFit, curves, setup, pool) -> dict[str, JointFit]:
    """Every candidate added to ``current``, in worker processes when ``pool`` is given."""
    if pool is None:
        return {c.effect: fit_with(c, current, curves, setup) for c in cands}
    longest_first = sorted(cands, key=lambda c: -len(c.starts()))
    futures = {c.effect: pool.submit(fit_with, c, current, curves, setup)
               for c in longest_first}
    return {c.effect: futures[c.effect].result() for c in cands}


def _round(split: _Split, current: JointFit, cands, noise: float, pool=None):
    """Every candidate added to ``current``: (rows with decisions, fits, models, named, the
    current model as compared).

    A candidate that passes is checked against its own optimum: the current model is refitted
    from there (the candidate's values dropped), so a candidate cannot win by having found a
    better optimum of the law it shares rather than by its own term; if that refit is better,
    it becomes the current model and the candidates are fitted from it and judged again (at
    most ``POLISH_ROUNDS`` times).
    """
    curves = [split.data.curves[s] for s in split.fit_s]
    for attempt in range(POLISH_ROUNDS):
        fits = _fit_all(cands, current, curves, split.setup, pool)
        models = {e: split.model(f) for e, f in fits.items()}
        rows, named = _judge(split, current, cands, fits, models, noise)
        if attempt == POLISH_ROUNDS - 1:
            break
        polished = current
        for row in rows:
            if row["passes"]:
                polished = refit_from(polished, fits[row["effect"]], curves, split.setup)
        if polished.cost >= (1.0 - POLISH_GAIN) * current.cost:
            break
        current = polished
    return rows, fits, models, named, current


def _judge(split: _Split, current: JointFit, cands, fits, models, noise: float):
    now_fit, now_held = split.gaps(split.model(current))
    now_bic = bic(current.cost, current.n_samples, current.n_params)
    rows = []
    for cand in cands:
        fit, model = fits[cand.effect], models[cand.effect]
        after_fit, after_held = split.gaps(model)
        rows.append({"effect": cand.effect, "params": fit.effects[cand.effect],
                     "gap_fit_before": now_fit, "gap_fit_after": after_fit,
                     "gap_heldout_before": now_held, "gap_heldout_after": after_held,
                     "bic": bic(fit.cost, fit.n_samples, fit.n_params)})
    named = decide(rows, now_bic, now_held, noise, MIN_GAP_OVER_NOISE_CONTACT)
    for row in rows:
        row["score"] = row["bic"] - now_bic  # ΔBIC on the fit data (negative: better)
    rows.sort(key=lambda r: r["gap_heldout_after"])
    return rows, named


def _groups(left) -> list[list]:
    """The candidates of a round, in the order they are tried: the simple forms, then (only
    if none of them passes) the richer forms (``candidates.RICHER``). A richer form fitted
    beside the simple ones takes up part of a second effect through its shape (measured: a
    meniscus hidden beside a squeeze film, fitted 38 % low after the Herschel-Bulkley film
    took a yield stress of 0.2 Pa); it enters the model through the patch guard when a simple
    form needs patching, or here when no simple form explains anything."""
    simple = [c for c in left if c.effect not in RICHER_FORMS]
    richer = [c for c in left if c.effect in RICHER_FORMS]
    return [g for g in (simple, richer) if g]


def _guard(split: _Split, current: JointFit, patched: JointFit, second: str, pool):
    """The richer form of an effect of ``current`` that explains the held-out gap of
    ``patched`` (``current`` with ``second`` added) as well, or None: (its fit, its model, the
    effect it replaces, its held-out gap, the gap with ``second``); and the pair's fit. A first
    effect that is, with ``second``, the richer form at its default shape
    (``candidates.PARTS``) gives way only if the form, its shape free, shrinks the held-out
    gap as the naming rule asks of an effect (``select.MAX_HELDOUT_RATIO``): the pair is that
    form already, whose fit starts from the pair's values, and the pair is refitted from the
    form's optimum before it is judged (the pair's fit is then that refit, if it is better)."""
    curves = [split.data.curves[s] for s in split.fit_s]
    trials, bounds, back = {}, {}, {}
    for first in current.effects:
        if first not in RICHER or RICHER[first][0] in current.effects:
            continue
        richer, embed = RICHER[first]
        if redundant(richer, [e for e in current.effects if e != first]):
            continue  # beside another special case of it: the same film twice
        start = embed(current.effects[first]) if embed else None
        joint = PARTS.get(frozenset((first, second)))
        bounds[first] = 1.0 + SAME_GAP if joint is None else MAX_HELDOUT_RATIO
        if joint is not None:
            to_form, back[first] = joint
            start = to_form({first: current.effects[first], second: patched.effects[second]})
        args = (holding(TWO_SPHERE[richer], split.setup), without(current, first), curves,
                split.setup, start)
        trials[first] = pool.submit(fit_with, *args) if pool else fit_with(*args)
    forms = {}
    for first, trial in trials.items():
        fit = trial.result() if pool else trial
        model = split.model(fit)
        forms[first] = (fit, model, split.gaps(model)[1])
    with_second = split.gaps(split.model(patched))[1]
    for first, to_pair in back.items():
        fit, _, held = forms[first]
        if held <= bounds[first] * with_second:
            refit = _pair_from_form(patched, fit, to_pair(fit.effects[RICHER[first][0]]),
                                    curves, split.setup)
            if refit is not patched:
                patched, with_second = refit, split.gaps(split.model(refit))[1]
    best = None
    for first, (fit, model, held) in forms.items():
        if held <= bounds[first] * with_second and (best is None or held < best[3]):
            best = (fit, model, first, held, with_second)
    return best, patched


def _pair_from_form(pair: JointFit, form: JointFit, values: dict, curves, setup) -> JointFit:
    """``pair`` refitted from the richer form's optimum (the law's values and the form's as
    the pair's, ``values``), kept only if it is better."""
    refit = fit_effects(pair.candidates, {**pair.effects, **values}, [form.burger], curves,
                        setup)
    return refit if refit.cost < pair.cost else pair


def _refitted(row: dict, pair: JointFit, model, split: _Split) -> dict:
    """The named candidate's row with the figures of its pair refitted from the richer form's
    optimum (``_guard``)."""
    now_bic = row["bic"] - row["score"]
    fit_gap, held_gap = split.gaps(model)
    row.update(params=pair.effects[row["effect"]], gap_fit_after=fit_gap,
               gap_heldout_after=held_gap, bic=bic(pair.cost, pair.n_samples, pair.n_params))
    row["score"] = row["bic"] - now_bic
    row["decision"] = "named (refitted from the richer form's optimum, which does no better)"
    return row


def _backward(split: _Split, current: JointFit, steps: list) -> JointFit:
    """The backward step, after ``steps[-1]`` is named: each effect named before it is
    refitted out (the model without it, fitted from the current optimum) and dropped if the
    held-out gap without it is within ``select.TIE`` of the gap with it, a term the later
    effect has made of nothing. The last step records what it dropped.

    A tie, not the naming rule run backwards: an effect that still explains some of the gap,
    if less than the rule asks of a new one, stays (measured: the Herschel-Bulkley film beside
    a hidden power-law film explains 8.6 %, and dropping it leaves the model further from the
    truth)."""
    curves = [split.data.curves[s] for s in split.fit_s]
    held_with = split.gaps(split.model(current))[1]
    for step in list(steps[:-1]):
        effect = step["effect"]
        if effect not in current.effects:
            continue
        reduced = without(current, effect)
        reduced = fit_effects(reduced.candidates, reduced.effects, [current.burger], curves,
                              split.setup)
        held_without = split.gaps(split.model(reduced))[1]
        if held_without <= (1.0 + TIE) * held_with:
            steps.remove(step)
            steps[-1].setdefault("dropped", []).append(
                {"effect": effect, "gap_heldout_without": held_without,
                 "gap_heldout_with": held_with})
            current, held_with = reduced, held_without
    return current


def _guarded_step(step: dict, first: str, richer_fit: JointFit, model, current: JointFit,
                  second: str, held: float, with_second: float, split: _Split) -> dict:
    """The named step of ``first`` rewritten as its richer form's, with the guard's note. Its
    "after" figures are the model's with the richer form in place (``current`` with it in
    place of ``first``); its ΔBIC is from the model before the step."""
    richer = RICHER[first][0]
    n = current.n_samples
    change = (bic(richer_fit.cost, n, richer_fit.n_params)
              - bic(current.cost, n, current.n_params))
    return {**step, "effect": richer, "params": richer_fit.effects[richer],
            "gap_fit_after": split.gaps(model)[0],
            "gap_heldout_after": held, "delta_bic": step["delta_bic"] + change,
            "guard": f"{second} only patched {first}'s shape: {richer} in its place explains "
                     f"the held-out gap as well ({held:.4f} against {with_second:.4f} with "
                     f"{first} and {second})"}


def diagnose_shyshko(data: TwoSphereData, fit_speeds: list[float] | None = None,
                     starts: int = 12, seed: int = 0,
                     setup: TwoSphereSetup = TwoSphereSetup(), progress=None,
                     candidates: list[str] | None = None,
                     workers: int | None = None) -> Diagnosis:
    """``candidates``: only these effects (default: every one that applies); ``workers``:
    processes for a round's candidate fits (default: the cores; 1: this process only)."""
    workers = min(workers or os.cpu_count() or 1, len(two_sphere_candidates(candidates)))
    with worker_pool(workers) if workers > 1 else nullcontext() as pool:
        return _diagnose(data, fit_speeds, starts, seed, setup, progress, candidates, pool)


def _diagnose(data, fit_speeds, starts, seed, setup, progress, candidates, pool) -> Diagnosis:
    fit_s, held_s = choose_speeds(data, fit_speeds)
    split = _Split(data, fit_s, held_s, setup)
    noise = float(np.mean([dis.noise_sigma(c.force_N) / np.abs(c.force_N).max()
                           for c in data.curves.values()]))
    base = fit_base([data.curves[s] for s in fit_s], setup, starts, seed)
    base_model = split.model(base)
    rows_map = dis.disagreement_map(data.curves, base_model)
    models, r2 = {None: base_model}, {"no effect": _r2(data, base_model)}
    left = two_sphere_candidates(candidates, setup)
    current, steps, rounds = base, [], []
    first_fits: dict[str, JointFit] = {}
    while left:
        named = None
        for group in _groups(left):
            if progress:
                progress(f"round {len(rounds) + 1}: {len(group)} candidates on "
                         + (" + ".join(["law", *current.effects]) or "law"))
            rows, fits, round_models, named, current = _round(split, current, group, noise,
                                                              pool)
            rounds.append(rows)
            if not steps:
                if current is not base:  # the law alone, refitted from a candidate's optimum
                    base, base_model = current, split.model(current)
                    rows_map = dis.disagreement_map(data.curves, base_model)
                    models[None], r2["no effect"] = base_model, _r2(data, base_model)
                first_fits.update(fits)
                for effect, model in round_models.items():
                    models[effect], r2[effect] = model, _r2(data, model)
            if named is not None:
                break
        if named is None:
            break
        guarded, pair = (_guard(split, current, fits[named], named, pool) if steps
                         else (None, fits[named]))
        if guarded:
            richer_fit, model, first, held, with_second = guarded
            k = next(i for i, st in enumerate(steps) if st["effect"] == first)
            steps[k] = _guarded_step(steps[k], first, richer_fit, model, current, named, held,
                                     with_second, split)
            row = next(r for r in rows if r["effect"] == named)
            row["decision"] = f"not named: {steps[k]['guard']}"
            current = richer_fit
            steps[k]["misses_after"] = [m["description"] for m in dis.describe(
                dis.disagreement_map(data.curves, model))]
            left = [c for c in left if c.effect != steps[k]["effect"]]
        else:
            current, row = pair, next(r for r in rows if r["effect"] == named)
            model = round_models[named]
            if pair is not fits[named]:
                model = split.model(pair)
                row = _refitted(row, pair, model, split)
            misses = dis.describe(dis.disagreement_map(data.curves, model))
            steps.append(named_step(row, misses))
            left = [c for c in left if c.effect != named]
            current = _backward(split, current, steps)
        left = [c for c in left if not redundant(c.effect, [st["effect"] for st in steps])]
    models["final"] = split.model(current)
    r2["final"] = _r2(data, models["final"])
    return Diagnosis(data, fit_s, held_s, noise, base, first_fits, rounds[0] if rounds else [],
                     dis.describe(rows_map), rows_map, steps, current, r2, models, rounds,
                     split.gaps(models["final"])[1], setup)


def _r2(data: TwoSphereData, model: dict[float, np.ndarray]) -> dict[float, float]:
    return {s: r_squared(model[s], data.curves[s].force_N) for s in data.speeds()}
