"""Pieces several effects share: the reach of an effect that acts only in contact, and the
effective radius of the outer spheres."""

from numba import njit


@njit(cache=True)
def no_reach(t_i, t_j, params):
    """An effect that acts only while the layers overlap reaches no gap."""
    return 0.0


@njit(cache=True, inline="always")
def effective_radius(r_i, t_i, r_j, t_j, wall):
    """R* of the outer radii (core + paste); a wall's is the particle's own."""
    a, b = r_i + t_i, r_j + t_j
    return a if wall else a * b / (a + b)
