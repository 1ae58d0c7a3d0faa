"""Yield stress of the paste in the normal direction: a Bingham plastic term.

F_n += Y·V_u·tanh(u̇/v_reg). A Bingham paste resists any motion with a stress that does not
depend on the rate once it flows; over the bridge that is a force proportional to the paste
volume it involves, written like the paper's tangential yield (a base coefficient × V_u,
Table 3). It pushes the spheres apart while they approach and holds them together while they
separate, at every speed alike, so it shows most at slow speeds where the viscous force is
small. tanh regularises the sign change at rest over v_reg (far below any test speed).
"""

import math

from numba import njit
from pydantic import Field

from pcdem_cli.config.types import Positive, StrictModel
from pcdem_cli.laws.effects.common import no_reach
from pcdem_cli.laws.geometry import paste_overlap_volume

NAME = "paste_yield"
HISTORY: tuple[str, ...] = ()
PARAMS = ("yield_base", "v_reg")
SIGNATURE = {"rate": "independent", "phase": "approach and separation, opposite to the motion",
             "range": "while the paste layers overlap", "mix": "paste yield stress"}
APPLIES_TO = ("two_sphere", "specimen")


class Params(StrictModel):
    yield_base_N_per_m3: Positive = Field(description="Y: force per paste volume overlapped "
                                          "(N/m³), the yield stress over the bridge's length")
    regularisation_speed_m_per_s: Positive = Field(
        1.0e-6, description="v_reg: below this speed the term fades to zero (m/s)")


def pack(p: Params) -> list[float]:
    return [p.yield_base_N_per_m3, p.regularisation_speed_m_per_s]


reach = no_reach  # acts only while the layers overlap


@njit(cache=True)
def apply(u, u_dot, dt, r_i, t_i, r_j, t_j, wall, m_eff, dsx, dsy, dsz, nx, ny, nz,
          wx, wy, wz, fn, ftx, fty, ftz, mx, my, mz, params, hist):  # fmt: skip
    if u > 0.0:
        v_u = paste_overlap_volume(u, r_i, t_i, r_j, t_j, wall)
        fn += params[0] * v_u * math.tanh(u_dot / params[1])
    return fn, ftx, fty, ftz, mx, my, mz
