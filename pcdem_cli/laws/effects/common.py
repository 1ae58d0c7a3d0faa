"""What several effects share: effective radii, and the elastic-plastic yield element."""

from numba import njit


@njit(cache=True, inline="always")
def effective_radius(r_i, t_i, r_j, t_j, wall):
    """R* of the outer radii (core + paste); a wall's is the particle's own."""
    a, b = r_i + t_i, r_j + t_j
    return a if wall else a * b / (a + b)


@njit(cache=True, inline="always")
def core_radius(r_i, r_j, wall):
    """R* of the cores; a wall's is the particle's own."""
    return r_i if wall else r_i * r_j / (r_i + r_j)


#: the field of a yield effect's Params that caps its spring: k_y ≤ m_eff·ω² (paste_yield); a
#: specimen run sets ω for each stage (``registry.with_frequency_caps``)
CAP_FIELD = "cap_frequency_rad_per_s"


def packed_cap(p) -> float:
    """The packed cap of a yield effect's spring, ω² (s⁻²), or inf (uncapped) when unset."""
    omega = getattr(p, CAP_FIELD)
    return float("inf") if omega is None else float(omega) ** 2


@njit(cache=True, inline="always")
def yield_element(held, limit, travel, u_dot, dt, stiffness_max):
    """The new force of a spring (stiffness limit/travel, at most ``stiffness_max``) in series
    with a slider that holds ±limit: a rigid-plastic force against the motion, reached over
    ``travel`` after a reversal. A return mapping (elastic predictor held + k·Δu, plastic
    corrector onto ±limit): the force follows the path of u, not the step that walks it."""
    stiffness = min(limit / travel, stiffness_max)
    held = held + stiffness * u_dot * dt
    return min(max(held, -limit), limit)
