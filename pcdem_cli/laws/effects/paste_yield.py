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
full yield force against it; after a reversal it crosses over within 2δ. δ is the paste's
elastic travel before it flows (a critical strain of about 1 % over a bridge of a millimetre):
the default 10 µm is 1 % of the two-sphere test's travel and a small part of a compacted bed's
paste overlaps (tens of µm). A bed at rest then stands within a few δ per contact layer.

The spring is a penalty regularisation of a rigid-plastic element, so its stiffness is
limited to what the time step resolves on the contact, as explicit codes limit a penalty
contact's stiffness by nodal mass and step: k_y ≤ ``STEP_RESOLVED``·m_eff/Δt², the stiffness
at which a pair of effective mass m_eff sits at ω·Δt = 0.4 (the engine's default safety factor
0.2 puts the stiffest spring there). Below the cap, which covers a bed at rest (G0.22: a cap of
5e6 N/m against 4e3-2e4 N/m at overlaps of 20-50 µm) and the two-sphere test, Y and δ act as
written; above it (heavily overlapped contacts in an impact
or under the press) the yield force builds over Y·V_u/k_cap instead of δ. The effect
therefore never asks for a smaller step (``step_limits`` gives no stiffness): at most it
doubles a contact's stiffness at the step already chosen, which the engine's margin covers
(docs/run.md, "Numerics"). A fixed spring Y·V_u/δ would have set the settling step (9× more
steps for G0.22); a rate regularisation F = Y·V_u·tanh(u̇/v_reg) is a dashpot Y·V_u/v_reg at
rest, worse still.
"""

from numba import njit
from pydantic import Field

from pcdem_cli.laws.effects import common
from pcdem_cli.laws.effects.common import yield_element
from pcdem_cli.laws.geometry import paste_overlap_volume
from pcdem_cli.schema import Positive, StrictModel

NAME = "paste_yield"
#: Y is a paste property like Table 2's coefficients: written for the two-sphere paste (K = 1)
#: and scaled by K for the specimen's (§6.2)
SCALED_BY_K = ("yield_base_N_per_m3",)
HISTORY: tuple[str, ...] = ("force",)
PARAMS = ("yield_base", "yield_displacement")
SIGNATURE = {"rate": "independent", "phase": "approach and separation, opposite to the motion",
             "range": "while the paste layers overlap", "mix": "paste yield stress"}
APPLIES_TO = ("two_sphere", "specimen")


class Params(StrictModel):
    yield_base_N_per_m3: Positive = Field(description="Y: force per paste volume overlapped "
                                          "(N/m³), the yield stress over the bridge's length; "
                                          "a base coefficient that contact.scaling_K multiplies")
    yield_displacement_m: Positive = Field(
        1.0e-5, description="δ: normal travel over which the force builds up to Y·V_u (m)")


def pack(p: Params) -> list[float]:
    return [p.yield_base_N_per_m3, p.yield_displacement_m]


#: the cap of the yield spring, k_y ≤ STEP_RESOLVED·m_eff/Δt² (``common.STEP_RESOLVED``)
STEP_RESOLVED = common.STEP_RESOLVED


def step_limits(p: Params, volume_m3: float, radius_m: float) -> tuple[float, float]:
    """(stiffness N/m, explicit dashpot N·s/m) the effect adds at paste overlap ``volume_m3``:
    none, its spring is capped by the step it is given (module docstring)."""
    return 0.0, 0.0


@njit(cache=True)
def apply(c, f, params, hist):
    fn, ftx, fty, ftz, mx, my, mz = f
    if c.u <= 0.0:
        hist[0] = 0.0
        return fn, ftx, fty, ftz, mx, my, mz
    limit = params[0] * paste_overlap_volume(c.u, c.r_i, c.t_i, c.r_j, c.t_j, c.wall)
    held = yield_element(hist[0], limit, params[1], c.u_dot, c.dt, c.m_eff)
    hist[0] = held
    return fn + held, ftx, fty, ftz, mx, my, mz
