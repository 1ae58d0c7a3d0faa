"""Scoring candidates on data they were not fitted to, and the decision.

gap = the mean over curves of rms(measured − model) / the curve's largest |F| (0 is perfect;
the noise alone gives about noise/peak). Each candidate is fitted on the fit curves (Burger
parameters and the effect's together) and scored on the held-out ones. It is named only if

1. on the fit curves it beats "no effect" by more than its extra parameters buy: the Bayesian
   information criterion n·ln(SS/n) + k·ln(n) drops by more than ``MIN_BIC_DROP``;
2. on the held-out curves its gap is at most ``MAX_HELDOUT_RATIO`` of the no-effect gap; and
3. there is a gap to explain: the no-effect held-out gap exceeds a floor × the noise level
   (``MIN_GAP_OVER_NOISE`` for specimens, ``MIN_GAP_OVER_NOISE_CONTACT`` for the two-sphere
   curves, whose noise is estimated more closely).

Among the candidates that pass, the smallest held-out gap wins (within 2 %: fewer parameters).
Otherwise no single candidate explains the gap and none is named.
"""

import math

import numpy as np

#: what diagnosis.json keeps of each candidate row, at both levels
CANDIDATE_KEYS = ("effect", "params", "gap_fit_before", "gap_fit_after", "gap_heldout_before",
                  "gap_heldout_after", "score", "decision")
MIN_BIC_DROP = 10.0  # "very strong" evidence on the usual scale
MAX_HELDOUT_RATIO = 0.9
#: the third rule's floor at the specimen level, where the noise is the scatter between seeds
#: (two specimens per half: an estimate good to tens of per cent)
MIN_GAP_OVER_NOISE = 1.5
#: the floor at the contact level, where the noise is estimated from each curve's 300 samples
#: (``disagreement.noise_sigma``): the true model's held-out gap over that estimate is
#: 0.982 ± 0.037 over 400 noise seeds of the reference, at most 1.088
#: (benchmarks/noise_floor.py); 1.2, a round figure, is 5.9 of those deviations above the
#: mean. At 1.5 a misfit as large as the noise itself (1.45 times the noise in all) was left
#: unexplained (measured: a 0.05 N/m meniscus beside the films, docs/diagnose.md).
MIN_GAP_OVER_NOISE_CONTACT = 1.2
TIE = 0.02
#: "explains the same gap": a held-out gap at most this share above another's (the patch
#: guard of the contact-level diagnosis)
SAME_GAP = 0.10


def named_step(row: dict, misses_after: list[dict]) -> dict:
    """One step of the forward selection (both levels) from the named candidate's row and the
    residual map after it (``describe``'s rows)."""
    return {"effect": row["effect"], "params": row["params"],
            **{k: row[k] for k in ("gap_fit_before", "gap_fit_after", "gap_heldout_before",
                                   "gap_heldout_after")},
            "delta_bic": row["score"],
            "misses_after": [m["description"] for m in misses_after]}


def gap(curves, forces) -> float:
    return float(np.mean([np.sqrt(np.mean((c.force_N - f) ** 2)) / np.abs(c.force_N).max()
                          for c, f in zip(curves, forces, strict=True)]))


def bic(cost: float, n: int, k: int) -> float:
    return n * math.log(2.0 * cost / n) + k * math.log(n)


def gap_to_explain(gap_heldout: float, noise: float, floor: float | None = None) -> bool:
    """The third rule: a held-out gap beyond ``floor`` × the noise (the level's floor; None:
    the specimen level's, read when called)."""
    return gap_heldout > (MIN_GAP_OVER_NOISE if floor is None else floor) * noise


def decide(rows: list[dict], base_bic: float, base_gap_heldout: float, noise: float,
           floor: float | None = None):
    """Mark each candidate row with ``passes`` and ``decision``; return the named effect."""
    for row in rows:
        checks = {"bic": row["bic"] - base_bic < -MIN_BIC_DROP,
                  "heldout": row["gap_heldout_after"] <= MAX_HELDOUT_RATIO * base_gap_heldout,
                  "gap_to_explain": gap_to_explain(base_gap_heldout, noise, floor)}
        row["passes"] = all(checks.values())
        failed = [k for k, ok in checks.items() if not ok]
        row["decision"] = "passes" if row["passes"] else "rejected: " + ", ".join(
            {"bic": "no better than its extra parameters allow on the fit data",
             "heldout": "does not shrink the held-out gap",
             "gap_to_explain": "the held-out gap is within the noise"}[k] for k in failed)
    passing = sorted((r for r in rows if r["passes"]), key=lambda r: r["gap_heldout_after"])
    if not passing:
        return None
    best = passing[0]
    ties = [r for r in passing if r["gap_heldout_after"] <= best["gap_heldout_after"] * (1 + TIE)]
    winner = min(ties, key=lambda r: (len(r["params"]), r["gap_heldout_after"]))
    winner["decision"] = "named"
    return winner["effect"]
