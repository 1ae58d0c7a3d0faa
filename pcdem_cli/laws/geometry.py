"""Geometry of a contact between bi-phasic particles (paper §4.1-4.2, Eqs. 3-4).

A particle is an aggregate core of radius R_ag inside a paste shell of thickness t_eq, total
radius R_T = R_ag + t_eq. For a pair at centre distance d the outer-layer overlap is
u = R_T,i + R_T,j - d; for a wall at distance d from the centre, u = R_T - d.

Zones: the cores touch once u > u_c,max = t_i + t_j (a wall has no paste: u_c,max = t).

Overlapped paste volume V_u: the lens common to the two outer spheres, which the radical plane
cuts into the two spherical caps of Eq. 3 (one cap of Eq. 4 for a wall), minus the part of it
occupied by either core ("the volume of the overlapped inner core must be discounted", §4.2).
By inclusion-exclusion, with A the outer balls and C the cores (C ⊂ A):

    V_u = |A_i ∩ A_j| - |C_i ∩ A_j| - |A_i ∩ C_j| + |C_i ∩ C_j|

and, for a wall (half-space H), V_u = |A ∩ H| - |C ∩ H|.
"""

import math

from numba import njit


@njit(cache=True)
def cap_volume(radius, height):
    """Volume of a spherical cap of the given height, π h² (3R - h) / 3 (Eq. 4 with d = R - h)."""
    if height <= 0.0:
        return 0.0
    if height >= 2.0 * radius:
        return 4.0 / 3.0 * math.pi * radius**3
    return math.pi * height * height * (3.0 * radius - height) / 3.0


@njit(cache=True)
def _lens_times_12d(a, b, d):
    """12·d times the volume common to two spheres of radii a, b whose centres are d apart.

    Between tangency and inclusion (|a - b| < d < a + b) the lens is
    V = π·h²·(d² + 2·d·(a + b) - 3·(a - b)²) / (12·d) with h = a + b - d, the two caps of Eq. 3
    summed in closed form; returned without the division so that the four lenses of V_u
    share one (``paste_overlap_volume``: this is the engine's most frequent formula).
    """
    h = a + b - d
    if h <= 0.0:
        return 0.0
    diff = a - b
    if d <= abs(diff):
        r = min(a, b)
        return 16.0 * math.pi * d * r**3
    return math.pi * h * h * (d * d + 2.0 * d * (a + b) - 3.0 * diff * diff)


@njit(cache=True)
def lens_volume(a, b, d):
    """Volume common to two spheres of radii a, b whose centres are d apart.

    Equal to the sum of the two caps cut off by the radical plane (Eq. 3): the plane lies at
    d_a = (d² + a² - b²) / (2d) from the centre of sphere a (tests/laws/test_geometry.py).
    """
    if d >= a + b:
        return 0.0
    if d <= abs(a - b):
        r = min(a, b)
        return 4.0 / 3.0 * math.pi * r**3
    return _lens_times_12d(a, b, d) / (12.0 * d)


@njit(cache=True)
def core_contact_overlap(t_i, t_j, wall):
    """u_c,max: the outer-layer overlap at which the cores (or core and wall) start to touch."""
    if wall:
        return t_i
    return t_i + t_j


@njit(cache=True)
def paste_overlap_volume(u, r_i, t_i, r_j, t_j, wall):
    """V_u (m³): paste volume inside the overlap of the outer layers, cores discounted."""
    if u <= 0.0:
        return 0.0
    big_i = r_i + t_i
    if wall:
        # Plane at distance R_T - u from the centre: caps of height u (shell) and u - t (core).
        return cap_volume(big_i, u) - cap_volume(r_i, u - t_i)
    big_j = r_j + t_j
    d = big_i + big_j - u
    if d <= 0.0:
        return 0.0  # coincident centres: no contact geometry (cannot arise from a contact)
    twelve_d_volume = (_lens_times_12d(big_i, big_j, d) - _lens_times_12d(r_i, big_j, d)
                       - _lens_times_12d(big_i, r_j, d) + _lens_times_12d(r_i, r_j, d))
    return twelve_d_volume / (12.0 * d)
