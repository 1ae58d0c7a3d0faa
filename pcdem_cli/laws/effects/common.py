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


#: the cap of a yield spring, k_y ≤ STEP_RESOLVED·m_eff/Δt²: (2 × 0.2)², the stiffness a
#: pair of effective mass m_eff resolves at ω·Δt = 0.4 (engine.numerics; paste_yield explains)
STEP_RESOLVED = 0.16


@njit(cache=True, inline="always")
def yield_element(held, limit, travel, u_dot, dt, m_eff):
    """The new force of a spring (stiffness limit/travel, capped at what the step resolves) in
    series with a slider that holds ±limit: a rigid-plastic force against the motion, reached
    over ``travel`` after a reversal."""
    stiffness = min(limit / travel, STEP_RESOLVED * m_eff / (dt * dt))
    held = held + stiffness * u_dot * dt
    return min(max(held, -limit), limit)
