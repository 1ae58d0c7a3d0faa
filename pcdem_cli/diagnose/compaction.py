"""``pcdem diagnose compaction``: simulated specimens of a mix against its measured curves.

1. Split the measured specimens into a fit half and a held-out half (alternately, by file
   name), and give the simulation two disjoint sets of seeds likewise: a candidate is judged
   on measured specimens and on packings it never saw.
2. Simulate the model's fit seeds and map where its curves miss the fit specimens
   (``compaction_map``).
3. For every candidate effect that applies to a specimen, fit its magnitude by trials on a
   log scale (``TRIALS`` over its bounds, then the two midpoints around the best), each trial
   the fit seeds with the effect on; then simulate the held-out seeds at the fitted value.
   A candidate none of whose coarse trials shrinks the fit half's gap by ``EARLY_REJECT`` is
   rejected there, without refinements or held-out seeds. A round runs as three batches
   (every candidate's coarse trials, the refinements, the held-out seeds), each started
   longest first, so the cores stay busy across candidates.
4. Name the winner with the rules of ``select`` (information criterion on the fit half with
   the specimen scatter as the noise, held-out gap, a gap to explain), or none.
5. Forward selection: with an effect named, the model with it on is the new reference (its fit
   and held-out curves are already simulated) and the remaining candidates are tried on what
   is left, until none passes, or until what is named leaves the held-out gap within the
   third rule's floor (``_nothing_left``: no candidate of a further round could pass it, so
   that round is not run).

Every trial costs whole specimens, so this is the expensive diagnosis: 2 × seeds for the
model, then per round candidates × (TRIALS + 3) × seeds specimens at most, in worker
processes (the command prints the plan and an estimate of the time before it starts,
``_estimate``). With ``out`` every trial specimen is kept on disk as it ends
and a rerun reads it back (``compaction_trials``). docs/diagnose.md gives measured costs.
"""

import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..config.mix import MixConfig
from ..config.overrides import with_effects
from ..errors import UserError
from ..io.compaction_csv import MeasuredSpecimen
from ..measure.press_curve import StressStrain
from ..protocols.specimen.curves import specimen_curves
from . import compaction_map as cmap
from . import select
from .candidates import Candidate, specimen_candidates
from .compaction_trials import CostModel, Progress, TrialStore, check_plan, plan_of
from .select import decide, named_step

TRIALS = 4
#: a candidate none of whose coarse trials shrinks the fit half's gap by this share is
#: rejected there (``_Search.clearly_rejected``)
EARLY_REJECT = 0.05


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
    #: the estimate made before it started beside the measured time (``compaction_trials``)
    cost: dict = field(default_factory=dict)
    #: why the forward selection stopped before a round ran ("" when a round's decisions did)
    stopped: str = ""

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
    """Runs the trial specimens: kept in ``store`` (a rerun reads them back), each batch
    started longest first so that no core idles at its end while another finishes a long
    trial; counts them, keeps the failures' messages, tells ``progress``."""

    def __init__(self, workers: int | None, progress: Progress, store: TrialStore):
        self.workers, self.progress, self.store = workers, progress, store
        self.count = 0
        self.failures: list[str] = []

    def predicted(self, cfg: MixConfig) -> float:
        return self.store.cost(cfg)

    def curves(self, cfgs: list[MixConfig], seeds: list[int], label: str
               ) -> list[list[StressStrain] | None]:
        """Per config, the curves of ``seeds``; None where a specimen blew up."""
        jobs = [(c, s) for c in cfgs for s in seeds]
        if not jobs:
            return []
        predicted = [self.predicted(c) for c, _ in jobs]
        if self.progress.say:
            self.progress.say(f"[diagnose] {label}: {len(jobs)} specimens")
        out = specimen_curves(
            jobs, self.workers, [self.store.record(c, s) for c, s in jobs],
            lambda k, cost, ran: self.progress.done(predicted[k], cost.wall_s, ran),
            sorted(range(len(jobs)), key=lambda k: -predicted[k]))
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


@dataclass(eq=False)
class _Search:
    """One candidate's magnitude search on a reference: the values tried and what they gave."""
    cand: Candidate
    trials: int
    tried: dict = field(default_factory=dict)  # value -> (fit residual or None, curves)

    @property
    def fitted(self):
        return self.cand.fitted[0]  # a specimen candidate fits one magnitude

    def coarse(self) -> list[float]:
        return list(np.linspace(self.fitted.lower, self.fitted.upper, self.trials))

    def trial(self, cfg: MixConfig, x: float) -> MixConfig:
        return with_effects(cfg, {self.cand.effect: self.cand.fields([x])})

    def later_price(self, cost, cfg: MixConfig) -> float:
        """The planned price of a refinement or held-out specimen: its value is not known
        before the coarse trials have run, so the median of theirs (one stiff trial at a
        bound, which sets a short step, does not make every later one look as dear)."""
        return float(np.median([cost(self.trial(cfg, x)) for x in self.coarse()]))

    def best(self) -> float | None:
        ok = {x: v for x, v in self.tried.items() if v[0] is not None}
        return min(ok, key=lambda x: ok[x][0].gap) if ok else None

    def refinements(self) -> list[float]:
        """The two midpoints around the best coarse trial, within the range."""
        x0 = self.best()
        if x0 is None:
            return []
        step = (self.fitted.upper - self.fitted.lower) / (self.trials - 1)
        return [x for x in (x0 - 0.5 * step, x0 + 0.5 * step)
                if self.fitted.lower <= x <= self.fitted.upper and x not in self.tried]

    def clearly_rejected(self, gap_fit_before: float) -> bool:
        """No coarse trial shrinks the fit half's gap by ``EARLY_REJECT`` (the naming rule asks
        the held-out gap to shrink by 10 %): the refinements and the held-out run are
        skipped."""
        x0 = self.best()
        return x0 is not None and self.tried[x0][0].gap > (1.0 - EARLY_REJECT) * gap_fit_before


def _evaluate(sim: Simulator, cfg: MixConfig, wanted: dict, seeds: list[int], measured,
              grid, label: str) -> None:
    """Every (search, value) of ``wanted`` ({search: values}) on ``seeds``, as one batch."""
    items = [(s, x) for s, xs in wanted.items() for x in xs if x not in s.tried]
    cfgs = [s.trial(cfg, x) for s, x in items]
    for (search, x), curves in zip(items, sim.curves(cfgs, seeds, label), strict=True):
        search.tried[x] = (_residual(measured, curves, grid), curves)


def round_plan(cost, cfg: MixConfig, cands: list[Candidate], seeds: int,
               trials: int) -> list[float]:
    """Predicted one-core seconds of every specimen a round may run on ``cfg``: per candidate
    its coarse trials on the fit seeds, then two refinements and the held-out seeds (those
    priced as the median of its coarse trials, ``_Search.later_price``)."""
    plan = []
    for cand in cands:
        search = _Search(cand, trials)
        plan += [cost(search.trial(cfg, x)) for x in search.coarse() for _ in range(seeds)]
        plan += [search.later_price(cost, cfg)] * (3 * seeds)
    return plan


def diagnose_compaction(cfg: MixConfig, measured: list[MeasuredSpecimen], seeds: int = 3,
                        candidates: list[str] | None = None, trials: int = TRIALS,
                        stated_error: float | None = None, workers: int | None = None,
                        progress=None, max_effects: int | None = None,
                        out: Path | None = None, announce=None) -> CompactionDiagnosis:
    """``max_effects``: stop after naming this many (each round costs whole specimens).
    ``out``: where the trial specimens are kept (``compaction_trials``): a rerun into the same
    folder with the same question reads them back and runs only what is missing.
    ``announce(cost)``: told the estimate before anything runs."""
    fit_m, held_m = split_measured(measured)
    left = [c for c in specimen_candidates(candidates) if c.effect not in cfg.contact.effects]
    first = cfg.numerics.seed
    seeds_fit = list(range(first, first + seeds))
    seeds_held = list(range(first + seeds, first + 2 * seeds))
    store = TrialStore(out, CostModel())
    resumed = out is not None and check_plan(out, plan_of(
        cfg, measured, seeds, trials, [c.effect for c in left], stated_error))
    tracker, account = _estimate(cfg, left, seeds_fit, seeds_held, trials, workers, store,
                                 progress)
    account["resumed"] = resumed
    if announce:
        announce(account)
    sim = Simulator(workers, tracker, store)
    grid = cmap.strain_grid([m.curve for m in fit_m])
    meas_fit = cmap.log_ensemble([m.curve for m in fit_m], grid, stated_error)
    meas_held = cmap.log_ensemble([m.curve for m in held_m], grid, stated_error)
    (base_curves,) = sim.curves([cfg], seeds_fit + seeds_held, "model as configured")
    if base_curves is None:
        raise UserError(f"{cfg.name}: the model as configured does not run: "
                        + "; ".join(sim.failures))
    if tracker.ran_predicted_s > 0.0:  # (all read back: nothing measured to re-estimate on)
        account["estimated_after_first_batch_s"] = tracker.elapsed_s() + tracker.eta_s()
    if progress and "estimated_after_first_batch_s" in account:
        progress(f"[diagnose] the model as configured ran at {tracker.ratio:.2f} s per "
                 "predicted second here: the first round, about "
                 f"{account['estimated_after_first_batch_s'] / 60:.0f} min in all")
    ref = _Reference(cfg, {}, _residual(meas_fit, base_curves[:seeds], grid),
                     _residual(meas_held, base_curves[seeds:], grid))
    base = ref
    rows_map = cmap.disagreement_map(ref.fit, cfg.name)
    curves = {None: {"fit": base_curves[:seeds], "heldout": base_curves[seeds:]}}
    rounds, steps = [], []
    stopped = ""
    while left:
        if rounds:
            stopped = _nothing_left(ref.heldout)
            if stopped:
                break
            if progress:
                progress(f"[diagnose] named {steps[-1]['effect']}; trying the {len(left)} "
                         "others on what is left")
            tracker.plan(round_plan(store.cost, ref.cfg, left, seeds, trials))
        rows, found = _round(ref, left, sim, seeds_fit, seeds_held, meas_fit, meas_held, grid,
                             trials)
        rounds.append(rows)
        if len(rounds) == 1:
            account["measured_first_round_s"] = tracker.elapsed_s()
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
    account.update(measured_s=tracker.elapsed_s(), simulated_specimens=sim.count,
                   read_back_specimens=tracker.reused_n,
                   seconds_per_predicted_second=tracker.ratio)
    return CompactionDiagnosis(cfg.name, fit_m, held_m, seeds_fit, seeds_held, grid,
                               stated_error, base.fit, base.heldout,
                               rounds[0] if rounds else [], cmap.describe(rows_map), rows_map,
                               steps, curves, sim.failures, sim.count, rounds, account,
                               stopped)


def _nothing_left(heldout: cmap.Residual) -> str:
    """Why no later round can name anything, or "": the decision's third rule asks the current
    model's held-out gap to exceed MIN_GAP_OVER_NOISE × the noise, so once the named effects
    bring it within that, every candidate of a further round is rejected whatever its trials
    give, and the round's specimens would be spent for a known answer."""
    if select.gap_to_explain(heldout.gap, heldout.noise_level):
        return ""
    return (f"what is named leaves a held-out gap of {heldout.gap:.3f}, within "
            f"{select.MIN_GAP_OVER_NOISE:g} × the noise ({heldout.noise_level:.3f}): no further "
            "round can name an effect, none was run")


def _estimate(cfg, left, seeds_fit, seeds_held, trials, workers, store, say):
    """(progress tracker, cost account) before the diagnosis runs: the first round's plan
    priced per trial, less what an earlier attempt kept, at this machine's measured rate."""
    cost = store.cost
    ratio, basis = store.prior_ratio()
    workers_used = max(1, workers or os.cpu_count() or 1)
    tracker = Progress(workers_used, say, ratio)
    plan = [cost(cfg)] * (len(seeds_fit) + len(seeds_held)) + round_plan(
        cost, cfg, left, len(seeds_fit), trials)
    tracker.plan(plan)
    known = [(cfg, s) for s in seeds_fit + seeds_held] + [
        (search.trial(cfg, x), s) for search in (_Search(c, trials) for c in left)
        for x in search.coarse() for s in seeds_fit]
    kept = [c for c, s in known if _kept(store, c, s)]
    remaining = sum(plan) - sum(cost(c) for c in kept)
    return tracker, {"estimated_s": remaining * ratio / workers_used,
                     "estimated_first_round_specimens": len(plan),
                     "read_back_planned": len(kept), "estimate_basis": basis,
                     "workers": workers_used}


def _kept(store: TrialStore, cfg: MixConfig, seed: int) -> bool:
    record = store.record(cfg, seed)
    return record is not None and record.is_file()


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
    fit curves, held-out curves, held-out residual)). Three batches: every candidate's coarse
    trials, the refinements of those not clearly rejected, their held-out seeds."""
    searches = [_Search(c, trials) for c in cands]
    _evaluate(sim, ref.cfg, {s: s.coarse() for s in searches}, seeds_fit, meas_fit, grid,
              "coarse trials of " + ", ".join(c.effect for c in cands))
    early = [s for s in searches if s.clearly_rejected(ref.fit.gap)]
    going = [s for s in searches if s not in early and s.best() is not None]
    seeds = len(seeds_fit)
    for s in searches:  # the plan's guesses for the refinements, now known or not run
        sim.progress.unplan([s.later_price(sim.predicted, ref.cfg)] * (2 * seeds))
        if s in going:
            sim.progress.plan([sim.predicted(s.trial(ref.cfg, x)) for x in s.refinements()
                               for _ in range(seeds)])
    _evaluate(sim, ref.cfg, {s: s.refinements() for s in going}, seeds_fit, meas_fit, grid,
              "refinements")
    best = {s: s.best() for s in going}
    for s in searches:  # and for the held-out seeds, now at the best value
        sim.progress.unplan([s.later_price(sim.predicted, ref.cfg)] * len(seeds_held))
        if s in going:
            sim.progress.plan([sim.predicted(s.trial(ref.cfg, best[s]))] * len(seeds_held))
    held = sim.curves([s.trial(ref.cfg, best[s]) for s in going], seeds_held,
                      "held-out seeds")
    rows, found = [], {}
    for s, held_curves in zip(going, held, strict=True):
        fields = s.cand.fields([best[s]])
        res_fit, fit_curves = s.tried[best[s]]
        res_held = _residual(meas_held, held_curves, grid)
        if res_held is None:
            continue
        found[s.cand.effect] = (fields, res_fit, fit_curves, held_curves, res_held)
        rows.append({"effect": s.cand.effect, "params": fields,
                     "gap_fit_before": ref.fit.gap, "gap_fit_after": res_fit.gap,
                     "gap_heldout_before": ref.heldout.gap, "gap_heldout_after": res_held.gap,
                     "bic": res_fit.score(len(ref.effects) + len(s.cand.fitted))})
    ref_score = ref.fit.score(len(ref.effects))
    decide(rows, ref_score, ref.heldout.gap, ref.heldout.noise_level)
    for s in early:
        res_fit = s.tried[s.best()][0]
        rows.append({"effect": s.cand.effect, "params": s.cand.fields([s.best()]),
                     "gap_fit_before": ref.fit.gap, "gap_fit_after": res_fit.gap,
                     "gap_heldout_before": ref.heldout.gap, "gap_heldout_after": None,
                     "bic": res_fit.score(len(ref.effects) + len(s.cand.fitted)),
                     "passes": False,
                     "decision": f"rejected early: no trial shrinks the fit half's gap by "
                                 f"{100 * EARLY_REJECT:g} %"})
    for row in rows:
        row["score"] = row["bic"] - ref_score  # Δ(χ² + k ln n) on the fit half
    rows.sort(key=lambda r: (r["gap_heldout_after"] is None, r["gap_heldout_after"] or 0.0,
                             r["gap_fit_after"]))
    return rows, found
