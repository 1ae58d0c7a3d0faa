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
capped at m_eff·ω² as ``paste_yield``'s, in series with a slider at ±F). Cores that overlap
(h < 0) take the contact value. With ``bridge_volume_m3`` set the film ends at the wetted disc
of a liquid bridge of that volume instead (``common.film_edge``), as ``lubrication``'s.

τ_y is in the paste's own unit, Pa: the yield stress of the paste at hand (Carbopol's in the
two-sphere test, the mix's cement paste in a specimen). K does not multiply it, as it does not
``lubrication``'s μ: a force per area of film needs no ratio of volume coefficients (§6.2). At
equal strain it grows as R*·√(R*H) ∝ d², so the stress it carries does not grow with the
aggregate's size (``paste_yield``'s Y·V_u grows as d³, its stress as d).
"""

import math

from numba import njit
from pydantic import Field

from pcdem_cli.laws.effects import common
from pcdem_cli.laws.effects.common import core_radius, film_edge, yield_element
from pcdem_cli.laws.effects.fitting import FittedField, Fitting
from pcdem_cli.schema import Positive, StrictModel

NAME = "film_yield"
#: a film law in the paste's own unit (Pa): K does not scale it (module docstring)
SCALED_BY_K: tuple[str, ...] = ()
#: above this τ_y is not a fresh paste's (a paste near initial set resists 3.5 MPa of
#: penetration, ASTM C403) but a unit slip or a value scaled by K
MAX_YIELD_STRESS_PA = 1.0e5
HISTORY: tuple[str, ...] = ("force",)
PARAMS = ("yield_stress", "yield_displacement", "cap_frequency_squared", "bridge_volume")
SIGNATURE = {"rate": "independent", "phase": "approach and separation, opposite to the motion",
             "range": "peaks at core contact, falls as the square root of the gap",
             "mix": "paste yield stress"}
APPLIES_TO = ("two_sphere", "specimen")

#: fitting ranges (``fitting.py``). Two-sphere: τ_y from 1 mPa to 10 kPa (Carbopol's Bingham
#: yield stress is 42 Pa), δ as paste_yield's. Specimen: over the published range of fresh
#: cement pastes and a decade beyond it each way, 10 Pa to 30 kPa.
FITTING = {
    "two_sphere": Fitting((FittedField("yield_stress_Pa", -3.0, 4.0),
                           FittedField("yield_displacement_m", -7.0, -3.5, start=-5.0))),
    "specimen": Fitting((FittedField("yield_stress_Pa", 1.0, 4.5),)),
}
#: it needs the paste layers of the law (the film ends where they meet)
NEEDS_PASTE_LAYER = True


class Params(StrictModel):
    yield_stress_Pa: Positive = Field(
        le=MAX_YIELD_STRESS_PA, description="τ_y: yield stress of the paste film (Pa), in the "
        "paste's own unit (contact.scaling_K does not multiply it); a fresh cement paste's is "
        "of the order of 0.1-10 kPa (docs/laws.md), Carbopol's 42 Pa")
    yield_displacement_m: Positive = Field(
        1.0e-5, description="δ: normal travel over which the force builds up after a reversal "
        "(m)")
    cap_frequency_rad_per_s: Positive | None = Field(
        None, description="ω: the yield spring F/δ is at most m_eff·ω² (rad/s), as "
        "paste_yield's; none: uncapped")
    bridge_volume_m3: Positive | None = common.bridge_volume_field()


def pack(p: Params) -> list[float]:
    return [p.yield_stress_Pa, p.yield_displacement_m, common.packed_cap(p),
            common.packed_bridge(p)]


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
    layers = c.t_i + c.t_j
    r_star = core_radius(c.r_i, c.r_j, c.wall)
    h_edge = film_edge(layers - c.u, layers, r_star, params[3])
    limit = film_limit(layers - c.u, h_edge, r_star, params[0])
    held = yield_element(hist[0], limit, params[1], c.u_dot, c.dt, c.m_eff * params[2])
    hist[0] = held
    return fn + held, ftx, fty, ftz, mx, my, mz
