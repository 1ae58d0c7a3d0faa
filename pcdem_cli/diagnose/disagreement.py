"""Where a model and a set of curves disagree, beyond the noise, in a researcher's words.

Each curve is split into its separation branch (up to the largest gap) and its approach
branch, each of those into "near contact" (gap below a tenth of the largest) and "open gap".
In each region the residual (measured − model) is systematic when its signs come in too few
runs for noise (Wald-Wolfowitz runs test, z ≤ −3) and its mean exceeds three standard errors
of the noise. The noise is estimated from the data alone: the scatter of second differences
(a smooth force has almost none), σ = 1.4826·MAD(Δ²F)/√6.
"""

import math

import numpy as np

from ..io.two_sphere_csv import TwoSphereCurve

NEAR_CONTACT = 0.1  # of the largest gap
RUNS_Z = -3.0
MEAN_SE = 3.0


def noise_sigma(force: np.ndarray) -> float:
    d2 = np.diff(force, 2)
    return float(1.4826 * np.median(np.abs(d2 - np.median(d2))) / math.sqrt(6.0))


def runs_z(residual: np.ndarray) -> float:
    """z of the number of sign runs against independent signs (negative: too few runs)."""
    signs = residual > 0.0
    n1, n2 = int(signs.sum()), int((~signs).sum())
    if n1 == 0 or n2 == 0:
        return -math.inf if residual.size > 5 else 0.0
    runs = 1 + int(np.count_nonzero(signs[1:] != signs[:-1]))
    n = n1 + n2
    mean = 2.0 * n1 * n2 / n + 1.0
    var = 2.0 * n1 * n2 * (2.0 * n1 * n2 - n) / (n * n * (n - 1.0))
    return (runs - mean) / math.sqrt(var) if var > 0 else 0.0


def regions(curve: TwoSphereCurve):
    """(branch, region, index mask) of a curve."""
    turn = int(np.argmax(curve.separation_m))
    near = curve.separation_m < NEAR_CONTACT * curve.separation_m[turn]
    index = np.arange(curve.force_N.size)
    for branch, in_branch in (("separation", index <= turn), ("approach", index > turn)):
        for region, in_region in (("near contact", near), ("open gap", ~near)):
            mask = in_branch & in_region
            if mask.sum() >= 5:
                yield branch, region, mask


def disagreement_map(curves: dict[float, TwoSphereCurve], model: dict[float, np.ndarray]
                     ) -> list[dict]:
    """One row per speed, branch and region: mean and rms residual (of the curve's peak),
    the runs test, and whether the gap there is systematic."""
    rows = []
    for speed, curve in curves.items():
        residual = curve.force_N - model[speed]
        peak = float(np.abs(curve.force_N).max())
        sigma = noise_sigma(curve.force_N)
        for branch, region, mask in regions(curve):
            r, f = residual[mask], curve.force_N[mask]
            mean = float(r.mean())
            z = runs_z(r - 0.0)
            systematic = z <= RUNS_Z and abs(mean) > MEAN_SE * sigma / math.sqrt(r.size)
            rows.append({
                "speed_mm_per_min": speed, "branch": branch, "region": region,
                "samples": int(r.size), "mean_N": mean, "mean_of_peak": mean / peak,
                "rms_of_peak": float(np.sqrt(np.mean(r * r))) / peak,
                "noise_of_peak": sigma / peak, "runs_z": z, "systematic": bool(systematic),
                "measured": "stronger" if np.mean(r * np.sign(f)) > 0 else "weaker",
            })  # fmt: skip
    return rows


def describe(rows: list[dict]) -> list[dict]:
    """The systematic regions grouped over speeds, each with a sentence."""
    out = []
    keys = sorted({(r["branch"], r["region"]) for r in rows if r["systematic"]})
    for branch, region in keys:
        mine = [r for r in rows if (r["branch"], r["region"]) == (branch, region)
                and r["systematic"]]
        speeds = sorted(r["speed_mm_per_min"] for r in mine)
        means = np.array([r["mean_N"] for r in mine])
        share = max(abs(r["mean_of_peak"]) for r in mine)
        out.append({"branch": branch, "region": region, "speeds_mm_per_min": speeds,
                    "largest_mean_of_peak": share,
                    "description": _sentence(branch, region, mine, means)})
    return out


def _sentence(branch, region, mine, means) -> str:
    speeds = ", ".join(f"{s:g}" for s in sorted((r["speed_mm_per_min"] for r in mine),
                                                 reverse=True))
    strongest = max(mine, key=lambda r: abs(r["mean_of_peak"]))
    direction = "exceeds" if strongest["measured"] == "stronger" else "falls short of"
    trend = ""
    if len(mine) >= 2:
        same_sign = bool(np.all(means > 0) or np.all(means < 0))
        spread = float(np.abs(means).max() / max(np.abs(means).min(), 1e-300))
        by_speed = sorted(mine, key=lambda r: r["speed_mm_per_min"])
        shares = [abs(r["mean_of_peak"]) for r in by_speed]
        if same_sign and spread < 2.0:
            trend = "; a rate-independent offset (about the same force at every speed)"
        elif shares[0] > shares[-1]:
            trend = "; the gap grows at slow speeds"
        else:
            trend = "; the gap grows with speed"
    return (f"{branch} phase, {region}, {speeds} mm/min: measured force {direction} the "
            f"model by up to {100 * abs(strongest['mean_of_peak']):.0f} % of the peak{trend}")
