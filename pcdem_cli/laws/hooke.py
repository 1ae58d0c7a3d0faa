"""Linear spring-dashpot normal law with Coulomb-limited tangential spring (benchmark baseline).

This is the contact model of the shared "pour-cylinder" benchmark, so pcdem can be compared with
LIGGGHTS and YADE on the same scenario. It has no paste layer: u is the overlap of the spheres.

Normal:      F_n = max(0, k_n·u + c_n·u̇),  c_n = 2·sqrt(m_eff·k_n)·(-ln e)/sqrt(π² + ln² e)
             (u̇ > 0 approaching; the dashpot gives restitution e when the total force is not
             clipped; with the clipping at zero a single collision rebounds with e ≈ 0.554 for
             e = 0.5, as both reference codes measure).
Tangential:  linear spring k_t = ratio·k_n with history, Coulomb cap μ·F_n, no damping.

The contact exists only while u > 0 (reach 0): at u ≤ 0 the history is cleared.
"""

import math

import numpy as np
from numba import njit
from pydantic import Field

from ..schema import NonNegative, Positive, StrictModel
from .tangential import cap_magnitude, rotate_into_plane

NAME = "hooke"
SUMMARY = "linear spring-dashpot with Coulomb friction, the shared pour benchmark's law"
PASTE_LAYER = False


class Params(StrictModel):
    """Linear spring-dashpot + Coulomb law of the shared pour benchmark (no paste, no K scaling)."""

    stiffness_N_per_m: Positive = Field(1.0e4, description="normal spring k_n")
    restitution: float = Field(
        0.5, gt=0.0, le=1.0, description="normal restitution e of the dashpot"
    )
    friction: NonNegative = Field(0.5, description="Coulomb friction coefficient μ")
    tangential_stiffness_ratio: Positive = Field(2.0 / 7.0, description="k_t / k_n")


HISTORY = ("state", "ft_x", "ft_y", "ft_z")
PARAMS = ("k_n", "damping_factor", "friction", "k_t", "clip_attractive")
SCALED_BY_K = ()  # no paste
COEFFICIENTS: dict[str, str] = {}

_STATE, _FT_X, _FT_Y, _FT_Z = 0, 1, 2, 3
_K_N, _DAMPING, _MU, _K_T, _CLIP = 0, 1, 2, 3, 4
IN_CONTACT = 1.0


def damping_factor(restitution: float) -> float:
    """ζ = -ln e / sqrt(π² + ln² e): c_n = 2·sqrt(m_eff·k_n)·ζ gives restitution e (unclipped)."""
    log_e = math.log(restitution)
    return -log_e / math.sqrt(math.pi**2 + log_e**2)


def pack(contact) -> np.ndarray:
    """Parameter row from a ``ContactConfig`` (uses ``contact.hooke``; no K scaling)."""
    h = contact.hooke
    return np.array(
        [
            h.stiffness_N_per_m,
            damping_factor(h.restitution),
            h.friction,
            h.tangential_stiffness_ratio * h.stiffness_N_per_m,
            1.0,  # clip the total normal force at zero, as the benchmark prescribes
        ],
        dtype=np.float64,
    )


def step_limits(params, volume_m3: float) -> tuple[float, float]:
    """The normal spring, at any overlap. Its dashpot c_n = 2·sqrt(m_eff·k_n)·ζ scales with the
    masses, which a parameter row does not know; it is not counted (the pour benchmark, the
    law's one user, fixes its own step)."""
    return params[_K_N], 0.0


@njit(cache=True)
def reach(t_i, t_j, params):
    """A Hooke contact carries no force across a gap."""
    return 0.0


@njit(cache=True)
def force(c, params, hist):
    """Normal force (positive repulsive) and tangential force vector on i; see module docstring."""
    u = c.u
    if u <= 0.0:
        for k in range(hist.shape[0]):
            hist[k] = 0.0
        return 0.0, 0.0, 0.0, 0.0
    k_n = params[_K_N]
    c_n = 2.0 * math.sqrt(c.m_eff * k_n) * params[_DAMPING]
    fn = k_n * u + c_n * c.u_dot
    if params[_CLIP] != 0.0 and fn < 0.0:
        fn = 0.0
    hist[_STATE] = IN_CONTACT

    fx, fy, fz = rotate_into_plane(hist[_FT_X], hist[_FT_Y], hist[_FT_Z], c.nx, c.ny, c.nz)
    k_t = params[_K_T]
    fx -= k_t * c.dsx
    fy -= k_t * c.dsy
    fz -= k_t * c.dsz
    fx, fy, fz = cap_magnitude(fx, fy, fz, params[_MU] * abs(fn))
    hist[_FT_X] = fx
    hist[_FT_Y] = fy
    hist[_FT_Z] = fz
    return fn, fx, fy, fz
