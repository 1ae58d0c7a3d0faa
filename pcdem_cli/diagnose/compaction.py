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

Every trial costs whole specimens, so this is the expensive diagnosis: (1 + candidates ×
(TRIALS + 3)) × seeds specimens, in worker processes. docs/diagnose.md gives measured costs.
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
from .select import decide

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
    candidates: list[dict]
    disagreements: list[dict]
    disagreement_rows: list[dict]
    named_effect: str | None
    gap_before: float  # held out, the model as configured
    gap_after: float  # held out, with the named effect (= gap_before when none)
    #: None (the model as configured) or effect -> "fit" / "heldout" -> simulated curves
    curves: dict = field(default_factory=dict)
    failures: list[str] = field(default_factory=list)
    simulated_specimens: int = 0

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


def diagnose_compaction(cfg: MixConfig, measured: list[MeasuredSpecimen], seeds: int = 3,
                        candidates: list[str] | None = None, trials: int = TRIALS,
                        stated_error: float | None = None, workers: int | None = None,
                        progress=None) -> CompactionDiagnosis:
    fit_m, held_m = split_measured(measured)
    first = cfg.numerics.seed
    seeds_fit = list(range(first, first + seeds))
    seeds_held = list(range(first + seeds, first + 2 * seeds))
    grid = cmap.strain_grid([m.curve for m in fit_m])
    meas_fit = cmap.log_ensemble([m.curve for m in fit_m], grid, stated_error)
    meas_held = cmap.log_ensemble([m.curve for m in held_m], grid, stated_error)
    cands = [c for c in specimen_candidates(candidates) if c.effect not in cfg.contact.effects]
    sim = Simulator(workers, progress, 2 * seeds + len(cands) * (trials + 3) * seeds)
    (base_curves,) = sim.curves([cfg], seeds_fit + seeds_held, "model as configured")
    if base_curves is None:
        raise UserError(f"{cfg.name}: the model as configured does not run: "
                        + "; ".join(sim.failures))
    base_fit_curves, base_held_curves = base_curves[:seeds], base_curves[seeds:]
    base_fit = _residual(meas_fit, base_fit_curves, grid)
    base_held = _residual(meas_held, base_held_curves, grid)
    rows_map = cmap.disagreement_map(base_fit, cfg.name)
    curves = {None: {"fit": base_fit_curves, "heldout": base_held_curves}}
    rows = []
    for cand in cands:
        fields, res_fit, fit_curves = fit_candidate(cand, cfg, sim, seeds_fit, meas_fit, grid,
                                                    trials)
        if fields is None:
            continue
        held_curves = sim.curves([with_effects(cfg, {cand.effect: fields})], seeds_held,
                                 f"{cand.effect} held out")[0]
        res_held = _residual(meas_held, held_curves, grid)
        if res_held is None:
            continue
        curves[cand.effect] = {"fit": fit_curves, "heldout": held_curves}
        rows.append({"effect": cand.effect, "params": fields,
                     "gap_fit_before": base_fit.gap, "gap_fit_after": res_fit.gap,
                     "gap_heldout_before": base_held.gap, "gap_heldout_after": res_held.gap,
                     "bic": res_fit.score(len(cand.fitted))})
    base_score = base_fit.score(0)
    named = decide(rows, base_score, base_held.gap, base_held.noise_level)
    for row in rows:
        row["score"] = row["bic"] - base_score  # Δ(χ² + k ln n) on the fit half
    rows.sort(key=lambda r: r["gap_heldout_after"])
    after = next((r["gap_heldout_after"] for r in rows if r["effect"] == named), base_held.gap)
    return CompactionDiagnosis(cfg.name, fit_m, held_m, seeds_fit, seeds_held, grid,
                               stated_error, base_fit, base_held, rows,
                               cmap.describe(rows_map), rows_map, named, base_held.gap, after,
                               curves, sim.failures, sim.count)
