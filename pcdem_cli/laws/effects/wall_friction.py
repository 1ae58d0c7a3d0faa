"""The mould's own friction: at wall contacts, Coulomb friction μ_w·N in place of the paste's shear.

pcdem's walls have no contact law of their own: a particle meets the mould, its base and the
press plate through the particles' law and effects, as if the wall were a coated particle of
infinite radius. The wall then takes the Burger law's friction and the paste layers' shear
(``layer_bearing``'s τ_y·πa² + tan φ·N) over the disc where the layer meets it. A steel mould
wiped with a release agent (lab practice, not stated in the paper) shears the paste far less:
its resistance to sliding is a friction on the normal force the contact carries.

At a wall contact this effect discards the tangential force of the law and of every effect
before it in the chain, and puts in its place one elastic-plastic element (a spring, the
stored vector turned into the contact plane each step as the law's is, in series with a
Coulomb slider):

    |F_t| ≤ μ_w · max(N, 0),  N the contact's normal force with every effect before it,

reached over δ of sliding (the spring μ_w·N/δ, at most m_eff·ω² as the yield elements' are, so
it does not set the step). The normal force, its films' pull included, is left alone:
the paste between a particle and the wall still resists its approach and its departure. Pair
contacts are untouched. μ_w = 0 is the frictionless (perfectly lubricated) mould, the bound on
what the wall's shear can do to a curve.

Every wall: the mould, its base and the plate are one steel in the lab, and a contact knows
only that its partner is a wall (``Contact.wall``), not which one.

Not a candidate of the diagnosis (``NOT_A_CANDIDATE``): it takes the wall's shear away rather
than adding a missing force, so it is a choice of the mould, made in the config.
"""

from numba import njit
from pydantic import Field

from pcdem_cli.laws.effects import common
from pcdem_cli.laws.tangential import spring_slider
from pcdem_cli.schema import NonNegative, Positive, StrictModel

NAME = "wall_friction"
SCALED_BY_K: tuple[str, ...] = ()  # a friction coefficient: K does not scale it
HISTORY: tuple[str, ...] = ("shear_x", "shear_y", "shear_z")
PARAMS = ("friction", "yield_displacement", "cap_frequency_squared")
SIGNATURE = {"rate": "independent", "phase": "sliding along the mould wall",
             "range": "wall contacts only, replacing their shear",
             "mix": "the mould's surface (steel, release agent)"}
APPLIES_TO: tuple[str, ...] = ()
FITTING: dict = {}
NOT_A_CANDIDATE = "a choice of the mould, not a missing force: it replaces the wall's shear"


class Params(StrictModel):
    friction_coefficient: NonNegative = Field(
        le=1.0, description="μ_w: the mould's Coulomb friction on the normal force a wall "
        "contact carries (0: a frictionless mould)")
    yield_displacement_m: Positive = Field(
        1.0e-5, description="δ: sliding over which the friction builds up after a reversal "
        "(m), as the paste's yield elements'")
    cap_frequency_rad_per_s: Positive | None = Field(
        None, description="ω: the spring μ_w·N/δ is at most m_eff·ω² (rad/s), as "
        "paste_yield's; none: uncapped")


def pack(p: Params) -> list[float]:
    return [p.friction_coefficient, p.yield_displacement_m, common.packed_cap(p)]


#: its spring is capped at m_eff·ω², as paste_yield's
CAPPED = True


def step_limits(p: Params, volume_m3: float, radius_m: float) -> tuple[float, float]:
    """(stiffness N/m, explicit dashpot N·s/m) before the cap: the spring follows the normal
    force, not V_u, so the cap is what binds."""
    return float("inf"), 0.0


_MU, _DELTA, _CAP = 0, 1, 2


@njit(cache=True)
def apply(c, f, params, hist):
    fn, ftx, fty, ftz, mx, my, mz = f
    if not c.wall:
        return f  # its slots stay at zero on pair contacts
    if c.u <= 0.0:
        hist[0] = hist[1] = hist[2] = 0.0
        return f
    limit = params[_MU] * max(fn, 0.0)
    k_t = min(limit / params[_DELTA], c.m_eff * params[_CAP])
    sx, sy, sz = spring_slider(hist, 0, k_t, c.dsx, c.dsy, c.dsz, limit, c.nx, c.ny, c.nz)
    return fn, sx, sy, sz, mx, my, mz
