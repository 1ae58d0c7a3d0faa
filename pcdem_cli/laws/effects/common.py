"""What several effects share: effective radii, the elastic-plastic yield element, and where a
squeeze film ends."""

import math

from numba import njit
from pydantic import Field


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


#: the field of a film effect's Params that makes its film a liquid bridge of fixed volume
BRIDGE_FIELD = "bridge_volume_m3"


def bridge_volume_field():
    """The optional ``BRIDGE_FIELD`` of a film effect (``film_edge``)."""
    return Field(None, gt=0.0, description="V: the film is a liquid bridge of this volume "
                 "(m³), ending at its wetted disc, H² = h² + V/(πR*), while the layers "
                 "overlap (the two-sphere test's bridge); unset: it ends where the paste "
                 "layers meet, H = t_i + t_j")


def packed_bridge(p) -> float:
    """The packed bridge volume of a film effect, 0 where the film ends at the layers."""
    volume = getattr(p, BRIDGE_FIELD)
    return 0.0 if volume is None else float(volume)


@njit(cache=True, inline="always")
def film_edge(h, layers, r_star, bridge_volume):
    """H, the core gap at which a squeeze film ends, at core gap h: where the paste layers meet
    (``layers`` = t_i + t_j) when ``bridge_volume`` is 0, else the edge of the wetted disc of
    a liquid bridge of that volume. With the local gap h(s) = h + s²/(2R*) and a² = 2R*(H − h),
    V = ∫₀ᵃ 2πs·h(s) ds = πa²h + πa⁴/(4R*) = πR*(H² − h²), so H = √(h² + V/(πR*)): a fixed
    volume's film narrows as the cores close and spreads as they part (the shipped squeeze-flow
    reference's geometry, ``synth.squeeze_flow.wetted_gap``, for equal spheres R* = R/2)."""
    if bridge_volume <= 0.0:
        return layers
    g = max(h, 0.0)
    return math.sqrt(g * g + bridge_volume / (math.pi * r_star))


@njit(cache=True, inline="always")
def film_gap(h, roughness, bridge_volume):
    """The squeeze film's gap at core gap h: a liquid bridge between rough spheres
    (``bridge_volume`` > 0) measures it from the roughness's tops, h + h_r, as Pitois et al.'s
    rough-sphere bridges and the shipped squeeze-flow reference do; a paste layer's film is cut
    off at the roughness, max(h, h_r), the usual DEM regularisation of lubrication forces. Both
    keep the force finite at core contact; they differ within a few h_r of it."""
    if bridge_volume > 0.0:
        return max(h, 0.0) + roughness
    return max(h, roughness)
