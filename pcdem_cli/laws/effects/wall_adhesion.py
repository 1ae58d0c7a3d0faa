"""Paste on the mould: adhesion and a yield-stress shear at wall contacts only.

Fresh paste sticks to the steel mould and resists sliding along it with a (rate-independent)
yield stress, which holds the specimen up against the plate (the classic wall effect of
confined compaction). At a wall contact with paste overlapped V_u:
F_n −= A·V_u (adhesion), and a shear force against the sliding capped at S·V_u. Written like
the paper's tangential yield (base coefficient × V_u); particle-particle contacts are untouched.

The shear is an elastic-plastic element (spring in series with a slider, as the paper's
tangential law): the force, kept in the contact's history as a vector, is turned into the
current tangent plane, takes the increment −k_s·Δs of the sliding displacement with
k_s = S·V_u/δ, and is capped at S·V_u. After δ of sliding (10 µm by default) it is the full
yield force against the sliding, whatever the speed. (A rate regularisation tanh(v/v_reg) is a
dashpot S·V_u/v_reg at rest that the explicit step would have to resolve; the spring needs
only sqrt(m/k_s), which ``step_limits`` gives the engine.)
"""

from numba import njit
from pydantic import Field

from pcdem_cli.laws.effects.fitting import FittedField, Fitting
from pcdem_cli.laws.geometry import paste_overlap_volume
from pcdem_cli.laws.tangential import spring_slider
from pcdem_cli.schema import NonNegative, Positive, StrictModel

NAME = "wall_adhesion"
SCALED_BY_K: tuple[str, ...] = ()  # absolute values: K does not scale them
HISTORY: tuple[str, ...] = ("shear_x", "shear_y", "shear_z")
PARAMS = ("shear_base", "adhesion_base", "yield_displacement")
SIGNATURE = {"rate": "independent", "phase": "sliding along the mould wall",
             "range": "wall contacts only", "mix": "paste on the mould surface (oil, w/c)"}
APPLIES_TO = ("specimen",)

#: fitting range (``fitting.py``): per m³ of overlapped paste, as shear_thinning's
FITTING = {"specimen": Fitting((FittedField("shear_base_N_per_m3", 8.0, 11.5),))}


class Params(StrictModel):
    shear_base_N_per_m3: NonNegative = Field(description="S: wall shear per paste volume "
                                             "overlapped (N/m³)")
    adhesion_base_N_per_m3: NonNegative = Field(0.0, description="A: wall adhesion per paste "
                                                "volume overlapped (N/m³)")
    yield_displacement_m: Positive = Field(
        1.0e-5, description="δ: sliding over which the shear builds up to S·V_u (m)")


def pack(p: Params) -> list[float]:
    return [p.shear_base_N_per_m3, p.adhesion_base_N_per_m3, p.yield_displacement_m]


def step_limits(p: Params, volume_m3: float, radius_m: float) -> tuple[float, float]:
    """(stiffness N/m, explicit dashpot N·s/m) the effect adds at paste overlap ``volume_m3``."""
    return p.shear_base_N_per_m3 * volume_m3 / p.yield_displacement_m, 0.0



@njit(cache=True)
def apply(c, f, params, hist):
    fn, ftx, fty, ftz, mx, my, mz = f
    if not c.wall:
        return f  # its slots stay at zero on pair contacts
    if c.u <= 0.0:
        hist[0] = hist[1] = hist[2] = 0.0
        return f
    v_u = paste_overlap_volume(c.u, c.r_i, c.t_i, c.r_j, c.t_j, c.wall)
    k_s = params[0] * v_u / params[2]
    sx, sy, sz = spring_slider(hist, 0, k_s, c.dsx, c.dsy, c.dsz, params[0] * v_u,
                               c.nx, c.ny, c.nz)
    return fn - params[1] * v_u, ftx + sx, fty + sy, ftz + sz, mx, my, mz
