"""Squeeze-film lubrication of the paste between the aggregate surfaces (Reynolds).

Two cores of effective radius R* = R_i R_j/(R_i + R_j) (a wall: R* = R_i) with a surface gap h
on the axis: near the axis the local gap is h(s) = h + s²/(2R*). The paste between them is a
Newtonian film (viscosity μ) squeezed at the approach speed v = u̇. Reynolds' thin-film
equation gives the pressure p(s) = 6μv ∫ₛᴴ σ/h(σ)³ dσ over a film that ends where the local
gap reaches H, and integrating 2πs·p over the film (h' = h(s) as the variable):

    p(s) = 3μvR* (1/h(s)² − 1/H²),
    F = 2πR* ∫ₕᴴ p dh' = 6πμR*² (v/h) (1 − h/H)².

For H → ∞ this is the classical Reynolds force 6πμR*²v/h; the finite film is the closed form
of Pitois, Moucheront & Chateau (2000) for a bridge whose wetted disc ends at H. Here the film
is the paste: it ends where the paste layers of the two particles meet, H = t_i + t_j (the
local core gap equals the two layers' thickness there), so the force vanishes continuously as
the layers part (u → 0) and needs no rupture rule of its own. h = t_i + t_j − u is the core gap
(the contract's u is the overlap of the outer layers). With ``bridge_volume_m3`` set the film
is instead a liquid bridge of that volume, ending at its wetted disc, H² = h² + V/(πR*)
(``common.film_edge``; the two-sphere test's bridge, whose film spreads as the spheres part),
and its gap is measured from the roughness's tops, h + h_min (``common.film_gap``).

The force grows as 1/h as the cores close; real surfaces touch through their roughness, so h is
cut off at h_min (F uses max(h, h_min), the usual DEM cut-off of lubrication forces; also when
the cores overlap). It resists the motion: repulsive while approaching, tensile while
separating, linear in the speed.

It is an explicit dashpot of coefficient 6πμR*²/h·(1 − h/H)², at most 6πμR*²/h_min at the
cut-off: ``step_limits`` gives that to the time step.

μ is in the paste's own unit, Pa·s: the plastic viscosity of the paste at hand (Carbopol's in
the two-sphere test, the mix's cement paste in a specimen). K does not multiply it: K is the
ratio between the two pastes' *volume* coefficients of Table 2 (§6.2), and a film force per
area needs no such ratio (it does not grow with the overlapped volume, ∝ d³, but with R*²/h).
"""

import math

from numba import njit
from pydantic import Field

from pcdem_cli.laws.effects import common
from pcdem_cli.laws.effects.common import core_radius, film_edge, film_gap
from pcdem_cli.laws.effects.fitting import FittedField, Fitting
from pcdem_cli.schema import Positive, StrictModel

NAME = "lubrication"
#: above this μ is not a paste's plastic viscosity but a unit slip (mPa·s) or a value scaled by
#: K: a film law is written in the paste's own unit
MAX_VISCOSITY_PA_S = 1.0e4
#: a film law in the paste's own unit (Pa·s): K does not scale it (module docstring)
SCALED_BY_K: tuple[str, ...] = ()
HISTORY: tuple[str, ...] = ()
PARAMS = ("viscosity", "min_gap", "bridge_volume")
SIGNATURE = {"rate": "linear", "phase": "approach and separation, opposite to the motion",
             "range": "grows as 1/h as the cores close, down to the roughness cut-off",
             "mix": "paste viscosity (w/c), aggregate roughness"}
APPLIES_TO = ("two_sphere", "specimen")

#: fitting ranges (``fitting.py``). Two-sphere: μ from a thousandth to a thousand Pa·s
#: (Carbopol's plastic viscosity is 4.9), the cut-off from 1 µm to 0.5 mm (surface roughness of
#: glass to crushed aggregate), from 50 µm. Specimen: the paste in its own units, over the
#: published range of fresh cement pastes and a decade beyond it each way (docs/run.md, "The
#: paste in its own units"): 0.01 to 100 Pa·s.
FITTING = {
    "two_sphere": Fitting((FittedField("viscosity_Pa_s", -3.0, 3.0),
                           FittedField("min_gap_m", -6.0, -3.3, start=math.log10(5e-5)))),
    "specimen": Fitting((FittedField("viscosity_Pa_s", -2.0, 2.0),)),
}
#: it needs the paste layers of the law (the film ends where they meet)
NEEDS_PASTE_LAYER = True


class Params(StrictModel):
    viscosity_Pa_s: Positive = Field(
        le=MAX_VISCOSITY_PA_S, description="μ: plastic viscosity of the paste film (Pa·s), in "
        "the paste's own unit (contact.scaling_K does not multiply it); a cement paste's is "
        "0.01-10 Pa·s, Carbopol's 4.9")
    min_gap_m: Positive = Field(5.0e-5, description="h_min: roughness cut-off of the core gap "
                                "(m); the force uses max(h, h_min)")
    bridge_volume_m3: Positive | None = common.bridge_volume_field()


def pack(p: Params) -> list[float]:
    return [p.viscosity_Pa_s, p.min_gap_m, common.packed_bridge(p)]


def step_limits(p: Params, volume_m3: float, radius_m: float) -> tuple[float, float]:
    """(stiffness N/m, explicit dashpot N·s/m) at a contact of cores with effective radius
    ``radius_m``: the dashpot at the cut-off, 6πμR*²/h_min (the film factor is at most 1)."""
    return 0.0, 6.0 * math.pi * p.viscosity_Pa_s * radius_m**2 / p.min_gap_m


@njit(cache=True)
def apply(c, f, params, hist):
    fn, ftx, fty, ftz, mx, my, mz = f
    if c.u <= 0.0:
        return fn, ftx, fty, ftz, mx, my, mz
    r_star = core_radius(c.r_i, c.r_j, c.wall)
    layers = c.t_i + c.t_j
    g = film_gap(layers - c.u, params[1], params[2])
    h_edge = film_edge(g, layers, r_star, params[2])
    if g >= h_edge:
        return fn, ftx, fty, ftz, mx, my, mz
    film = 1.0 - g / h_edge
    fn += 6.0 * math.pi * params[0] * r_star * r_star * c.u_dot / g * film * film
    return fn, ftx, fty, ftz, mx, my, mz
