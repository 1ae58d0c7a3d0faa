"""What several effects share: the effective radius of the outer spheres."""

from numba import njit


@njit(cache=True, inline="always")
def effective_radius(r_i, t_i, r_j, t_j, wall):
    """R* of the outer radii (core + paste); a wall's is the particle's own."""
    a, b = r_i + t_i, r_j + t_j
    return a if wall else a * b / (a + b)
