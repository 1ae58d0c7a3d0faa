"""The paper's bi-phasic Burger contact law (Pieralisi, Cavalaro & Aguado, §4.3).

Normal direction, a state machine per contact (the phase codes ``LOAD`` ... ``CORE``
of the ``state`` slot; see docs/laws.md):

LOAD       paste layer loading: Burgers element (burgers_step, Eq. 5 corrected) whose four
           coefficients are V_u·K·B (Eqs. 11-14), V_u the overlapped paste volume (Eqs. 3-4)
           taken at the mid-step overlap.
UNLOAD     the straight line from the last loaded point (u_max, F_B) to the axis at
           u_C = u_max - max(α·u_max, F_B/k_m) (curve BC, Fig. 8b); reloading climbs back
           along the same line and resumes the Burgers element where it stopped (no force
           jump). The paper's line is u_C = (1 - α)·u_max; with its α = 0 that is a vertical
           drop, so any reversal of a loaded contact, however small, loses its whole force, a
           discontinuity that makes a compacted bed's curve depend on the time step
           (docs/run.md, "Convergence"). ``elastic_recovery`` (default on) lets the unloading
           recover at least the Maxwell spring's elastic deformation F_B/k_m, k_m = V_u·K·B_k,mn
           at u_max: the element's own instantaneous stiffness, so the line is never stiffer
           than the loading and the step bound is unchanged. Off, the printed line exactly.
TENSION    Eq. 5 again with a fresh element from (u_C, 0) (curve CD) until F reaches
           F_t,max = -ψ·F_c,max (Eq. 15); approaching again with F > 0 is LOAD.
STRICTION  the straight line from (u_D, F_t,max) to zero force at u_β = u_b·(0.8 - β)/0.8
           (Eq. 16, curve DE), u_b the overlap at the start of the tensile stage; past u_β the
           contact breaks and is forgotten (state 0). β > 0.8 puts u_β in the gap (u < 0).
CORE       cores in contact, u > u_c,max (t_i + t_j, or t for a wall):
           F = F(u_c,max) + k_n,inner·(u - u_c,max) (Eq. 17), elastic back to u_c,max.

F_c,max (Eqs. 15, 17) is the largest force reached on the paste branch, which is F(u_c,max) when
the cores touched. The tangential direction (§4.3.2, ``tangential.py``) is a spring k_t in series
with a Bingham element, k_t and η_t from Eqs. 19-20, yield V_u·K·F_y,base, Coulomb cap μ·|F_n|
(μ = α_fric,e in the layer, α_fric,i between cores).
"""

import numpy as np
from numba import njit
from pydantic import Field

from ..schema import NonNegative, Positive, StrictModel, UnitInterval
from .burgers_step import burgers_step
from .geometry import core_contact_overlap, paste_overlap_volume
from .tangential import bingham_hooke, cap_magnitude, rotate_into_plane

NAME = "burger"
SUMMARY = "the paper's Burger law in the paste layer, Eq. 17 between the cores (§4.3)"
PASTE_LAYER = True


class Params(StrictModel):
    """Normal law in the paste layer (§4.3.1); defaults are the calibration of Table 2."""

    alpha: UnitInterval = Field(
        0.0,
        description="recovered fraction of u_max on unloading, u_C = (1-α)·u_max (Table 2)",
    )
    elastic_recovery: bool = Field(
        True,
        description="unloading recovers at least the Maxwell spring's elastic part F_B/k_m "
        "(regularises α = 0's vertical drop; false: the printed line exactly)",
    )
    beta: Positive = Field(
        1.333, description="Striction length factor: u_β = (0.8-β)/0.8 · u_b (Eq. 16, Table 2)"
    )
    psi: NonNegative = Field(
        0.775, description="Tensile strength factor: F_t,max = -ψ·F_c,max (Eq. 15, Table 2)"
    )
    kelvin_stiffness_base_N_per_m4: Positive = Field(5.23e6, description="B_k,kn (Eq. 11, Table 2)")
    kelvin_viscosity_base_N_s_per_m4: Positive = Field(
        1.43e6, description="B_η,kn (Eq. 12, Table 2)"
    )
    maxwell_stiffness_base_N_per_m4: Positive = Field(
        7.60e7, description="B_k,mn (Eq. 13, Table 2)"
    )
    maxwell_viscosity_base_N_s_per_m4: Positive = Field(
        6.18e7, description="B_η,mn (Eq. 14, Table 2)"
    )


HISTORY = (
    "state",
    "u_prev",
    "f_element",
    "f_kelvin",
    "u_max",
    "f_c_max",
    "u_b",  # the overlap at point C (u_C): set on leaving LOAD, the start of the tension
    "u_d",
    "f_d",
    "f_core",
    "fn",
    "ft_x",
    "ft_y",
    "ft_z",
)
PARAMS = (
    "k_kn_base",
    "eta_kn_base",
    "k_mn_base",
    "eta_mn_base",
    "alpha",
    "beta",
    "psi",
    "k_inner",
    "k_t_base",
    "eta_t_base",
    "yield_base",
    "mu_layer",
    "mu_core",
    "elastic_recovery",
)
#: K scales Table 2's four coefficients (§6.2), the tangential pair derived from them, and
#: Table 3's "Yield", read as a base coefficient of the same paste model (docs/laws.md: unscaled,
#: V_u·1e6 N/m³ is below one particle's weight and the bed flows in shear)
SCALED_BY_K = ("k_kn_base", "eta_kn_base", "k_mn_base", "eta_mn_base", "k_t_base", "eta_t_base",
               "yield_base")
COEFFICIENTS = {"k_kn_N_per_m": "k_kn_base", "eta_kn_N_s_per_m": "eta_kn_base",
                "k_mn_N_per_m": "k_mn_base", "eta_mn_N_s_per_m": "eta_mn_base"}

(STATE, U_PREV, F_ELEMENT, F_KELVIN, U_MAX, F_C_MAX, U_B, U_D, F_D, F_CORE, FN) = range(11)
FT_X, FT_Y, FT_Z = 11, 12, 13
(B_KK, B_EK, B_KM, B_EM, ALPHA, BETA, PSI, K_INNER, B_KT, B_ET, B_Y, MU_LAYER, MU_CORE,
 ELASTIC) = range(14)


#: values of the ``state`` slot (0: no contact)
LOAD, UNLOAD, TENSION, STRICTION, CORE = 1.0, 2.0, 3.0, 4.0, 5.0
STRICTION_REFERENCE = 0.8  # the 0.8 of Eq. 16: β = 0.8 puts u_β at touching (u = 0)
_MAX_TRANSITIONS = 8  # phase changes within one step; each path needs at most four


def tangential_bases(k_kn, k_mn, eta_kn, eta_mn, poisson_ratio):
    """Eqs. 19-20: k_t and η_t per unit V_u, the series ("harmonic") pair over (1 + ν)."""
    k_t = k_kn * k_mn / ((k_kn + k_mn) * (1.0 + poisson_ratio))
    eta_t = eta_kn * eta_mn / ((eta_kn + eta_mn) * (1.0 + poisson_ratio))
    return k_t, eta_t


def pack(contact) -> np.ndarray:
    """Parameter row: Table 2 base coefficients times K (§6.2), then Table 3 values."""
    b, tan, k = contact.burger, contact.tangential, contact.scaling_K
    k_kn, eta_kn = k * b.kelvin_stiffness_base_N_per_m4, k * b.kelvin_viscosity_base_N_s_per_m4
    k_mn, eta_mn = k * b.maxwell_stiffness_base_N_per_m4, k * b.maxwell_viscosity_base_N_s_per_m4
    k_t, eta_t = tangential_bases(k_kn, k_mn, eta_kn, eta_mn, tan.poisson_ratio)
    row = np.empty(len(PARAMS), dtype=np.float64)
    row[B_KK], row[B_EK], row[B_KM], row[B_EM] = k_kn, eta_kn, k_mn, eta_mn
    row[ALPHA], row[BETA], row[PSI] = b.alpha, b.beta, b.psi
    row[K_INNER] = contact.core.stiffness_N_per_m
    row[B_KT], row[B_ET] = k_t, eta_t
    row[B_Y] = k * tan.yield_base_N_per_m3
    row[MU_LAYER], row[MU_CORE] = tan.layer_friction, tan.core_friction
    row[ELASTIC] = 1.0 if b.elastic_recovery else 0.0
    return row


def step_limits(params, volume_m3: float) -> tuple[float, float]:
    """The stiffer of the Maxwell and Kelvin springs at ``volume_m3``; no explicit dashpot (the
    trapezoidal Burgers step is implicit: its tangent stiffness is below k_mn, burgers_step)."""
    return volume_m3 * max(params[B_KM], params[B_KK]), 0.0


@njit(cache=True)
def reach(t_i, t_j, params):
    """Largest gap of the striction line: u_b ≤ u_c,max, so |u_β| ≤ (β - 0.8)/0.8·(t_i + t_j)."""
    excess = (params[BETA] - STRICTION_REFERENCE) / STRICTION_REFERENCE
    if excess <= 0.0:
        return 0.0
    return excess * (t_i + t_j)


@njit(cache=True)
def _element_step(u_from, u_to, dt, r_i, t_i, r_j, t_j, wall, params, hist):
    """Advance the Burgers element from u_from to u_to; coefficients at the mid-step V_u.

    Returns (force, V_u at mid-step)."""
    volume = paste_overlap_volume(0.5 * (u_from + u_to), r_i, t_i, r_j, t_j, wall)
    if volume <= 0.0:
        # No paste overlapped: the element is infinitely compliant and carries nothing.
        hist[F_ELEMENT] = 0.0
        hist[F_KELVIN] = 0.0
        return 0.0, 0.0
    f, f_k = burgers_step(
        u_to - u_from,
        dt,
        hist[F_ELEMENT],
        hist[F_KELVIN],
        volume * params[B_KM],
        volume * params[B_EM],
        volume * params[B_KK],
        volume * params[B_EK],
    )
    hist[F_ELEMENT] = f
    hist[F_KELVIN] = f_k
    return f, volume


@njit(cache=True)
def _start_unloading(u_max, r_i, t_i, r_j, t_j, wall, params, hist):
    """Leave LOAD or CORE at B = (u_max, F_element): fix the unloading line's end u_C."""
    recovered = params[ALPHA] * u_max
    f_b = hist[F_ELEMENT]
    if params[ELASTIC] != 0.0 and f_b > 0.0:
        k_m = paste_overlap_volume(u_max, r_i, t_i, r_j, t_j, wall) * params[B_KM]
        if k_m > 0.0:
            recovered = max(recovered, f_b / k_m)
    hist[U_MAX] = u_max
    hist[U_B] = max(u_max - recovered, 0.0)
    hist[STATE] = UNLOAD


@njit(cache=True)
def normal_force(u, dt, r_i, t_i, r_j, t_j, wall, params, hist):
    """Normal force of the state machine (module docstring); sets hist[STATE] = 0 on breakage.

    Within one step the overlap can cross several phase boundaries; each pass of the loop
    handles the segment from hist[U_PREV] (where the last phase left off) in one phase.
    Returns (force, V_u of the last Burgers-element segment, or -1.0 if no segment ran), so
    the tangential law reuses the volume instead of computing it again.
    """
    volume = -1.0
    if hist[STATE] == 0.0:
        if u <= 0.0:
            return 0.0, volume
        for k in range(FT_X):
            hist[k] = 0.0
        hist[STATE] = LOAD  # a new contact starts at touching, u_prev = 0, unloaded element
    u_cmax = core_contact_overlap(t_i, t_j, wall)
    for _ in range(_MAX_TRANSITIONS):
        phase = hist[STATE]
        u_from = hist[U_PREV]
        if phase == LOAD:
            if u < u_from:  # reversal: (u_from, F_element) is the last loaded point B
                _start_unloading(u_from, r_i, t_i, r_j, t_j, wall, params, hist)
                continue
            u_end = min(u, u_cmax)
            if u_end > u_from or u <= u_cmax:
                f, volume = _element_step(u_from, u_end, dt, r_i, t_i, r_j, t_j, wall, params,
                                          hist)
                hist[F_C_MAX] = max(hist[F_C_MAX], f)
            hist[U_PREV] = u_end
            if u > u_cmax:
                hist[F_CORE] = hist[F_ELEMENT]
                hist[F_C_MAX] = max(hist[F_C_MAX], hist[F_CORE])
                hist[STATE] = CORE
                continue
            return hist[F_ELEMENT], volume
        if phase == CORE:
            if u >= u_cmax:
                hist[U_PREV] = u
                return hist[F_CORE] + params[K_INNER] * (u - u_cmax), volume
            # Elastic back to u_c,max, then the paste unloading line.
            _start_unloading(u_cmax, r_i, t_i, r_j, t_j, wall, params, hist)
            hist[U_PREV] = u_cmax
            continue
        if phase == UNLOAD:
            u_max, u_c = hist[U_MAX], hist[U_B]
            if u > u_max:  # reloaded past B: the element resumes where it was left
                hist[U_PREV] = u_max
                hist[STATE] = LOAD
                continue
            if u > u_c:
                hist[U_PREV] = u
                return hist[F_ELEMENT] * (u - u_c) / (u_max - u_c), volume
            # Point C reached: the tensile stage starts with a fresh, unloaded element.
            hist[U_PREV] = u_c
            hist[F_ELEMENT] = 0.0
            hist[F_KELVIN] = 0.0
            hist[STATE] = TENSION
            continue
        if phase == TENSION:
            u_end = max(u, 0.0)
            f, volume = _element_step(u_from, u_end, dt, r_i, t_i, r_j, t_j, wall, params, hist)
            hist[U_PREV] = u_end
            f_t_max = -params[PSI] * hist[F_C_MAX]
            if f <= f_t_max:  # point D (Eq. 15)
                hist[F_ELEMENT] = f_t_max
                hist[U_D] = u_end
                hist[F_D] = f_t_max
                hist[STATE] = STRICTION
                continue
            if u < u_end:
                # Paste overlap used up before F_t,max: Eq. 5 degenerates (V_u = 0), so the
                # striction starts here, from the current force.
                hist[U_D] = u_end
                hist[F_D] = f
                hist[STATE] = STRICTION
                continue
            if f > 0.0:
                hist[F_C_MAX] = max(hist[F_C_MAX], f)
                hist[STATE] = LOAD
            return f, volume
        if phase == STRICTION:
            u_beta = hist[U_B] * (STRICTION_REFERENCE - params[BETA]) / STRICTION_REFERENCE
            u_d = hist[U_D]
            if u <= u_beta or u_d <= u_beta:
                hist[STATE] = 0.0
                return 0.0, volume
            if u > u_d:  # approaching again: back onto the tensile element at D
                hist[F_ELEMENT] = hist[F_D]
                hist[U_PREV] = u_d
                hist[STATE] = TENSION
                continue
            hist[U_PREV] = u
            return hist[F_D] * (u - u_beta) / (u_d - u_beta), volume
        break
    return hist[F_ELEMENT], volume


@njit(cache=True)
def force(c, params, hist):
    """The contract's entry point (laws/contract.py): normal state machine, then the tangential
    law."""
    u, dt, r_i, t_i, r_j, t_j, wall = c.u, c.dt, c.r_i, c.t_i, c.r_j, c.t_j, c.wall
    fn, volume = normal_force(u, dt, r_i, t_i, r_j, t_j, wall, params, hist)
    if hist[STATE] == 0.0:
        for k in range(hist.shape[0]):
            hist[k] = 0.0
        return 0.0, 0.0, 0.0, 0.0
    hist[FN] = fn
    if volume < 0.0:  # no element step this call (unloading, striction, cores)
        volume = paste_overlap_volume(u, r_i, t_i, r_j, t_j, wall)
    fx, fy, fz = rotate_into_plane(hist[FT_X], hist[FT_Y], hist[FT_Z], c.nx, c.ny, c.nz)
    fx, fy, fz = bingham_hooke(fx, fy, fz, volume * params[B_KT], volume * params[B_ET],
                               volume * params[B_Y], dt, c.dsx, c.dsy, c.dsz)
    mu = params[MU_CORE] if hist[STATE] == CORE else params[MU_LAYER]
    fx, fy, fz = cap_magnitude(fx, fy, fz, mu * abs(fn))
    hist[FT_X] = fx
    hist[FT_Y] = fy
    hist[FT_Z] = fz
    return fn, fx, fy, fz
