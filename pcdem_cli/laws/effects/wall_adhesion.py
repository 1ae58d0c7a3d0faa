"""Paste on the mould: adhesion and a yield-stress shear at wall contacts only.

Fresh paste sticks to the steel mould and resists sliding along it with a (rate-independent)
yield stress, which holds the specimen up against the plate (the classic wall effect of
confined compaction). At a wall contact with paste overlapped V_u:
F_n −= A·V_u (adhesion), F_t −= S·V_u·tanh(|v_t|/v_reg)·v_t/|v_t| (shear against the sliding,
v_t = tangential displacement increment / dt). Written like the paper's tangential yield
(base coefficient × V_u); particle-particle contacts are untouched.
"""

import math

from numba import njit
from pydantic import Field

from pcdem_cli.config.types import NonNegative, Positive, StrictModel
from pcdem_cli.laws.effects.common import no_reach
from pcdem_cli.laws.geometry import paste_overlap_volume

NAME = "wall_adhesion"
HISTORY: tuple[str, ...] = ()
PARAMS = ("shear_base", "adhesion_base", "v_reg")
SIGNATURE = {"rate": "independent", "phase": "sliding along the mould wall",
             "range": "wall contacts only", "mix": "paste on the mould surface (oil, w/c)"}
APPLIES_TO = ("specimen",)


class Params(StrictModel):
    shear_base_N_per_m3: NonNegative = Field(description="S: wall shear per paste volume "
                                             "overlapped (N/m³)")
    adhesion_base_N_per_m3: NonNegative = Field(0.0, description="A: wall adhesion per paste "
                                                "volume overlapped (N/m³)")
    regularisation_speed_m_per_s: Positive = Field(
        1.0e-6, description="v_reg: below this sliding speed the shear fades to zero (m/s)")


def pack(p: Params) -> list[float]:
    return [p.shear_base_N_per_m3, p.adhesion_base_N_per_m3, p.regularisation_speed_m_per_s]


reach = no_reach  # acts only while the layers overlap


@njit(cache=True)
def apply(u, u_dot, dt, r_i, t_i, r_j, t_j, wall, m_eff, dsx, dsy, dsz, nx, ny, nz,
          wx, wy, wz, fn, ftx, fty, ftz, mx, my, mz, params, hist):  # fmt: skip
    if wall and u > 0.0:
        v_u = paste_overlap_volume(u, r_i, t_i, r_j, t_j, wall)
        fn -= params[1] * v_u
        slide = math.sqrt(dsx * dsx + dsy * dsy + dsz * dsz)
        if slide > 0.0 and dt > 0.0:
            shear = params[0] * v_u * math.tanh(slide / dt / params[2]) / slide
            ftx -= shear * dsx
            fty -= shear * dsy
            ftz -= shear * dsz
    return fn, ftx, fty, ftz, mx, my, mz
