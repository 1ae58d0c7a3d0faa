"""The compiled chain that applies the enabled effects after the law.

It has ``MAX_EFFECTS`` fixed slots; the effects of ``registry.EFFECTS`` (read once, when this
module is imported) fill them in order and the rest hold a no-op. Slot use is decided by the
module-level constant ``N_EFFECTS``, so unused slots compile away. Numba's cache keys this code
by this file alone; the stale-cache guard (``pcdem_cli.jit``) clears it when any law or effect
source changes, the registry included.

Why a fixed chain with a packed on/off flag rather than a factory of composed closures: Numba's
``cache=True`` keys compiled code by the defining function and file, so closures built at run time
over different effect sets cannot be cached reliably, and passing functions as arguments makes
one specialisation per function object. A fixed chain compiles once, caches, and switching an
effect on or off, or changing its values, only changes the packed float row (``registry.
pack_effects``): no recompilation, and an off effect costs one load and one predictable branch.

The chain and every effect's ``apply`` are inlined into the caller (``contact_force``, itself
inlined into the engine's loops), as the laws are: called as functions they cost 48 ns per
contact on the struck-off Ca0.29 pair list even with every effect off, 0.37 ms of a 1.26 ms
pair kernel; inlined, the same results bit for bit (docs/engine.md, "The specimen's step").
"""

from numba import njit

from ...jit import INLINE
from . import registry

HEADER = registry.HEADER
MAX_EFFECTS = 12  # fixed slots of the compiled chain
#: the effects compiled into the chain (the registry when this module was imported)
COMPILED = registry.EFFECTS
N_EFFECTS = len(COMPILED)
if N_EFFECTS > MAX_EFFECTS:
    raise RuntimeError(f"{N_EFFECTS} effects registered; raise MAX_EFFECTS to at least that")


@njit(**INLINE)
def _unused_slot(c, f, params, hist):
    return f


_S0, _S1, _S2, _S3, _S4, _S5, _S6, _S7, _S8, _S9, _S10, _S11 = tuple(
    njit(**INLINE)(e.apply.py_func) for e in COMPILED) + (_unused_slot,) * (MAX_EFFECTS - N_EFFECTS)


@njit(cache=True, inline="always")
def _offsets(params, k):
    """Start of slot k's parameter block (its on/off flag) and of its history block."""
    return int(params[HEADER * k]), int(params[HEADER * k + 1])


@njit(cache=True, **INLINE)
def apply_effects(c, f, params, hist):
    """Add every enabled effect to the forces ``f`` = (fn, ftx, fty, ftz, mx, my, mz), in chain
    order; one guarded call each. ``c`` is the contact (``laws.contract.Contact``); (mx, my, mz)
    is the effects' torque M on i, which the engine applies as +M on i and −M on j (a couple:
    it adds nothing to the forces)."""
    if N_EFFECTS > 0:
        p, h = _offsets(params, 0)
        if params[p] != 0.0:
            f = _S0(c, f, params[p + 1 :], hist[h:])
    if N_EFFECTS > 1:
        p, h = _offsets(params, 1)
        if params[p] != 0.0:
            f = _S1(c, f, params[p + 1 :], hist[h:])
    if N_EFFECTS > 2:
        p, h = _offsets(params, 2)
        if params[p] != 0.0:
            f = _S2(c, f, params[p + 1 :], hist[h:])
    if N_EFFECTS > 3:
        p, h = _offsets(params, 3)
        if params[p] != 0.0:
            f = _S3(c, f, params[p + 1 :], hist[h:])
    if N_EFFECTS > 4:
        p, h = _offsets(params, 4)
        if params[p] != 0.0:
            f = _S4(c, f, params[p + 1 :], hist[h:])
    if N_EFFECTS > 5:
        p, h = _offsets(params, 5)
        if params[p] != 0.0:
            f = _S5(c, f, params[p + 1 :], hist[h:])
    if N_EFFECTS > 6:
        p, h = _offsets(params, 6)
        if params[p] != 0.0:
            f = _S6(c, f, params[p + 1 :], hist[h:])
    if N_EFFECTS > 7:
        p, h = _offsets(params, 7)
        if params[p] != 0.0:
            f = _S7(c, f, params[p + 1 :], hist[h:])
    if N_EFFECTS > 8:
        p, h = _offsets(params, 8)
        if params[p] != 0.0:
            f = _S8(c, f, params[p + 1 :], hist[h:])
    if N_EFFECTS > 9:
        p, h = _offsets(params, 9)
        if params[p] != 0.0:
            f = _S9(c, f, params[p + 1 :], hist[h:])
    if N_EFFECTS > 10:
        p, h = _offsets(params, 10)
        if params[p] != 0.0:
            f = _S10(c, f, params[p + 1 :], hist[h:])
    if N_EFFECTS > 11:
        p, h = _offsets(params, 11)
        if params[p] != 0.0:
            f = _S11(c, f, params[p + 1 :], hist[h:])
    return f
