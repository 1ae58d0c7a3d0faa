"""Capillary adhesion of the paste bridge: F_n −= 4π·R*·γ while the layers overlap.

The water meniscus of a wet bridge pulls the spheres together with the classic contact value
4π R* γ cos θ (Derjaguin, R* = R_i R_j/(R_i + R_j) of the outer radii: 2πRγ for two equal
spheres, 4πRγ for a sphere on a wall, where R_j → ∞), whatever
the speed and whichever way they move: a rate-independent attraction, a tension offset that
shows most at slow speeds, where the viscous forces are small.
"""

import math

from numba import njit
from pydantic import Field

from pcdem_cli.laws.effects.common import effective_radius
from pcdem_cli.schema import Positive, StrictModel

NAME = "capillary"
SCALED_BY_K: tuple[str, ...] = ()  # absolute values: K does not scale them
HISTORY: tuple[str, ...] = ()
PARAMS = ("gamma",)
SIGNATURE = {"rate": "independent", "phase": "attraction in approach and separation alike",
             "range": "while the paste layers overlap", "mix": "water content (w/c)"}
APPLIES_TO = ("two_sphere", "specimen")


class Params(StrictModel):
    surface_tension_N_per_m: Positive = Field(description="γ cos θ of the meniscus (N/m); "
                                              "water 0.072")


def pack(p: Params) -> list[float]:
    return [p.surface_tension_N_per_m]


def step_limits(p: Params, volume_m3: float, radius_m: float) -> tuple[float, float]:
    """(stiffness N/m, explicit dashpot N·s/m) the effect adds at paste overlap ``volume_m3``
    (none: a constant pull)."""
    return 0.0, 0.0



@njit(cache=True)
def apply(c, f, params, hist):
    fn, ftx, fty, ftz, mx, my, mz = f
    if c.u > 0.0:
        r_star = effective_radius(c.r_i, c.t_i, c.r_j, c.t_j, c.wall)
        fn -= 4.0 * math.pi * r_star * params[0]
    return fn, ftx, fty, ftz, mx, my, mz
