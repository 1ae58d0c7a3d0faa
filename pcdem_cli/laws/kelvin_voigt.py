"""Kelvin-Voigt baseline: the paste law the paper argues against (§4.3.1, Conclusions).

A spring parallel to a dashpot, both scaled by the overlapped paste volume like Eqs. 11-12:

    F = k·u_p + η·u̇ + k_n,inner·max(0, u - u_c,max),   k = V_u·K·B_k,  η = V_u·K·B_η,

with u_p = min(u, u_c,max) and V_u = V_u(u_p): the paste part stops growing once the cores touch
(Eq. 17 acts in parallel with it), and the dashpot keeps acting so the force stays continuous.
The force may be tensile while the particles separate (the dashpot), but no contact survives a
gap: at u ≤ 0 the history is cleared (reach 0). Being elastic, it has no permanent overlap: after
the load is removed the spring pushes the dashpot back until the whole overlap is recovered.

Tangential: the Bingham-Hooke law of ``tangential.py`` with k_t = k/(1 + ν), η_t = η/(1 + ν)
(Eqs. 19-20 for a single spring and dashpot), yield V_u·F_y,base and the same Coulomb caps.
"""

import numpy as np
from numba import njit
from pydantic import Field

from ..schema import Positive, StrictModel
from .geometry import core_contact_overlap, paste_overlap_volume
from .tangential import bingham_hooke, cap_magnitude, rotate_into_plane

NAME = "kelvin_voigt"
SUMMARY = "Kelvin-Voigt baseline in the paste layer, the law the paper argues against (§4.3.1)"
PASTE_LAYER = True


class Params(StrictModel):
    """Baseline the paper argues against (§4.3.1): spring ∥ dashpot, both V_u · K · base.

    Defaults: the Kelvin unit of Table 2 alone, so the two laws share their delayed response.
    """

    stiffness_base_N_per_m4: Positive = Field(
        5.23e6, description="spring base coefficient (Table 2, B_k,kn)"
    )
    viscosity_base_N_s_per_m4: Positive = Field(
        1.43e6, description="dashpot base coefficient (Table 2, B_η,kn)"
    )


HISTORY = ("state", "ft_x", "ft_y", "ft_z")
PARAMS = (
    "k_base",
    "eta_base",
    "k_inner",
    "k_t_base",
    "eta_t_base",
    "yield_base",
    "mu_layer",
    "mu_core",
)
_STATE, _FT_X, _FT_Y, _FT_Z = 0, 1, 2, 3
_K, _ETA, _K_INNER, _K_T, _ETA_T, _Y, _MU_LAYER, _MU_CORE = range(8)
IN_LAYER, IN_CORE = 1.0, 5.0  # same codes as the Burger law's LOAD and CORE phases
SCALED_BY_K = ("k_base", "eta_base", "k_t_base", "eta_t_base", "yield_base")
COEFFICIENTS = {"k_N_per_m": "k_base", "eta_N_s_per_m": "eta_base"}


def pack(contact) -> np.ndarray:
    kv, tan, k = contact.kelvin_voigt, contact.tangential, contact.scaling_K
    k_b, eta_b = k * kv.stiffness_base_N_per_m4, k * kv.viscosity_base_N_s_per_m4
    return np.array(
        [
            k_b,
            eta_b,
            contact.core.stiffness_N_per_m,
            k_b / (1.0 + tan.poisson_ratio),
            eta_b / (1.0 + tan.poisson_ratio),
            k * tan.yield_base_N_per_m3,
            tan.layer_friction,
            tan.core_friction,
        ],
        dtype=np.float64,
    )


def step_limits(params, volume_m3: float) -> tuple[float, float]:
    """The spring and the (explicit) dashpot at ``volume_m3``."""
    return volume_m3 * params[_K], volume_m3 * params[_ETA]


@njit(cache=True)
def reach(t_i, t_j, params):
    return 0.0


@njit(cache=True)
def force(c, params, hist):
    u, r_i, t_i, r_j, t_j, wall = c.u, c.r_i, c.t_i, c.r_j, c.t_j, c.wall
    if u <= 0.0:
        for k in range(hist.shape[0]):
            hist[k] = 0.0
        return 0.0, 0.0, 0.0, 0.0
    u_cmax = core_contact_overlap(t_i, t_j, wall)
    u_p = min(u, u_cmax)
    volume = paste_overlap_volume(u_p, r_i, t_i, r_j, t_j, wall)
    fn = volume * (params[_K] * u_p + params[_ETA] * c.u_dot)
    in_core = u > u_cmax
    if in_core:
        fn += params[_K_INNER] * (u - u_cmax)
    hist[_STATE] = IN_CORE if in_core else IN_LAYER
    fx, fy, fz = rotate_into_plane(hist[_FT_X], hist[_FT_Y], hist[_FT_Z], c.nx, c.ny, c.nz)
    fx, fy, fz = bingham_hooke(fx, fy, fz, volume * params[_K_T], volume * params[_ETA_T],
                               volume * params[_Y], c.dt, c.dsx, c.dsy, c.dsz)
    mu = params[_MU_CORE] if in_core else params[_MU_LAYER]
    fx, fy, fz = cap_magnitude(fx, fy, fz, mu * abs(fn))
    hist[_FT_X] = fx
    hist[_FT_Y] = fy
    hist[_FT_Z] = fz
    return fn, fx, fy, fz
