"""Yield stress of the paste in the squeeze film between the aggregate surfaces (plastic
lubrication), the rate-independent partner of ``lubrication``.

A Bingham paste squeezed between two cores flows, in the plastic limit, under a pressure
gradient set by its yield stress over the local gap: |dp/ds| = 2τ_y/h(s) (the paste sheared
at τ_y at both surfaces), with h(s) = h + s²/(2R*) as in ``lubrication`` and the film ending
where the paste layers meet, h(a) = H = t_i + t_j, a² = 2R*(H − h). Integrating the pressure
p(s) = 2τ_y ∫ₛᵃ dσ/h(σ) over the film (order of integration swapped):

    F = ∫₀ᵃ 2πs p ds = 2πτ_y ∫₀ᵃ σ²/h(σ) dσ = 4πτ_y R* [a − √(2R*h) · atan(a / √(2R*h))],

the perfectly plastic squeeze force of a sphere pair (for equal spheres, R* = R/2:
2πτ_y R [a − √(hR) atan(a/√(hR))], the plastic part of the shipped squeeze-flow reference,
whose film ends instead at the wetted disc of a fixed bridge volume). Unlike ``paste_yield``'s
Y·V_u, which follows the paste volume overlapped, this force peaks at core contact
(F → 4πτ_y R* a as h → 0) and falls steeply as √h over the first tenth of the film: where the
two-sphere data show a rate-independent force near contact.

The force resists the motion at every speed alike; its sign change at rest is carried by the
same elastic-plastic element as ``paste_yield`` (``common.yield_element``: a spring F/δ,
capped at m_eff·ω² as ``paste_yield``'s, in series with a slider at ±F). τ_y is written for
the two-sphere paste and scaled by K for the specimen's. Cores that
overlap (h < 0) take the contact value.
"""

import math

from numba import njit
from pydantic import Field

from pcdem_cli.laws.effects import common
from pcdem_cli.laws.effects.common import core_radius, yield_element
from pcdem_cli.schema import Positive, StrictModel

NAME = "film_yield"
SCALED_BY_K = ("yield_stress_Pa",)
HISTORY: tuple[str, ...] = ("force",)
PARAMS = ("yield_stress", "yield_displacement", "cap_frequency_squared")
SIGNATURE = {"rate": "independent", "phase": "approach and separation, opposite to the motion",
             "range": "peaks at core contact, falls as the square root of the gap",
             "mix": "paste yield stress"}
APPLIES_TO = ("two_sphere",)


class Params(StrictModel):
    yield_stress_Pa: Positive = Field(description="τ_y: yield stress of the paste film (Pa), "
                                      "written for the two-sphere paste; contact.scaling_K "
                                      "multiplies it")
    yield_displacement_m: Positive = Field(
        1.0e-5, description="δ: normal travel over which the force builds up after a reversal "
        "(m)")
    cap_frequency_rad_per_s: Positive | None = Field(
        None, description="ω: the yield spring F/δ is at most m_eff·ω² (rad/s), as "
        "paste_yield's; none: uncapped")


def pack(p: Params) -> list[float]:
    return [p.yield_stress_Pa, p.yield_displacement_m, common.packed_cap(p)]


#: its spring is capped at m_eff·ω², as paste_yield's
CAPPED = True


def step_limits(p: Params, volume_m3: float, radius_m: float) -> tuple[float, float]:
    """(stiffness N/m, explicit dashpot N·s/m) before the cap: unbounded (the film force
    follows the gap, not V_u, and peaks at core contact), so the cap is what binds."""
    return float("inf"), 0.0


@njit(cache=True, inline="always")
def film_limit(h, h_edge, r_star, tau):
    """The plastic squeeze force (N) at core gap h of a film ending at gap h_edge."""
    g = max(h, 0.0)
    if g >= h_edge:
        return 0.0
    a = math.sqrt(2.0 * r_star * (h_edge - g))
    root = math.sqrt(2.0 * r_star * g)
    tail = 0.0 if root == 0.0 else root * math.atan(a / root)
    return 4.0 * math.pi * tau * r_star * (a - tail)


@njit(cache=True)
def apply(c, f, params, hist):
    fn, ftx, fty, ftz, mx, my, mz = f
    if c.u <= 0.0:
        hist[0] = 0.0
        return fn, ftx, fty, ftz, mx, my, mz
    h_edge = c.t_i + c.t_j
    limit = film_limit(h_edge - c.u, h_edge, core_radius(c.r_i, c.r_j, c.wall), params[0])
    held = yield_element(hist[0], limit, params[1], c.u_dot, c.dt, c.m_eff * params[2])
    hist[0] = held
    return fn + held, ftx, fty, ftz, mx, my, mz
