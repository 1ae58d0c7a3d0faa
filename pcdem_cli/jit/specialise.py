"""Calling a kernel compiled for a constant argument without paying for its dispatch.

A kernel that calls ``numba.literally(x)`` is compiled, and cached on disk, once per value of
``x``. Called from Python, Numba's dispatcher first types the call with ``x`` as a plain
integer, gives up when it reaches ``literally`` and types it again with the constant: about
4 ms per call, which the engine's loop, called once per neighbour-list rebuild, would pay
thousands of times in a run. ``call_with_constant`` asks the dispatcher once for the entry
point of the constant's signature (from memory, the disk cache or a compilation) and calls
that directly afterwards.
"""

import numba
from numba.core import types

_ENTRIES: dict = {}


def call_with_constant(dispatcher, args: tuple, at: int):
    """``dispatcher(*args)`` with ``args[at]`` (an int) compiled in as a constant."""
    arg_types = tuple(numba.typeof(a) for a in args)
    key = (dispatcher, at, args[at], arg_types)
    entry = _ENTRIES.get(key)
    if entry is None:
        signature = list(arg_types)
        signature[at] = types.literal(args[at])
        entry = _ENTRIES[key] = dispatcher.compile(tuple(signature))
    return entry(*args)
