"""How close any contact is to core contact: the paste travel left before two cores (or a core
and a wall) touch, less what the present speeds can close over a horizon.

For bi-phasic particles (core radius R_ag, paste t) the cores of a pair touch at an outer-layer
overlap u_c,max = t_i + t_j, and a core touches a wall at u = t_i (``laws.geometry``). The
travel left is u_c,max - u = |x_j - x_i| - R_ag,i - R_ag,j: the paste to squeeze out plus any
gap; negative once the cores press on each other. Two particles close on each other at most at
|v_i| + |v_j|, a particle on a wall at |v_i| + |v_wall|, so over a horizon τ the travel left
cannot fall by more than τ times that. The run's numerics use the smallest remainder to know
whether the core spring, by far the stiffest of a paste contact, can act before the next check
(``protocols.specimen.step``). Every listed pair and every wall near a particle counts, in
contact or not; the pair list covers every pair that can meet before the next rebuild, and a
rebuild comes before any particle has moved half the skin.
"""

import numpy as np
from numba import njit, prange

from ..jit import PARALLEL_JIT
from .walls import VELOCITY, closest_point


@njit(**PARALLEL_JIT)
def _pairs_clearance(owner, partner, x, v, core_radius, horizon):
    left = np.full(owner.shape[0], np.inf)
    for p in prange(owner.shape[0]):
        i, j = owner[p], partner[p]
        d = np.sqrt((x[j, 0] - x[i, 0]) ** 2 + (x[j, 1] - x[i, 1]) ** 2
                    + (x[j, 2] - x[i, 2]) ** 2)
        closing = (np.sqrt(v[i, 0] ** 2 + v[i, 1] ** 2 + v[i, 2] ** 2)
                   + np.sqrt(v[j, 0] ** 2 + v[j, 1] ** 2 + v[j, 2] ** 2))
        left[p] = d - core_radius[i] - core_radius[j] - horizon * closing
    return left.min() if owner.shape[0] else np.inf


@njit(**PARALLEL_JIT)
def _walls_clearance(kinds, walls, near, x, v, core_radius, horizon):
    left = np.full(x.shape[0], np.inf)
    for i in prange(x.shape[0]):
        speed = np.sqrt(v[i, 0] ** 2 + v[i, 1] ** 2 + v[i, 2] ** 2)
        for k in range(kinds.shape[0]):
            if near[i, k] == 0:
                continue
            qx, qy, qz = closest_point(kinds, walls, k, x[i, 0], x[i, 1], x[i, 2])
            d = np.sqrt((qx - x[i, 0]) ** 2 + (qy - x[i, 1]) ** 2 + (qz - x[i, 2]) ** 2)
            wall_speed = np.sqrt(walls[k, VELOCITY] ** 2 + walls[k, VELOCITY + 1] ** 2
                                 + walls[k, VELOCITY + 2] ** 2)
            left[i] = min(left[i], d - core_radius[i] - horizon * (speed + wall_speed))
    return left.min() if x.shape[0] else np.inf


def core_clearance(sim, horizon_s: float = 0.0) -> float:
    """Smallest travel (m) left before any listed pair's cores, or a core and a near wall,
    touch, less what their speeds close in ``horizon_s``; negative if some may touch (or
    already press on each other) within it; inf if nothing is listed."""
    p = sim.particles
    pairs = _pairs_clearance(sim.owner, sim.partner, p.position, p.velocity, p.core_radius,
                             horizon_s)
    walls = _walls_clearance(sim.wall_kinds, sim.walls, sim.wall_near, p.position, p.velocity,
                             p.core_radius, horizon_s)
    return float(min(pairs, walls))
