"""Selection of the contact law inside the compiled kernels.

The kernels call ``law_force(law_id, ...)``, which branches on an integer law id to the law
module's own ``force`` (the engine <-> law contract of ``pcdem_cli.laws``). Why a branch
rather than passing ``force`` as a function argument: Numba keys a compiled function on the
*identity* of a dispatcher argument, so such kernels are never found in the on-disk cache
(recompiled every run), and first-class function *types* do cache but are called through a
pointer that cannot be inlined (measured: about 10x slower per call). The branch is free
(the same law for every pair, perfectly predicted) and the law code is inlined.

Numeric values enter as the ``params`` array, so changing a value never recompiles.

Effects (``pcdem_cli.laws.effects``) ride on the same arrays: ``packed_params`` appends, after
the law's own parameters, a flag and the chain's packed row, and the contact history gets the
chain's slots after the law's. ``law_force`` applies the chain after the law when the row is
longer than the law's; a run without effects pays one length comparison per contact. The
kernels pass the contact's relative angular velocity, and the chain may return a torque (a
couple on the two bodies, rolling resistance): the pair kernel keeps it in three more columns
of its ``moment`` array, which exist only when effects are on (``moment_width``).
Compiling a law in: import its module here, add its name to ``COMPILED``, inline its
``force`` and ``reach`` as below and add one branch to ``law_reach`` and ``law_force``.
Every compiled law is part of every kernel (compile time), so only laws in use belong here.
The Burger and Kelvin-Voigt laws are compiled in but, today, tested here only for cost.
Numba's cache does not notice edits to the modules a kernel calls into (the laws, walls,
this module); ``jit.drop_stale_cache`` clears the engine's and the laws' cached kernels when
any of those sources changes.
"""

import numpy as np
from numba import njit

from pcdem_cli.laws import burger, hooke, kelvin_voigt, registry
from pcdem_cli.laws.effects import chain

from .jit import JIT

#: laws the kernels are compiled with; a law's id is its index in the laws registry
COMPILED = ("hooke", "burger", "kelvin_voigt")
HOOKE = registry.LAW_NAMES.index("hooke")
BURGER = registry.LAW_NAMES.index("burger")
KELVIN_VOIGT = registry.LAW_NAMES.index("kelvin_voigt")

# Each law's own ``force`` (its Python source, the single definition) inlined at Numba-IR level
# into the kernels, so that it is compiled under the engine's flags (no Python zero-division
# checks) and without a call per contact; measured on the benchmark packing: 43 -> 22 ns per
# Hooke contact.
_INLINE = {"inline": "always", "error_model": "numpy"}
_hooke_force = njit(**_INLINE)(hooke.force.py_func)
_hooke_reach = njit(**_INLINE)(hooke.reach.py_func)
_burger_force = njit(**_INLINE)(burger.force.py_func)
_burger_reach = njit(**_INLINE)(burger.reach.py_func)
_kelvin_voigt_force = njit(**_INLINE)(kelvin_voigt.force.py_func)
_kelvin_voigt_reach = njit(**_INLINE)(kelvin_voigt.reach.py_func)


#: parameters and history slots of each compiled law: an effect block starts after them
_HOOKE_SIZES = (len(hooke.PARAMS), len(hooke.HISTORY))
_BURGER_SIZES = (len(burger.PARAMS), len(burger.HISTORY))
_KELVIN_VOIGT_SIZES = (len(kelvin_voigt.PARAMS), len(kelvin_voigt.HISTORY))
N_EFFECT_HISTORY = len(chain.history_names())


def packed_params(contact) -> np.ndarray:
    """The engine's parameter row for a contact config: the law's row, then (only when some
    effect is on) the flag 1 and the effects chain's row."""
    row = law_module(contact.law).pack(contact)
    if not contact.effects:
        return row
    return np.concatenate([row, [1.0], chain.pack_effects(contact.effects)])


def history_width(law: str, params) -> int:
    """History slots per contact: the law's, and the effects' when ``params`` carries them."""
    module = law_module(law)
    with_effects = len(params) > len(module.PARAMS)
    return len(module.HISTORY) + (N_EFFECT_HISTORY if with_effects else 0)


def moment_width(law: str, params) -> int:
    """Columns of the engine's per-pair ``moment`` array: n x f_t (3), and, when ``params``
    carries effects, the effects' torque on the owner (3 more)."""
    return 6 if len(params) > len(law_module(law).PARAMS) else 3


def law_module(name: str):
    """The law module of a registered name that the engine is compiled with."""
    module = registry.get_law(name)
    if name not in COMPILED:
        raise KeyError(f"contact law {name!r} is registered but not compiled into the engine; "
                       f"compiled: {', '.join(COMPILED)}")
    return module


def law_id(name: str) -> int:
    law_module(name)
    return registry.LAW_NAMES.index(name)


@njit(inline="always", **JIT)
def law_reach(law, t_i, t_j, params):
    """Distance beyond outer-layer touching over which an existing contact carries force."""
    if law == HOOKE:
        return _hooke_reach(t_i, t_j, params)
    if law == BURGER:
        return _burger_reach(t_i, t_j, params)
    if law == KELVIN_VOIGT:
        return _kelvin_voigt_reach(t_i, t_j, params)
    return 0.0


@njit(inline="always", **JIT)
def _law_sizes(law):
    if law == HOOKE:
        return _HOOKE_SIZES
    if law == BURGER:
        return _BURGER_SIZES
    return _KELVIN_VOIGT_SIZES


@njit(inline="always", **JIT)
def law_force(law, u, u_dot, dt, r_i, t_i, r_j, t_j, wall, m_eff, dsx, dsy, dsz,
              nx, ny, nz, wx, wy, wz, params, hist):
    """(fn, ftx, fty, ftz, mx, my, mz): the law ``law``'s forces (the contract in
    ``pcdem_cli.laws``), then the enabled effects', and the effects' torque M on i (a couple:
    -M on j; zero without effects). (wx, wy, wz) is ω_i - ω_j (ω_i at a wall)."""
    fn = ftx = fty = ftz = 0.0
    mx = my = mz = 0.0
    if law == HOOKE:
        fn, ftx, fty, ftz = _hooke_force(u, u_dot, dt, r_i, t_i, r_j, t_j, wall, m_eff, dsx,
                                         dsy, dsz, nx, ny, nz, params, hist)
    elif law == BURGER:
        fn, ftx, fty, ftz = _burger_force(u, u_dot, dt, r_i, t_i, r_j, t_j, wall, m_eff, dsx,
                                          dsy, dsz, nx, ny, nz, params, hist)
    elif law == KELVIN_VOIGT:
        fn, ftx, fty, ftz = _kelvin_voigt_force(u, u_dot, dt, r_i, t_i, r_j, t_j, wall, m_eff,
                                                dsx, dsy, dsz, nx, ny, nz, params, hist)
    n_params, n_hist = _law_sizes(law)
    if params.shape[0] > n_params:
        fn, ftx, fty, ftz, mx, my, mz = chain.apply_effects_with_torque(
            u, u_dot, dt, r_i, t_i, r_j, t_j, wall, m_eff, dsx, dsy, dsz, nx, ny, nz,
            wx, wy, wz, fn, ftx, fty, ftz, params[n_params + 1:], hist[n_hist:])
    return fn, ftx, fty, ftz, mx, my, mz
