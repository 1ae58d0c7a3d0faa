"""Analytic rigid walls: exact closest-point geometry.

A wall is one float64 row of ``WALL_COLUMNS`` values plus an integer kind. The contact with a
sphere of centre x is computed at the exact closest point q of the wall surface: distance
d = |q - x|, unit normal n = (q - x)/d (from the particle to the wall), outer-layer overlap
u = R_T - d. The same contact law as between particles is applied with ``wall=True``.

Kinds
-----
``PLANE``      infinite plane through ``origin`` with normal ``axis`` (contact from either side).
``REVOLVED``   a straight meridian segment from (rho0, h0) to (rho1, h1), revolved about the
               axis through ``origin`` along ``axis`` (rho = distance from the axis, h =
               height along it). One exact closest-point rule covers:
               a finite disk (rho 0 -> R at h0 = h1), the inside (and outside) of a finite
               cylinder (rho0 = rho1 = R), and a cone frustum such as a filling funnel
               (rho0 != rho1). The closest point of a surface of revolution lies in the
               meridian half-plane of x, so projecting (rho, h) on the segment is exact.

Every wall moves at its prescribed ``velocity`` (zero for fixed walls): the engine advances
``origin`` by velocity * dt each step. With ``record=True`` the engine sums the reaction force
the particles exert on it (a press plate).

Adding a wall kind: write one ``_closest_<kind>(walls, k, x, y, z)`` function returning the closest
point, give the kind a number, and add one line to ``closest_point``.
"""

import numpy as np
from numba import njit, prange

from ..jit import JIT, PARALLEL_JIT

# Row layout of a wall.
ORIGIN = 0  # 3 values: a point of the wall / of its axis, m
AXIS = 3  # 3 values: unit normal (plane) or unit axis (revolved)
RHO0, H0, RHO1, H1 = 6, 7, 8, 9  # meridian segment end points, m (revolved)
VELOCITY = 10  # 3 values, m/s
RECORD = 13  # 1.0: sum the reaction force every step
WALL_COLUMNS = 14

PLANE = 0
REVOLVED = 1

#: the closest distance below which the normal is undefined (centre on the surface)
_DEGENERATE_DISTANCE = 1e-300


@njit(**JIT)
def _closest_plane(walls, k, x, y, z):
    ax, ay, az = walls[k, AXIS], walls[k, AXIS + 1], walls[k, AXIS + 2]
    s = ((x - walls[k, ORIGIN]) * ax + (y - walls[k, ORIGIN + 1]) * ay
         + (z - walls[k, ORIGIN + 2]) * az)
    return x - s * ax, y - s * ay, z - s * az


@njit(**JIT)
def _closest_revolved(walls, k, x, y, z):
    ax, ay, az = walls[k, AXIS], walls[k, AXIS + 1], walls[k, AXIS + 2]
    ox, oy, oz = walls[k, ORIGIN], walls[k, ORIGIN + 1], walls[k, ORIGIN + 2]
    dx, dy, dz = x - ox, y - oy, z - oz
    h = dx * ax + dy * ay + dz * az
    ex, ey, ez = dx - h * ax, dy - h * ay, dz - h * az  # radial vector
    rho = np.sqrt(ex * ex + ey * ey + ez * ez)
    if rho > _DEGENERATE_DISTANCE:
        ex, ey, ez = ex / rho, ey / rho, ez / rho
    else:
        # On the axis every meridian is equally close: take any direction normal to the axis.
        if abs(ax) < 0.9:
            ex, ey, ez = 0.0, -az, ay
        else:
            ex, ey, ez = az, 0.0, -ax
        norm = np.sqrt(ex * ex + ey * ey + ez * ez)
        ex, ey, ez = ex / norm, ey / norm, ez / norm
    rho0, h0, rho1, h1 = walls[k, RHO0], walls[k, H0], walls[k, RHO1], walls[k, H1]
    srho, sh = rho1 - rho0, h1 - h0
    length2 = srho * srho + sh * sh
    s = ((rho - rho0) * srho + (h - h0) * sh) / length2 if length2 > 0.0 else 0.0
    s = min(max(s, 0.0), 1.0)
    rho_q, h_q = rho0 + s * srho, h0 + s * sh
    return ox + h_q * ax + rho_q * ex, oy + h_q * ay + rho_q * ey, oz + h_q * az + rho_q * ez


@njit(**JIT)
def closest_point(kinds, walls, k, x, y, z):
    """Closest point of wall k (kinds[k], walls[k]) to the point (x, y, z).

    Takes the whole table and an index rather than a row, so the hot loop creates no array
    views (each costs reference counting)."""
    if kinds[k] == PLANE:
        return _closest_plane(walls, k, x, y, z)
    return _closest_revolved(walls, k, x, y, z)


@njit(**PARALLEL_JIT)
def near_walls(kinds, walls, x, outer_radius, margin):
    """near[i, k] = 1 if particle i may touch wall k before the next rebuild.

    A wall further than R_T + margin (reach + skin) cannot be reached while neither the particle
    nor the wall moves more than skin/2, and the engine rebuilds as soon as either has (a
    moving wall too: ``stepper.run_steps``). The per-step pass skips the others, so particles
    inside the mould do not pay for its geometry every step, nor every particle for the press
    plate (a quarter of the per-particle pass of a Ca0.29 compaction when the plate was always
    near).
    """
    near = np.zeros((x.shape[0], kinds.shape[0]), dtype=np.uint8)
    for i in prange(x.shape[0]):
        for k in range(kinds.shape[0]):
            qx, qy, qz = closest_point(kinds, walls, k, x[i, 0], x[i, 1], x[i, 2])
            d2 = (qx - x[i, 0]) ** 2 + (qy - x[i, 1]) ** 2 + (qz - x[i, 2]) ** 2
            reach = outer_radius[i] + margin
            if d2 < reach * reach:
                near[i, k] = 1
    return near


def _unit(v) -> np.ndarray:
    v = np.asarray(v, dtype=np.float64)
    return v / np.linalg.norm(v)


def _row(origin, axis, segment=(0.0, 0.0, 0.0, 0.0), velocity=(0.0, 0.0, 0.0), record=False):
    row = np.zeros(WALL_COLUMNS)
    row[ORIGIN:ORIGIN + 3] = origin
    row[AXIS:AXIS + 3] = _unit(axis)
    row[RHO0:H1 + 1] = segment
    row[VELOCITY:VELOCITY + 3] = velocity
    row[RECORD] = 1.0 if record else 0.0
    return row


def plane(point, normal, velocity=(0.0, 0.0, 0.0), record=False):
    """Infinite plane; returns (kind, row)."""
    return PLANE, _row(point, normal, velocity=velocity, record=record)


def disk(center, normal, radius, velocity=(0.0, 0.0, 0.0), record=False):
    """Finite disk (a plate), contact on both faces and at the rim."""
    return REVOLVED, _row(center, normal, (0.0, 0.0, radius, 0.0), velocity, record)


def cylinder(base_center, axis, radius, height, velocity=(0.0, 0.0, 0.0), record=False):
    """Lateral surface of a finite cylinder (a mould), from the base up ``height`` along axis."""
    return REVOLVED, _row(base_center, axis, (radius, 0.0, radius, height), velocity, record)


def cone_frustum(base_center, axis, bottom_radius, top_radius, height,
                 velocity=(0.0, 0.0, 0.0), record=False):
    """Lateral surface of a cone frustum (a funnel), radius bottom_radius at the base."""
    return REVOLVED, _row(base_center, axis, (bottom_radius, 0.0, top_radius, height),
                          velocity, record)


#: a retired wall's plane lies this far away: no particle can reach it
_RETIRED_DISTANCE = 1.0e6


def retired():
    """A wall slot that nothing can touch (a wall removed from the scene, or not yet in it).

    Walls keep their slots for a whole run, so removing the funnel at the strike-off or
    bringing in the press plate changes values, never the shape of the compiled arrays."""
    return PLANE, _row((0.0, 0.0, _RETIRED_DISTANCE), (0.0, 0.0, 1.0))


def wall_arrays(walls) -> tuple[np.ndarray, np.ndarray]:
    """(kinds int64 (n_walls,), rows float64 (n_walls, WALL_COLUMNS)) from (kind, row) pairs."""
    walls = list(walls)
    kinds = np.array([k for k, _ in walls], dtype=np.int64)
    rows = (np.array([r for _, r in walls], dtype=np.float64) if walls
            else np.zeros((0, WALL_COLUMNS)))
    return kinds, np.ascontiguousarray(rows)
