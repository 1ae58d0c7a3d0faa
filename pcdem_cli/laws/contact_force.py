"""The force of one contact: its law, then the enabled effects.

``contact_force(law, c, params, hist)`` is the one compiled function that every caller uses:
the engine's pair and wall loops (inlined into them), the single-contact driver and the
two-sphere test, so that all three give the same forces bit for bit on the same history
(tests/laws/test_contact_force.py). Its rules:

1. the law ``law`` (its id: its index in ``registry.LAWS``) computes its forces and updates
   its slots of the contact's history row;
2. if the law left its state at 0, the contact is forgotten: the whole row (law and effects)
   is cleared and the law's (zero) force returned, no effect acting;
3. otherwise, when ``params`` carries effects (it is longer than the law's row), the chain
   (``effects.chain``) adds their terms and their torque M on i (a couple: −M on j).

Rows: ``packed_params`` is the law's row, then, only when some effect is on, the flag 1 and the
chain's row (``effects.registry.pack_effects``); the history row is the law's slots, then (with
effects) every registered effect's. A run without effects pays one length comparison.

Why integer ids and fixed slots (``_F0`` ... ``_F7``, filled from the registry when this
module is imported) rather than passing the law's function to the kernels: Numba keys a
compiled function on the *identity* of a dispatcher argument, so such kernels are never found
in the on-disk cache (recompiled every run), and first-class function *types* do cache but
are called through a pointer that cannot be inlined (measured: about 10x slower per call).
The branch is free (the same law for every pair) and each law's ``force`` is inlined from its
own source (``py_func``) under the engine's flags. Every compiled law is part of every kernel
(compile time), so only registered laws are compiled in. Numeric values enter as the
``params`` array, so changing a value never recompiles.
"""

import numpy as np
from numba import njit

from ..jit import INLINE
from . import registry
from .contract import check_row
from .effects import chain
from .effects import registry as effects_registry

MAX_LAWS = 8  # fixed slots
#: the laws compiled into the kernels: the registry when this module was imported
COMPILED = registry.LAWS
N_LAWS = len(COMPILED)
if N_LAWS > MAX_LAWS:
    raise RuntimeError(f"{N_LAWS} contact laws registered; raise MAX_LAWS to at least that")


@njit(**INLINE)
def _no_force(c, params, hist):
    return 0.0, 0.0, 0.0, 0.0


@njit(**INLINE)
def _no_reach(t_i, t_j, params):
    return 0.0


_UNUSED = MAX_LAWS - N_LAWS
_F0, _F1, _F2, _F3, _F4, _F5, _F6, _F7 = tuple(
    njit(**INLINE)(law.force.py_func) for law in COMPILED) + (_no_force,) * _UNUSED
_R0, _R1, _R2, _R3, _R4, _R5, _R6, _R7 = tuple(
    njit(**INLINE)(law.reach.py_func) for law in COMPILED) + (_no_reach,) * _UNUSED
#: (parameters, history slots) of each compiled law: the effect blocks start after them
_SIZES = tuple((len(law.PARAMS), len(law.HISTORY)) for law in COMPILED) + ((0, 0),) * _UNUSED


def law_id(name: str) -> int:
    """The id of a registered law in the compiled kernels."""
    law = registry.get_law(name)
    if law not in COMPILED:
        raise KeyError(f"contact law {name!r} was registered after the contact force was "
                       "compiled; register laws before importing pcdem_cli.laws.contact_force")
    return COMPILED.index(law)


def packed_params(contact) -> np.ndarray:
    """The parameter row of a ``ContactConfig``: the law's row, then (only when some effect is
    on) the flag 1 and the effects chain's row."""
    law = registry.get_law(contact.law)
    row = check_row(law, law.pack(contact))
    if not contact.effects:
        return row
    return np.concatenate([row, [1.0], effects_registry.pack_effects(contact.effects,
                                                                        contact.scaling_K)])


def has_effects(law: str, params) -> bool:
    return len(params) > len(registry.get_law(law).PARAMS)


def history_names(law: str, params) -> tuple[str, ...]:
    """The slots of a contact's history row: the law's, then the effects' when ``params``
    carries them."""
    names = registry.get_law(law).HISTORY
    return names + effects_registry.history_names() if has_effects(law, params) else names


def history_width(law: str, params) -> int:
    return len(history_names(law, params))


def moment_width(law: str, params) -> int:
    """Columns of the engine's per-pair ``moment`` array: n x f_t (3), and, when ``params``
    carries effects, the effects' torque on the owner (3 more)."""
    return 6 if has_effects(law, params) else 3


@njit(cache=True, **INLINE)
def contact_reach(law, t_i, t_j, params):
    """Distance beyond outer-layer touching over which an existing contact carries force."""
    if law == 0:
        return _R0(t_i, t_j, params)
    if N_LAWS > 1 and law == 1:
        return _R1(t_i, t_j, params)
    if N_LAWS > 2 and law == 2:
        return _R2(t_i, t_j, params)
    if N_LAWS > 3 and law == 3:
        return _R3(t_i, t_j, params)
    if N_LAWS > 4 and law == 4:
        return _R4(t_i, t_j, params)
    if N_LAWS > 5 and law == 5:
        return _R5(t_i, t_j, params)
    if N_LAWS > 6 and law == 6:
        return _R6(t_i, t_j, params)
    if N_LAWS > 7 and law == 7:
        return _R7(t_i, t_j, params)
    return 0.0


@njit(cache=True, **INLINE)
def _law_force(law, c, params, hist):
    if law == 0:
        return _F0(c, params, hist)
    if N_LAWS > 1 and law == 1:
        return _F1(c, params, hist)
    if N_LAWS > 2 and law == 2:
        return _F2(c, params, hist)
    if N_LAWS > 3 and law == 3:
        return _F3(c, params, hist)
    if N_LAWS > 4 and law == 4:
        return _F4(c, params, hist)
    if N_LAWS > 5 and law == 5:
        return _F5(c, params, hist)
    if N_LAWS > 6 and law == 6:
        return _F6(c, params, hist)
    if N_LAWS > 7 and law == 7:
        return _F7(c, params, hist)
    return 0.0, 0.0, 0.0, 0.0


@njit(cache=True, **INLINE)
def _law_sizes(law):
    """(parameters, history slots) of law ``law``: where its effect blocks start."""
    if law == 0:
        return _SIZES[0]
    if N_LAWS > 1 and law == 1:
        return _SIZES[1]
    if N_LAWS > 2 and law == 2:
        return _SIZES[2]
    if N_LAWS > 3 and law == 3:
        return _SIZES[3]
    if N_LAWS > 4 and law == 4:
        return _SIZES[4]
    if N_LAWS > 5 and law == 5:
        return _SIZES[5]
    if N_LAWS > 6 and law == 6:
        return _SIZES[6]
    if N_LAWS > 7 and law == 7:
        return _SIZES[7]
    return 0, 0


@njit(cache=True, **INLINE)
def contact_force(law, c, params, hist):
    """(fn, ftx, fty, ftz, mx, my, mz) of contact ``c`` (``contract.Contact``) under law id
    ``law``, its effects added (the rules of the module docstring); ``hist`` is updated."""
    fn, ftx, fty, ftz = _law_force(law, c, params, hist)
    if hist[0] == 0.0:
        hist[:] = 0.0  # a forgotten contact restarts from a clean row
        return fn, ftx, fty, ftz, 0.0, 0.0, 0.0
    n_params, n_hist = _law_sizes(law)
    if params.shape[0] > n_params:
        return chain.apply_effects(c, (fn, ftx, fty, ftz, 0.0, 0.0, 0.0),
                                   params[n_params + 1:], hist[n_hist:])
    return fn, ftx, fty, ftz, 0.0, 0.0, 0.0
