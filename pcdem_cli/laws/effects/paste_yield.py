"""Yield stress of the paste in the normal direction: a Bingham plastic term.

A Bingham paste resists any motion with a stress that does not depend on the rate once it
flows; over the bridge that is a force proportional to the paste volume it involves, Y·V_u,
written like the paper's tangential yield (a base coefficient × V_u, Table 3). It pushes the
spheres apart while they approach and holds them together while they separate, at every speed
alike, so it shows most at slow speeds where the viscous force is small.

The sign change at rest is carried by an elastic-plastic element (a spring in series with a
slider, the normal counterpart of the tangential element of §4.3.2): the force f_y, kept in
the contact's history, follows f_y += k_y·Δu with k_y = Y·V_u/δ and Δu = u̇·Δt, and is capped
at ±Y·V_u. Once the motion has gone on for more than δ in one direction, the force is the
full yield force against it; after a reversal it crosses over within 2δ. δ is numerical:
the default 10 µm is 1 % of the two-sphere test's travel and a small part of a compacted
bed's paste overlaps (tens of µm), and keeps the spring no stiffer than it must be. A rate
regularisation F = Y·V_u·tanh(u̇/v_reg) does the same on a prescribed path but is a dashpot
Y·V_u/v_reg at rest, which an explicit step must resolve (at 1e10 N/m³ on a compacted bed, a
step near 1e-9 s); the spring needs only sqrt(m/k_y), and ``step_limits`` gives the engine
that stiffness.
"""

from numba import njit
from pydantic import Field

from pcdem_cli.laws.geometry import paste_overlap_volume
from pcdem_cli.schema import Positive, StrictModel

NAME = "paste_yield"
HISTORY: tuple[str, ...] = ("force",)
PARAMS = ("yield_base", "yield_displacement")
SIGNATURE = {"rate": "independent", "phase": "approach and separation, opposite to the motion",
             "range": "while the paste layers overlap", "mix": "paste yield stress"}
APPLIES_TO = ("two_sphere", "specimen")


class Params(StrictModel):
    yield_base_N_per_m3: Positive = Field(description="Y: force per paste volume overlapped "
                                          "(N/m³), the yield stress over the bridge's length")
    yield_displacement_m: Positive = Field(
        1.0e-5, description="δ: normal travel over which the force builds up to Y·V_u (m)")


def pack(p: Params) -> list[float]:
    return [p.yield_base_N_per_m3, p.yield_displacement_m]


def step_limits(p: Params, volume_m3: float) -> tuple[float, float]:
    """(stiffness N/m, explicit dashpot N·s/m) the effect adds at paste overlap ``volume_m3``."""
    return p.yield_base_N_per_m3 * volume_m3 / p.yield_displacement_m, 0.0



@njit(cache=True)
def apply(c, f, params, hist):
    fn, ftx, fty, ftz, mx, my, mz = f
    if c.u <= 0.0:
        hist[0] = 0.0
        return fn, ftx, fty, ftz, mx, my, mz
    limit = params[0] * paste_overlap_volume(c.u, c.r_i, c.t_i, c.r_j, c.t_j, c.wall)
    held = hist[0] + limit / params[1] * c.u_dot * c.dt
    held = min(max(held, -limit), limit)
    hist[0] = held
    return fn + held, ftx, fty, ftz, mx, my, mz
