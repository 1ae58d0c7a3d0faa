"""The paste film between the aggregate surfaces as one Herschel-Bulkley squeeze film: yield
stress τ_y, consistency k and flow index n (τ = τ_y + k·γ̇ⁿ), the law the cement-rheology
literature fits to fresh pastes. ``lubrication`` is its Newtonian case (τ_y = 0, n = 1, k = μ)
and ``film_yield`` its plastic case (k = 0); both agree with it there to rounding (tested).

Geometry as in ``lubrication``: cores of effective radius R* (a wall: R* = R_i) at core gap h on
the axis, local gap h(s) = h + s²/(2R*), the film ending where the paste layers meet,
h(a) = H = t_i + t_j, a² = 2R*(H − h) (or, with ``bridge_volume_m3``, the wetted disc of a
liquid bridge of that volume, ``common.film_edge``, its squeeze film's gap then offset by the
roughness, ``common.film_gap``); v = u̇ the approach speed.

Viscous part (a power-law film, τ = k·γ̇ⁿ). In a thin film of local thickness h the flux per
unit circumference of a power-law fluid under the pressure gradient G = −dp/ds is
q = 2n/(2n+1)·(G/k)^(1/n)·(h/2)^((2n+1)/n); the squeeze pushes q = s·v/2 through radius s,
so G(s) = C·sⁿ/h(s)^(2n+1) with C = 2k((2n+1)/n)ⁿ vⁿ (n = 1: Reynolds' 6μvs/h³). The force,
the pressure integrated over the film with the order of integration swapped, is

    F_v = π ∫₀ᵃ σ² G(σ) dσ = (π C / 2) (2R*h)^((n+3)/2) h^−(2n+1) J,
    J = ∫₀ᵡ x^((n+1)/2) (1 + x)^−(2n+1) dx,   X = (H − h)/h,

an incomplete beta function (for n = 1, J = ½(1 − h/H)², which is ``lubrication``'s force).
J is taken by 16-point Gauss-Legendre in w, x = exp(w²) − 1, where the integrand is smooth
(relative error below 1e-8 for n from 0.2 to 1.3 and X up to 600; exact to rounding at n = 1).
As in ``lubrication`` the gap is cut off at the roughness h_min. Its slope dF/dv grows without
bound as v → 0 for n < 1; below ``rate_floor`` the film is taken as Newtonian at the floor's
apparent viscosity (v·max(v, v₀)^(n−1) for vⁿ), so the explicit step has a finite dashpot.

Plastic part: ``film_yield``'s plastic squeeze force 4πτ_y R*[a − √(2R*h)·atan(a/√(2R*h))]
through the same elastic-plastic element (a spring capped at m_eff·ω² in series with a slider).

The two parts add: the usual superposition for viscoplastic squeeze flow, exact in both limits
(the shipped squeeze-flow reference uses it too). All three parameters are in the paste's own
units (Pa, Pa·sⁿ): K does not scale them, as it does not scale the two films it joins.
"""

import math

import numpy as np
from numba import njit
from pydantic import Field

from pcdem_cli.laws.effects import common
from pcdem_cli.laws.effects.common import core_radius, film_edge, film_gap, yield_element
from pcdem_cli.laws.effects.film_yield import MAX_YIELD_STRESS_PA, film_limit
from pcdem_cli.laws.effects.fitting import FittedField, Fitting
from pcdem_cli.laws.effects.lubrication import MAX_VISCOSITY_PA_S
from pcdem_cli.schema import Positive, StrictModel

NAME = "herschel_bulkley"
SCALED_BY_K: tuple[str, ...] = ()
HISTORY: tuple[str, ...] = ("force",)
PARAMS = ("consistency", "flow_index", "yield_stress", "min_gap", "yield_displacement",
          "rate_floor", "cap_frequency_squared", "bridge_volume")
SIGNATURE = {"rate": "a yield stress plus a power law of the rate (index n)",
             "phase": "approach and separation, opposite to the motion",
             "range": "grows as the cores close (as h^((1-3n)/2) in a wide film), down to the "
                      "roughness cut-off",
             "mix": "paste rheology: yield stress, consistency, flow index (w/c, additives)"}
APPLIES_TO = ("two_sphere", "specimen")

#: fitting ranges (``fitting.py``). Two-sphere: the two films as one paste: k over
#: lubrication's μ range, n from strongly thinning to mildly thickening (started at the
#: Newtonian 1, where the film is lubrication's), τ_y over film_yield's range, started at 1 Pa
#: (each of its starts costs as much as a whole other candidate's fit: a thinning film's force
#: is a quadrature); the cut-off and δ as theirs. Specimen: one magnitude, as every specimen
#: candidate: the consistency over lubrication's range, the flow index held at a thinning 0.5
#: and no yield stress (film_yield is a candidate).
FITTING = {
    "two_sphere": Fitting((FittedField("consistency_Pa_s_n", -3.0, 3.0),
                           FittedField("flow_index", 0.2, 1.5, log=False, start=1.0),
                           FittedField("yield_stress_Pa", -3.0, 4.0, start=0.0),
                           FittedField("min_gap_m", -6.0, -3.3, start=math.log10(5e-5)),
                           FittedField("yield_displacement_m", -7.0, -3.5, start=-5.0))),
    "specimen": Fitting((FittedField("consistency_Pa_s_n", -2.0, 2.0),), {"flow_index": 0.5}),
}
NEEDS_PASTE_LAYER = True
#: its yield spring is capped at m_eff·ω², as film_yield's
CAPPED = True
#: flow indices of pastes and suspensions: strongly thinning (0.2) to mildly thickening (1.5)
MIN_FLOW_INDEX, MAX_FLOW_INDEX = 0.2, 1.5

_NODES, _WEIGHTS = np.polynomial.legendre.leggauss(16)


class Params(StrictModel):
    consistency_Pa_s_n: float = Field(
        ge=0.0, le=MAX_VISCOSITY_PA_S, description="k: consistency of the paste film (Pa·sⁿ); "
        "with n = 1 the plastic viscosity (Pa·s); 0: a plastic film")
    flow_index: float = Field(
        1.0, ge=MIN_FLOW_INDEX, le=MAX_FLOW_INDEX, description="n: 1 is Bingham (Newtonian "
        "above the yield), below 1 the paste thins with the shear rate")
    yield_stress_Pa: float = Field(
        0.0, ge=0.0, le=MAX_YIELD_STRESS_PA, description="τ_y: yield stress of the paste film "
        "(Pa), in the paste's own unit; 0: a power-law film")
    min_gap_m: Positive = Field(5.0e-5, description="h_min: roughness cut-off of the core gap "
                                "(m), as lubrication's")
    yield_displacement_m: Positive = Field(
        1.0e-5, description="δ: normal travel over which the yield force builds up after a "
        "reversal (m), as film_yield's")
    rate_floor_m_per_s: Positive = Field(
        1.0e-6, description="v₀: below this approach speed the film is Newtonian at the "
        "floor's apparent viscosity (m/s): a finite dashpot at rest")
    cap_frequency_rad_per_s: Positive | None = Field(
        None, description="ω: the yield spring is at most m_eff·ω² (rad/s), as film_yield's; "
        "none: uncapped")
    bridge_volume_m3: Positive | None = common.bridge_volume_field()


def pack(p: Params) -> list[float]:
    return [p.consistency_Pa_s_n, p.flow_index, p.yield_stress_Pa, p.min_gap_m,
            p.yield_displacement_m, p.rate_floor_m_per_s, common.packed_cap(p),
            common.packed_bridge(p)]


def step_limits(p: Params, volume_m3: float, radius_m: float) -> tuple[float, float]:
    """(stiffness N/m, explicit dashpot N·s/m): the yield spring unbounded before its cap (as
    film_yield's), and the film's largest slope dF/dv: at the cut-off, at the rate floor
    (the force is v·max(v, v₀)^(n−1) times a factor that falls with the gap), for a film
    ending at twice R* (J grows with the film's width; a paste layer is thinner than its
    core, so H = t_i + t_j < 2R* wherever R* is a core radius)."""
    unit = power_law_film(p.min_gap_m, 2.0 * radius_m, radius_m, p.consistency_Pa_s_n,
                          p.flow_index, p.rate_floor_m_per_s, p.rate_floor_m_per_s)
    return float("inf"), unit / p.rate_floor_m_per_s


@njit(cache=True)
def film_integral(x_edge, n):
    """J = ∫₀ᵡ x^((n+1)/2) (1+x)^−(2n+1) dx by Gauss-Legendre in w, x = exp(w²) − 1."""
    if x_edge <= 0.0:
        return 0.0
    top = math.sqrt(math.log1p(x_edge))
    total = 0.0
    for k in range(_NODES.size):
        w = 0.5 * top * (_NODES[k] + 1.0)
        total += _WEIGHTS[k] * 2.0 * w * math.expm1(w * w) ** (0.5 * (n + 1.0)) * math.exp(
            -2.0 * n * w * w)
    return 0.5 * top * total


@njit(cache=True)
def power_law_film(h, h_edge, r_star, k, n, speed, rate_floor):
    """|F_v| (N): the power-law film at core gap h (cut off already), speed |u̇| (m/s)."""
    if k <= 0.0 or h >= h_edge or speed <= 0.0:
        return 0.0
    rate = speed * max(speed, rate_floor) ** (n - 1.0)  # vⁿ, Newtonian below the floor
    c = 2.0 * k * ((2.0 * n + 1.0) / n) ** n * rate
    x_edge = (h_edge - h) / h
    return (0.5 * math.pi * c * (2.0 * r_star * h) ** (0.5 * (n + 3.0))
            * h ** -(2.0 * n + 1.0) * film_integral(x_edge, n))


@njit(cache=True)
def apply(c, f, params, hist):
    fn, ftx, fty, ftz, mx, my, mz = f
    if c.u <= 0.0:
        hist[0] = 0.0
        return fn, ftx, fty, ftz, mx, my, mz
    r_star = core_radius(c.r_i, c.r_j, c.wall)
    layers = c.t_i + c.t_j
    h = layers - c.u
    limit = film_limit(h, film_edge(h, layers, r_star, params[7]), r_star, params[2])
    held = yield_element(hist[0], limit, params[4], c.u_dot, c.dt, c.m_eff * params[6])
    hist[0] = held
    gap = film_gap(h, params[3], params[7])  # the roughness as lubrication's
    viscous = power_law_film(gap, film_edge(gap, layers, r_star, params[7]), r_star, params[0],
                             params[1], abs(c.u_dot), params[5])
    return fn + held + math.copysign(viscous, c.u_dot), ftx, fty, ftz, mx, my, mz
