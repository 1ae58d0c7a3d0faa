"""``pcdem diagnose compaction``: simulated specimens of a mix against its measured curves.

1. Split the measured specimens into a fit half and a held-out half (alternately, by file
   name), and give the simulation two disjoint sets of seeds likewise: a candidate is judged
   on measured specimens and on packings it never saw.
2. Simulate the model's fit seeds and map where its curves miss the fit specimens
   (``compaction_map``).
3. For every candidate effect that applies to a specimen, fit its magnitude by trials on a
   log scale (``TRIALS`` over its bounds, then the two midpoints around the best), each trial
   the fit seeds with the effect on; then simulate the held-out seeds at the fitted value.
4. Name the winner with the rules of ``select`` (information criterion on the fit half with
   the specimen scatter as the noise, held-out gap, a gap to explain), or none.
5. Forward selection: with an effect named, the model with it on is the new reference (its fit
   and held-out curves are already simulated) and the remaining candidates are tried on what
   is left, until none passes.

Every trial costs whole specimens, so this is the expensive diagnosis: 2 × seeds for the
model, then per round candidates × (TRIALS + 3) × seeds specimens at most, in worker
processes (``expected_specimens``; the command prints it and an estimate of the time before it
starts). docs/diagnose.md gives measured costs.
"""

import time
from dataclasses import dataclass, field

import numpy as np

from ..config.mix import MixConfig
from ..config.overrides import with_effects
from ..errors import UserError
from ..io.compaction_csv import MeasuredSpecimen
from ..measure.press_curve import StressStrain
from ..protocols.specimen.curves import specimen_curves
from . import compaction_map as cmap
from .candidates import Candidate, specimen_candidates
from .select import decide, named_step

TRIALS = 4


@dataclass
class CompactionDiagnosis:
    mix: str
    measured_fit: list[MeasuredSpecimen]
    measured_heldout: list[MeasuredSpecimen]
    seeds_fit: list[int]
    seeds_heldout: list[int]
    grid: np.ndarray
    stated_error: float | None
    base_fit: cmap.Residual
    base_heldout: cmap.Residual
    candidates: list[dict]  # first round's rows (each candidate on the model as configured)
    disagreements: list[dict]
    disagreement_rows: list[dict]
    named_effects: list[dict]  # the forward selection, in the order added
    #: None (the model as configured), effect (first round) or "final" -> "fit" / "heldout"
    #: -> simulated curves
    curves: dict = field(default_factory=dict)
    failures: list[str] = field(default_factory=list)
    simulated_specimens: int = 0
    rounds: list[list[dict]] = field(default_factory=list)

    @property
    def named_effect(self) -> str | None:
        return self.named_effects[0]["effect"] if self.named_effects else None

    @property
    def gap_before(self) -> float:
        """Held-out gap of the model as configured."""
        return self.base_heldout.gap

    @property
    def gap_after(self) -> float:
        """Held-out gap with every named effect (= gap_before when none)."""
        return self.named_effects[-1]["gap_heldout_after"] if self.named_effects \
            else self.gap_before

    @property
    def noise(self) -> float:
        return self.base_heldout.noise_level


def split_measured(measured: list[MeasuredSpecimen]):
    if len(measured) < 2:
        raise UserError(f"the diagnosis needs at least two measured specimens (fit on some, "
                        f"judge on the others); found {len(measured)}")
    ordered = sorted(measured, key=lambda m: m.name)
    return ordered[0::2], ordered[1::2]



class Simulator:
    """Runs specimens, counts them, keeps the failures' messages, tells the progress."""

    def __init__(self, workers: int | None, progress=None, expected: int = 0):
        self.workers, self.progress, self.expected = workers, progress, expected
        self.count = 0
        self.failures: list[str] = []
        self.start = time.perf_counter()

    def _tell(self, label: str, n: int) -> None:
        if not self.progress:
            return
        elapsed = time.perf_counter() - self.start
        line = f"[diagnose] {label}: {n} specimens ({self.count} of ~{self.expected} done"
        if self.count:
            eta = elapsed / self.count * max(self.expected - self.count, 0)
            line += f", {elapsed:.0f} s elapsed, ETA {eta:.0f} s"
        self.progress(line + ")")

    def curves(self, cfgs: list[MixConfig], seeds: list[int], label: str
               ) -> list[list[StressStrain] | None]:
        """Per config, the curves of ``seeds``; None where a specimen blew up."""
        jobs = [(c, s) for c in cfgs for s in seeds]
        self._tell(label, len(jobs))
        out = specimen_curves(jobs, self.workers)
        self.count += len(jobs)
        per_cfg = []
        for k in range(len(cfgs)):
            chunk = out[k * len(seeds):(k + 1) * len(seeds)]
            bad = [c for c in chunk if isinstance(c, str)]
            self.failures += [f"{label}: {m}" for m in bad]
            usable = not bad and all(c.strain.size >= 2 for c in chunk)
            per_cfg.append(chunk if usable else None)
        return per_cfg


def _residual(measured: cmap.LogEnsemble, curves, grid) -> cmap.Residual | None:
    if curves is None:
        return None
    return cmap.residual(measured, cmap.log_ensemble(curves, grid), grid)


def fit_candidate(cand: Candidate, cfg: MixConfig, sim: Simulator, seeds: list[int],
                  measured: cmap.LogEnsemble, grid: np.ndarray, trials: int):
    """(fitted fields, fit residual, fit curves) at the best trial value."""
    (fld,) = cand.fitted
    tried: dict[float, tuple] = {}

    def evaluate(xs):
        xs = [x for x in xs if x not in tried]
        cfgs = [with_effects(cfg, {cand.effect: cand.fields([x])}) for x in xs]
        for x, curves in zip(xs, sim.curves(cfgs, seeds, cand.effect), strict=True):
            tried[x] = (_residual(measured, curves, grid), curves)

    def best():
        ok = {x: v for x, v in tried.items() if v[0] is not None}
        return min(ok, key=lambda x: ok[x][0].gap) if ok else None

    coarse = list(np.linspace(fld.lower, fld.upper, trials))
    evaluate(coarse)
    x0 = best()
    if x0 is None:
        return None, None, None
    step = coarse[1] - coarse[0]
    evaluate([x for x in (x0 - 0.5 * step, x0 + 0.5 * step) if fld.lower <= x <= fld.upper])
    x = best()
    return cand.fields([x]), tried[x][0], tried[x][1]


def expected_specimens(seeds: int, candidates: int, trials: int = TRIALS) -> int:
    """Specimens of a diagnosis that names nothing: the model, then one round (each later round
    adds at most this round's count less one candidate's)."""
    return 2 * seeds + candidates * (trials + 3) * seeds


def diagnose_compaction(cfg: MixConfig, measured: list[MeasuredSpecimen], seeds: int = 3,
                        candidates: list[str] | None = None, trials: int = TRIALS,
                        stated_error: float | None = None, workers: int | None = None,
                        progress=None, max_effects: int | None = None) -> CompactionDiagnosis:
    """``max_effects``: stop after naming this many (each round costs whole specimens)."""
    fit_m, held_m = split_measured(measured)
    first = cfg.numerics.seed
    seeds_fit = list(range(first, first + seeds))
    seeds_held = list(range(first + seeds, first + 2 * seeds))
    grid = cmap.strain_grid([m.curve for m in fit_m])
    meas_fit = cmap.log_ensemble([m.curve for m in fit_m], grid, stated_error)
    meas_held = cmap.log_ensemble([m.curve for m in held_m], grid, stated_error)
    left = [c for c in specimen_candidates(candidates) if c.effect not in cfg.contact.effects]
    sim = Simulator(workers, progress, expected_specimens(seeds, len(left), trials))
    (base_curves,) = sim.curves([cfg], seeds_fit + seeds_held, "model as configured")
    if base_curves is None:
        raise UserError(f"{cfg.name}: the model as configured does not run: "
                        + "; ".join(sim.failures))
    ref = _Reference(cfg, {}, _residual(meas_fit, base_curves[:seeds], grid),
                     _residual(meas_held, base_curves[seeds:], grid))
    base = ref
    rows_map = cmap.disagreement_map(ref.fit, cfg.name)
    curves = {None: {"fit": base_curves[:seeds], "heldout": base_curves[seeds:]}}
    rounds, steps = [], []
    while left:
        rows, found = _round(ref, left, sim, seeds_fit, seeds_held, meas_fit, meas_held, grid,
                             trials)
        rounds.append(rows)
        if not steps:
            curves.update({e: {"fit": f[2], "heldout": f[3]} for e, f in found.items()})
        named = next((r["effect"] for r in rows if r["decision"] == "named"), None)
        if named is None:
            break
        fields, res_fit, fit_curves, held_curves, res_held = found[named]
        row = next(r for r in rows if r["effect"] == named)
        steps.append(named_step(row, cmap.describe(cmap.disagreement_map(res_fit, cfg.name))))
        effects = {**ref.effects, named: fields}
        ref = _Reference(with_effects(cfg, effects), effects, res_fit, res_held)
        curves["final"] = {"fit": fit_curves, "heldout": held_curves}
        left = [c for c in left if c.effect != named]
        if max_effects is not None and len(steps) >= max_effects:
            break
        if progress:
            progress(f"[diagnose] named {named}; trying the {len(left)} others on what is left")
    return CompactionDiagnosis(cfg.name, fit_m, held_m, seeds_fit, seeds_held, grid,
                               stated_error, base.fit, base.heldout,
                               rounds[0] if rounds else [], cmap.describe(rows_map), rows_map,
                               steps, curves, sim.failures, sim.count, rounds)


@dataclass
class _Reference:
    """The model a round adds candidates to: its config, the effects named so far, and its
    residuals on the fit and held-out halves."""
    cfg: MixConfig
    effects: dict
    fit: cmap.Residual
    heldout: cmap.Residual


def _round(ref: _Reference, cands, sim, seeds_fit, seeds_held, meas_fit, meas_held, grid,
           trials):
    """Each candidate added to ``ref``: (rows with decisions, effect -> (fields, fit residual,
    fit curves, held-out curves, held-out residual))."""
    rows, found = [], {}
    for cand in cands:
        fields, res_fit, fit_curves = fit_candidate(cand, ref.cfg, sim, seeds_fit, meas_fit,
                                                    grid, trials)
        if fields is None:
            continue
        held_curves = sim.curves([with_effects(ref.cfg, {cand.effect: fields})], seeds_held,
                                 f"{cand.effect} held out")[0]
        res_held = _residual(meas_held, held_curves, grid)
        if res_held is None:
            continue
        found[cand.effect] = (fields, res_fit, fit_curves, held_curves, res_held)
        rows.append({"effect": cand.effect, "params": fields,
                     "gap_fit_before": ref.fit.gap, "gap_fit_after": res_fit.gap,
                     "gap_heldout_before": ref.heldout.gap, "gap_heldout_after": res_held.gap,
                     "bic": res_fit.score(len(ref.effects) + len(cand.fitted))})
    ref_score = ref.fit.score(len(ref.effects))
    decide(rows, ref_score, ref.heldout.gap, ref.heldout.noise_level)
    for row in rows:
        row["score"] = row["bic"] - ref_score  # Δ(χ² + k ln n) on the fit half
    rows.sort(key=lambda r: r["gap_heldout_after"])
    return rows, found
