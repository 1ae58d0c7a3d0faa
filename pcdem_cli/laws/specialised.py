"""The contact force the engine inlines: specialised to one law and one set of effects, or
shared by all.

``contact_force`` (its own module) compiles every registered law and every registered effect
into each caller, so that a value or an effect switched on never recompiles. The price is the
cold compile: the engine's two contact kernels took 82 s of a 94 s cold ``pcdem bench pour``,
where the run uses the Hooke law and no effect (docs/engine.md, "Cost"). The engine's kernels
therefore take a *variant* instead of a law id: an integer that names the law and the enabled
effects (``variant``), passed as a compile-time constant (``numba.literally``), so that Numba
compiles, and caches on disk, one kernel per variant with only that law's force and those
effects' terms in it, or the ``SHARED`` kernel (below).

``variant_force`` gives the same forces as ``contact_force`` bit for bit (the same inlined
functions in the same order, tests/laws/test_specialised.py): it leaves out only the laws
not named and the effects that are off. The single-contact driver and the two-sphere test
keep the general ``contact_force``.

Which kernels a run compiles is its choice (``variant(..., specialise=)``, the config's
``numerics.engine_kernel``). Specialised, each effect set is its own kernel: the shortest
first run, but a process that meets many effect sets compiles each (the default test suite
meets about fifteen: its cold run took 13:28 and 15:45 instead of 9:02). Shared (the default),
a run with no effect compiles its law alone and every run with effects shares the ``SHARED``
kernel, ``contact_force`` itself with every law and effect, compiled once.
"""

import numpy as np
from numba import types
from numba.extending import overload

from . import contact_force
from .effects import chain

#: the variant of the shared kernel: every law and every effect, the law id read at run time
SHARED = -1


def variant(law: str, params, specialise: bool = False) -> int:
    """The variant of law ``law`` with the packed row ``params``
    (``contact_force.packed_params``): the law's id, plus ``MAX_LAWS`` times the mask of the
    effects switched on in the row; unless ``specialise``, ``SHARED`` where any effect is on
    (module docstring)."""
    law_id = contact_force.law_id(law)
    n_params = contact_force.SIZES[law_id][0]
    params = np.asarray(params)
    mask = chain.mask_of(params[n_params + 1:]) if params.shape[0] > n_params else 0
    if mask and not specialise:
        return SHARED
    return law_id + contact_force.MAX_LAWS * mask


def split(variant_value: int) -> tuple[int, int]:
    """(law id, effect mask) of a variant."""
    return variant_value % contact_force.MAX_LAWS, variant_value // contact_force.MAX_LAWS


def _constant(variant_type):
    """The variant's value when Numba types it as a constant, else None (the overload then
    does not match: a kernel must receive its variant through ``numba.literally``)."""
    if isinstance(variant_type, types.IntegerLiteral):
        return variant_type.literal_value
    return None


def variant_force(variant, law, c, params, hist):
    """(fn, ftx, fty, ftz, mx, my, mz) of contact ``c`` under ``variant``; ``law``, the law's
    id, is read only by the ``SHARED`` kernel (compiled code only)."""
    raise NotImplementedError("variant_force is compiled code: call it from a Numba kernel")


def variant_reach(variant, law, t_i, t_j, params):
    """``contact_force.contact_reach`` of the variant's law (compiled code only)."""
    raise NotImplementedError("variant_reach is compiled code: call it from a Numba kernel")


@overload(variant_force, inline="always", prefer_literal=True)
def _variant_force(variant, law, c, params, hist):
    if _constant(variant) is None:
        return None
    if _constant(variant) == SHARED:
        general = contact_force.contact_force

        def impl(variant, law, c, params, hist):
            return general(law, c, params, hist)
        return impl
    law_id, mask = split(_constant(variant))
    force = contact_force.LAW_FORCES[law_id]
    n_params, n_hist = contact_force.SIZES[law_id]
    effects = chain.chain_for(mask)

    if mask == 0:
        def impl(variant, law, c, params, hist):
            fn, ftx, fty, ftz = force(c, params, hist)
            if hist[0] == 0.0:
                hist[:] = 0.0  # a forgotten contact restarts from a clean row
            return fn, ftx, fty, ftz, 0.0, 0.0, 0.0
        return impl

    def impl(variant, law, c, params, hist):
        fn, ftx, fty, ftz = force(c, params, hist)
        if hist[0] == 0.0:
            hist[:] = 0.0
            return fn, ftx, fty, ftz, 0.0, 0.0, 0.0
        return effects(c, (fn, ftx, fty, ftz, 0.0, 0.0, 0.0), params[n_params + 1:],
                       hist[n_hist:])
    return impl


@overload(variant_reach, inline="always", prefer_literal=True)
def _variant_reach(variant, law, t_i, t_j, params):
    if _constant(variant) is None:
        return None
    if _constant(variant) == SHARED:
        general = contact_force.contact_reach

        def impl(variant, law, t_i, t_j, params):
            return general(law, t_i, t_j, params)
        return impl
    reach = contact_force.LAW_REACHES[split(_constant(variant))[0]]

    def impl(variant, law, t_i, t_j, params):
        return reach(t_i, t_j, params)
    return impl
