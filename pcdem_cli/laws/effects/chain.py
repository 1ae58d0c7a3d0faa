"""The registry of effects and the fixed chain that applies the enabled ones after the law.

``EFFECTS`` is the only list: adding an effect is its module plus one entry there. The chain has
``MAX_EFFECTS`` fixed slots; registered effects fill them in order and the rest hold a no-op.
Slot use is decided by the module-level constant ``N_EFFECTS``, so unused slots compile away,
and editing ``EFFECTS`` edits this file, which invalidates Numba's cache of the chain.

Packed layout (``pack_effects``): a header of two floats per registered effect (offset of its
parameter block in this row, offset of its history block in the effect history), then per effect
a block ``[enabled, *params]``. Offsets live in the data, not in the compiled code, so resizing an
effect never leaves a stale cached kernel behind. A disabled effect costs one branch.

Each effect also sees the angular velocity of i relative to j and may add a torque (a couple, M
on i and −M on j; rolling resistance): ``apply_effects_with_torque`` is what the engine calls
and returns the forces and that torque; ``apply_effects`` is the forces-only view for callers
whose bodies do not rotate (the single-contact driver, the two-sphere test).
"""

import numpy as np
from numba import njit

from . import (
    capillary,
    normal_dashpot,
    paste_yield,
    rolling_resistance,
    shear_thinning,
    wall_adhesion,
)

#: order of application; the registry. Rolling resistance comes last: its torque limit uses
#: the normal force with every other effect in it.
EFFECTS = (normal_dashpot, paste_yield, shear_thinning, capillary, wall_adhesion,
           rolling_resistance)
HEADER = 2  # floats per effect in the header: parameter offset, history offset
MAX_EFFECTS = 8  # fixed slots of the compiled chain
N_EFFECTS = len(EFFECTS)
if N_EFFECTS > MAX_EFFECTS:
    raise RuntimeError(f"{N_EFFECTS} effects registered; raise MAX_EFFECTS to at least that")


def effect_names() -> tuple[str, ...]:
    return tuple(e.NAME for e in EFFECTS)


def get_effect(name: str):
    for e in EFFECTS:
        if e.NAME == name:
            return e
    raise KeyError(f"unknown effect {name!r}; known: {', '.join(effect_names())}")


def history_names() -> tuple[str, ...]:
    """Effect history slots, each named ``<effect>.<slot>``, in chain order."""
    return tuple(f"{e.NAME}.{slot}" for e in EFFECTS for slot in e.HISTORY)


def pack_effects(enabled: dict) -> np.ndarray:
    """Row for ``apply_effects`` from ``{name: validated Params}`` (absent names are off)."""
    header, blocks = [], []
    p_offset = HEADER * len(EFFECTS)
    h_offset = 0
    for e in EFFECTS:
        on = e.NAME in enabled
        values = list(e.pack(enabled[e.NAME])) if on else [0.0] * len(e.PARAMS)
        header += [float(p_offset), float(h_offset)]
        blocks += [1.0 if on else 0.0, *values]
        p_offset += 1 + len(e.PARAMS)
        h_offset += len(e.HISTORY)
    return np.array(header + blocks, dtype=np.float64)


def step_limits(enabled: dict, volume_m3: float) -> tuple[float, float]:
    """(stiffness N/m, explicit dashpot N·s/m) the effects of ``{name: validated Params}`` add
    to a contact whose paste overlap is ``volume_m3``, for the engine's stable time step."""
    stiffness = dashpot = 0.0
    for name, params in enabled.items():
        k, c = get_effect(name).step_limits(params, volume_m3)
        stiffness += k
        dashpot += c
    return stiffness, dashpot


def reach(t_i: float, t_j: float, row: np.ndarray) -> float:
    """Largest gap at which an enabled effect acts (Python side, for the neighbour cutoff)."""
    out = 0.0
    for k, e in enumerate(EFFECTS):
        p = int(row[HEADER * k])
        if row[p] != 0.0:
            out = max(out, e.reach(t_i, t_j, row[p + 1 : p + 1 + len(e.PARAMS)]))
    return out


@njit(cache=True)
def _unused_slot(*args):
    return args[18], args[19], args[20], args[21], args[22], args[23], args[24]


_S0, _S1, _S2, _S3, _S4, _S5, _S6, _S7 = tuple(e.apply for e in EFFECTS) + (_unused_slot,) * (
    MAX_EFFECTS - N_EFFECTS
)


@njit(cache=True, inline="always")
def _offsets(params, k):
    """Start of slot k's parameter block (its on/off flag) and of its history block."""
    return int(params[HEADER * k]), int(params[HEADER * k + 1])


@njit(cache=True)
def apply_effects_with_torque(
    u, u_dot, dt, r_i, t_i, r_j, t_j, wall, m_eff, dsx, dsy, dsz, nx, ny, nz, wx, wy, wz,
    fn, ftx, fty, ftz, params, hist,
):  # fmt: skip
    """Add every enabled effect to the law's forces, in chain order; one guarded call each.

    (wx, wy, wz) is the angular velocity of i relative to j (ω_i − ω_j; ω_i at a wall), rad/s.
    Returns (fn, ftx, fty, ftz, mx, my, mz): the forces with the effects added, and the
    effects' torque M on i (N·m), which the engine applies as +M on i and −M on j (a couple:
    it adds nothing to the forces).
    """
    geo = (u, u_dot, dt, r_i, t_i, r_j, t_j, wall, m_eff, dsx, dsy, dsz, nx, ny, nz, wx, wy, wz)
    f = (fn, ftx, fty, ftz, 0.0, 0.0, 0.0)
    if N_EFFECTS > 0:
        p, h = _offsets(params, 0)
        if params[p] != 0.0:
            f = _S0(*geo, *f, params[p + 1 :], hist[h:])
    if N_EFFECTS > 1:
        p, h = _offsets(params, 1)
        if params[p] != 0.0:
            f = _S1(*geo, *f, params[p + 1 :], hist[h:])
    if N_EFFECTS > 2:
        p, h = _offsets(params, 2)
        if params[p] != 0.0:
            f = _S2(*geo, *f, params[p + 1 :], hist[h:])
    if N_EFFECTS > 3:
        p, h = _offsets(params, 3)
        if params[p] != 0.0:
            f = _S3(*geo, *f, params[p + 1 :], hist[h:])
    if N_EFFECTS > 4:
        p, h = _offsets(params, 4)
        if params[p] != 0.0:
            f = _S4(*geo, *f, params[p + 1 :], hist[h:])
    if N_EFFECTS > 5:
        p, h = _offsets(params, 5)
        if params[p] != 0.0:
            f = _S5(*geo, *f, params[p + 1 :], hist[h:])
    if N_EFFECTS > 6:
        p, h = _offsets(params, 6)
        if params[p] != 0.0:
            f = _S6(*geo, *f, params[p + 1 :], hist[h:])
    if N_EFFECTS > 7:
        p, h = _offsets(params, 7)
        if params[p] != 0.0:
            f = _S7(*geo, *f, params[p + 1 :], hist[h:])
    return f


@njit(cache=True)
def apply_effects(
    u, u_dot, dt, r_i, t_i, r_j, t_j, wall, m_eff, dsx, dsy, dsz, nx, ny, nz,
    fn, ftx, fty, ftz, params, hist,
):  # fmt: skip
    """The forces only, for a contact whose bodies do not rotate (the single-contact driver,
    the two-sphere test): ``apply_effects_with_torque`` at ω_rel = 0, torque dropped."""
    fn, ftx, fty, ftz, _, _, _ = apply_effects_with_torque(
        u, u_dot, dt, r_i, t_i, r_j, t_j, wall, m_eff, dsx, dsy, dsz, nx, ny, nz, 0.0, 0.0, 0.0,
        fn, ftx, fty, ftz, params, hist)  # fmt: skip
    return fn, ftx, fty, ftz
