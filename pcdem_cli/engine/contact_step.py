"""The stable step of the contacts that exist: a bound on the network's largest eigenvalue.

The leapfrog is stable while dt < 2/sqrt(λ_max) for the largest eigenvalue λ_max of
M^-1/2 K M^-1/2 over every translation and rotation (``engine.numerics``). Write the network's
stiffness as a sum of one matrix per contact, K = Σ_c K_c, each acting on the six (pair: twelve)
degrees of freedom of its particles. Then for any x

    xᵀ M^-1/2 K M^-1/2 x = Σ_c x_cᵀ A_c x_c ≤ Σ_c λ_c (|x_i|² + |x_j|²) ≤ max_i Λ_i · |x|²,

with λ_c the largest eigenvalue of contact c alone (A_c = its block of M^-1/2 K_c M^-1/2) and
Λ_i = Σ_{c ∋ i} λ_c the sum over the contacts of particle i: λ_max ≤ max_i Λ_i. This is the
Gershgorin bound per particle (YADE's GlobalStiffnessTimeStepper, per body, over its actual
contacts), and it is an upper bound, not an estimate (tested against numpy's eigenvalues).

One contact with a normal spring k_n and a tangential spring k_t at arms a_i, a_j (the
radical plane) couples the relative displacement at the contact point, whose mobility is
μ_n = 1/m_i + 1/m_j along the normal and μ_t = μ_n + a_i²/I_i + a_j²/I_j across it (the
rotations add to the tangential mobility only): λ_c = max(k_n·μ_n, k_t·μ_t). A wall is a
partner of infinite mass. Explicit dashpots give Λ_c,i the same way; the step of particle i is
the damped leapfrog bound 2/ω·(sqrt(1 + ζ²) − ζ) with ω² = Λ_i and 2ζω = Λ_c,i.

What a contact's springs are is the law's business: the caller passes ``ContactTables``, the
stiffest normal spring and the explicit dashpot as functions of the paste volume overlapped
V_u (the law's and the enabled effects' ``step_limits``), the springs capped at m_eff·ω²
(the yield elements, normal only: they add min(k·μ_n, ω²)) and the core stiffness. The
tangential spring is taken as the normal one (the laws' k_t is k/(1 + ν) or the series pair
over (1 + ν), below it).

Stiffness grows with the overlap, so each contact is evaluated where it may be by the end of a
horizon τ: its overlap plus τ times the speed at which its particles can close, |v_i| + |v_j|
(a wall: |v_i| + |v_wall|). A pair whose cores may touch within τ counts the core spring now,
so no core contact appears before the step has shrunk for it. Every listed pair counts,
in contact or not; the pair list covers every pair that can meet before the next rebuild.
"""

import math
from collections import namedtuple

import numpy as np
from numba import njit, prange

from ..jit import PARALLEL_JIT
from ..laws.geometry import paste_overlap_volume
from .walls import VELOCITY, closest_point

#: springs and dashpots of a contact at V_u = k·dv (k = 0, 1, ...; N/m, N·s/m): ``spring`` and
#: ``dashpot`` normal and tangential, ``capped`` the normal springs capped at m_eff·``omega2``
#: (s⁻²), ``core_stiffness`` where the cores touch (N/m)
ContactTables = namedtuple("ContactTables", ("dv", "spring", "dashpot", "capped", "omega2",
                                             "core_stiffness"))


@njit(cache=True, inline="always")
def _tabled(table, volume, dv):
    """The table's value at the node at or above ``volume`` (the tables grow with V_u, so this
    never understates); the last node beyond the table."""
    k = int(math.ceil(volume / dv)) if dv > 0.0 else 0
    return table[min(k, table.shape[0] - 1)]


@njit(cache=True, inline="always")
def _speed(v, i):
    return math.sqrt(v[i, 0] ** 2 + v[i, 1] ** 2 + v[i, 2] ** 2)


@njit(**PARALLEL_JIT)
def pair_rates(owner, partner, x, v, core_radius, layer, mass, inertia, horizon, dv,
               spring, dashpot, capped, omega2, core_stiffness, travel_fraction):
    """Per listed pair: (λ_c of the springs, λ_c of the dashpots, the longest step that keeps
    its closing travel below ``travel_fraction`` of its paste layers), module docstring."""
    m = owner.shape[0]
    lam_k = np.zeros(m)
    lam_c = np.zeros(m)
    travel = np.full(m, np.inf)
    for p in prange(m):
        i, j = owner[p], partner[p]
        d = math.sqrt((x[j, 0] - x[i, 0]) ** 2 + (x[j, 1] - x[i, 1]) ** 2
                      + (x[j, 2] - x[i, 2]) ** 2)
        r_ti, r_tj = core_radius[i] + layer[i], core_radius[j] + layer[j]
        closing = _speed(v, i) + _speed(v, j)
        if closing > 0.0:
            travel[p] = travel_fraction * (layer[i] + layer[j]) / closing
        ahead = r_ti + r_tj - d + horizon * closing
        if ahead <= 0.0:
            continue
        u_core = layer[i] + layer[j]
        volume = paste_overlap_volume(min(ahead, u_core), core_radius[i], layer[i],
                                      core_radius[j], layer[j], False)
        k = _tabled(spring, volume, dv)
        k_n = k + (core_stiffness if ahead >= u_core else 0.0)
        a_i = 0.5 * (d + (r_ti * r_ti - r_tj * r_tj) / d)
        a_j = d - a_i
        mu_n = 1.0 / mass[i] + 1.0 / mass[j]
        mu_t = mu_n + a_i * a_i / inertia[i] + a_j * a_j / inertia[j]
        lam_k[p] = max(k_n * mu_n + min(_tabled(capped, volume, dv) * mu_n, omega2), k * mu_t)
        lam_c[p] = _tabled(dashpot, volume, dv) * mu_t
    return lam_k, lam_c, travel


@njit(**PARALLEL_JIT)
def wall_rates(kinds, walls, near, x, v, core_radius, layer, mass, inertia, horizon, dv,
               spring, dashpot, capped, omega2, core_stiffness, travel_fraction):
    """Per particle: the sums of λ_c over its near walls (springs, dashpots) and the longest
    step its travel guard allows against them."""
    n = x.shape[0]
    lam_k = np.zeros(n)
    lam_c = np.zeros(n)
    travel = np.full(n, np.inf)
    for i in prange(n):
        speed = _speed(v, i)
        for w in range(kinds.shape[0]):
            if near[i, w] == 0:
                continue
            qx, qy, qz = closest_point(kinds, walls, w, x[i, 0], x[i, 1], x[i, 2])
            d = math.sqrt((qx - x[i, 0]) ** 2 + (qy - x[i, 1]) ** 2 + (qz - x[i, 2]) ** 2)
            closing = speed + math.sqrt(walls[w, VELOCITY] ** 2 + walls[w, VELOCITY + 1] ** 2
                                        + walls[w, VELOCITY + 2] ** 2)
            if closing > 0.0:
                travel[i] = min(travel[i], travel_fraction * layer[i] / closing)
            ahead = core_radius[i] + layer[i] - d + horizon * closing
            if ahead <= 0.0:
                continue
            volume = paste_overlap_volume(min(ahead, layer[i]), core_radius[i], layer[i],
                                          0.0, 0.0, True)
            k = _tabled(spring, volume, dv)
            k_n = k + (core_stiffness if ahead >= layer[i] else 0.0)
            mu_n = 1.0 / mass[i]
            mu_t = mu_n + d * d / inertia[i]
            lam_k[i] += max(k_n * mu_n + min(_tabled(capped, volume, dv) * mu_n, omega2),
                            k * mu_t)
            lam_c[i] += _tabled(dashpot, volume, dv) * mu_t
    return lam_k, lam_c, travel


def damped_limit(lam_k: np.ndarray, lam_c: np.ndarray) -> np.ndarray:
    """Per particle, the leapfrog's stable step for ω² = lam_k and 2ζω = lam_c (inf where
    neither acts): 2/ω·(sqrt(1 + ζ²) − ζ), or 2/lam_c for a dashpot alone."""
    out = np.full(lam_k.shape, np.inf)
    spring = lam_k > 0.0
    omega = np.sqrt(lam_k[spring])
    zeta = lam_c[spring] / (2.0 * omega)
    out[spring] = 2.0 / omega * (np.sqrt(1.0 + zeta * zeta) - zeta)
    dash = ~spring & (lam_c > 0.0)
    out[dash] = 2.0 / lam_c[dash]
    return out


def contact_step_limit(sim, tables: ContactTables, horizon_s: float, travel_fraction: float):
    """(the stable step of the contacts that exist, over the horizon ``horizon_s``; the longest
    step of the travel guard) for ``sim`` (a ``Simulation``), both in s, inf when nothing limits
    (module docstring)."""
    p = sim.particles
    arrays = (p.position, p.velocity, p.core_radius, p.layer_thickness, p.mass_inertial,
              p.moment_of_inertia, horizon_s, *tables, travel_fraction)
    lam_k, lam_c, travel = pair_rates(sim.owner, sim.partner, *arrays)
    wk, wc, wtravel = wall_rates(sim.wall_kinds, sim.walls, sim.wall_near, *arrays)
    n = p.n
    sum_k = wk + np.bincount(sim.owner, lam_k, n) + np.bincount(sim.partner, lam_k, n)
    sum_c = wc + np.bincount(sim.owner, lam_c, n) + np.bincount(sim.partner, lam_c, n)
    stable = float(damped_limit(sum_k, sum_c).min()) if n else np.inf
    guard = min(float(travel.min()) if travel.size else np.inf,
                float(wtravel.min()) if n else np.inf)
    return stable, guard
