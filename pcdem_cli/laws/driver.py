"""Single-contact driver: impose an overlap (or force) history on one contact, record the response.

The building block of the law tests and of ``pcdem contact``. The contact normal is +z and an
optional tangential displacement acts along +x; the bodies do not rotate. The law is the one
the config names, with its enabled effects, through the same compiled function the engine
inlines (``contact_force``).
"""

import csv
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from scipy.optimize import brentq

from .. import jit
from ..units import MM
from . import contact_force, registry
from .contract import contact as make_contact
from .geometry import paste_overlap_volume

_NORMAL = (0.0, 0.0, 1.0)


@dataclass(frozen=True)
class Pair:
    """The two bodies in contact: particle i and particle j, or particle i and a wall (SI)."""

    core_radius_i_m: float
    paste_i_m: float
    core_radius_j_m: float = 0.0
    paste_j_m: float = 0.0
    wall: bool = False
    mass_eff_kg: float = 1.0e-3  # inertia only enters the Hooke dashpot


@dataclass
class ContactRecord:
    """Response at each sample: overlap, forces, paste volume and every history slot."""

    time_s: np.ndarray
    overlap_m: np.ndarray
    force_N: np.ndarray
    tangential_m: np.ndarray
    tangential_force_N: np.ndarray
    volume_m3: np.ndarray
    state: dict[str, np.ndarray] = field(default_factory=dict)
    coefficients: dict[str, np.ndarray] = field(default_factory=dict)

    def to_csv(self, path: Path) -> None:
        """``time_s, overlap_mm, force_N``, then tangential and volume, state, coefficients."""
        columns = {
            "time_s": self.time_s,
            "overlap_mm": self.overlap_m / MM,
            "force_N": self.force_N,
            "tangential_mm": self.tangential_m / MM,
            "tangential_force_N": self.tangential_force_N,
            "volume_mm3": self.volume_m3 / MM**3,
        }
        columns.update({f"hist_{k}": v for k, v in self.state.items()})
        columns.update(self.coefficients)
        with open(path, "w", newline="") as fh:
            writer = csv.writer(fh)
            writer.writerow(columns)
            for row in zip(*columns.values(), strict=True):
                writer.writerow([f"{x:.10g}" for x in row])


class _Contact:
    """One contact's history row and its force call (the law, then the effects)."""

    def __init__(self, contact, pair: Pair):
        jit.prepare()
        self.pair = pair
        self.law = contact_force.law_id(contact.law)
        self.params = contact_force.packed_params(contact)
        self.hist = np.zeros(contact_force.history_width(contact.law, self.params))

    def call(self, hist, u, u_dot, dt, ds):
        """(fn, ftx) of one step to overlap u; ``hist`` is updated."""
        p = self.pair
        c = make_contact(u, u_dot, dt, p.core_radius_i_m, p.paste_i_m, p.core_radius_j_m,
                         p.paste_j_m, p.wall, p.mass_eff_kg, ds=(ds, 0.0, 0.0), n=_NORMAL)
        fn, ftx, _, _, _, _, _ = contact_force.contact_force(self.law, c, self.params, hist)
        return fn, ftx


def _record(contact, pair, time_s, overlap_m, tangential_m, forces, hists) -> ContactRecord:
    law = registry.get_law(contact.law)
    params = contact_force.packed_params(contact)
    hists = np.asarray(hists)
    volume = np.array(
        [
            paste_overlap_volume(
                u,
                pair.core_radius_i_m,
                pair.paste_i_m,
                pair.core_radius_j_m,
                pair.paste_j_m,
                pair.wall,
            )
            for u in overlap_m
        ]
    )
    coefficients = {column: volume * params[law.PARAMS.index(entry)]
                    for column, entry in law.COEFFICIENTS.items()}
    forces = np.asarray(forces)
    return ContactRecord(
        time_s=np.asarray(time_s, dtype=float),
        overlap_m=np.asarray(overlap_m, dtype=float),
        force_N=forces[:, 0],
        tangential_m=np.asarray(tangential_m, dtype=float),
        tangential_force_N=forces[:, 1],
        volume_m3=volume,
        state={name: hists[:, k] for k, name in
               enumerate(contact_force.history_names(contact.law, params))},
        coefficients=coefficients,
    )


def run_overlap_history(contact, pair: Pair, time_s, overlap_m, tangential_m=None):
    """Impose u(t) (and optionally the tangential displacement s(t) along x) on one contact.

    ``time_s`` must increase strictly. The first sample is the state before any step (zero
    force); each later sample is one law call with Δt = t_k - t_{k-1} and u̇ the backward
    difference. Histories should start at or before touching (u ≤ 0).
    """
    time_s = np.asarray(time_s, dtype=float)
    overlap_m = np.asarray(overlap_m, dtype=float)
    tangential_m = np.zeros_like(overlap_m) if tangential_m is None else np.asarray(tangential_m)
    c = _Contact(contact, pair)
    forces, hists = [(0.0, 0.0)], [c.hist.copy()]
    for k in range(1, len(time_s)):
        dt = time_s[k] - time_s[k - 1]
        u_dot = (overlap_m[k] - overlap_m[k - 1]) / dt
        forces.append(c.call(c.hist, overlap_m[k], u_dot, dt,
                             tangential_m[k] - tangential_m[k - 1]))
        hists.append(c.hist.copy())
    return _record(contact, pair, time_s, overlap_m, tangential_m, forces, hists)


def _solve_overlap(c: _Contact, target, u_prev, dt, scale):
    """Overlap at which one law call from the current history gives normal force ``target``."""

    def residual(u):
        return c.call(c.hist.copy(), u, (u - u_prev) / dt, dt, 0.0)[0] - target

    r0 = residual(u_prev)
    if r0 == 0.0:
        return u_prev
    direction = 1.0 if r0 < 0.0 else -1.0  # force rises with overlap
    width = 1.0e-6 * scale
    for _ in range(60):
        u_try = u_prev + direction * width
        if (residual(u_try) > 0.0) != (r0 > 0.0):
            lo, hi = sorted((u_prev, u_try))
            return brentq(residual, lo, hi, xtol=1e-15 * scale, rtol=1e-13)
        width *= 2.0
    raise ValueError(f"no overlap near {u_prev:g} m gives {target:g} N")


def run_force_history(contact, pair: Pair, time_s, force_N, overlap0_m=0.0):
    """Impose the normal force F(t) instead (creep and recovery tests): at each step solve for
    the overlap that the law, called as the engine would, answers with F."""
    time_s = np.asarray(time_s, dtype=float)
    c = _Contact(contact, pair)
    scale = max(pair.paste_i_m + pair.paste_j_m, pair.core_radius_i_m * 1e-2)
    overlaps, forces, hists = [overlap0_m], [(0.0, 0.0)], [c.hist.copy()]
    for k in range(1, len(time_s)):
        dt = time_s[k] - time_s[k - 1]
        u_prev = overlaps[-1]
        u = (
            _solve_overlap(c, force_N[k], u_prev, dt, scale)
            if force_N[k] != 0.0 or c.hist[0]
            else u_prev
        )
        overlaps.append(u)
        forces.append(c.call(c.hist, u, (u - u_prev) / dt, dt, 0.0))
        hists.append(c.hist.copy())
    zeros = np.zeros(len(time_s))
    return _record(contact, pair, time_s, np.array(overlaps), zeros, forces, hists)


def linear_ramps(points, dt):
    """Piecewise-linear history through ``[(t0, v0), (t1, v1), ...]`` sampled every ``dt``."""
    t_pts, v_pts = np.array(points, dtype=float).T
    n = max(2, math.ceil(round((t_pts[-1] - t_pts[0]) / dt, 9)) + 1)
    t = np.linspace(t_pts[0], t_pts[-1], n)
    return t, np.interp(t, t_pts, v_pts)
