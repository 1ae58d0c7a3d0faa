"""How pcdem's compiled code is built and started: the Numba flags, the stale-cache guard and
the threading layer.

It sits below every package with compiled code (laws, engine, calibrate). Importing it
changes nothing: ``prepare()`` does the two things that must happen once per process before
the first compiled kernel runs, and is called where work starts (the command line, a
``Simulation``, the single-contact driver, the two-sphere fast loop, the test suite).
"""

from .cache_guard import drop_stale_cache, keep_own_cache, use_own_cache
from .flags import INLINE, JIT, PARALLEL_JIT
from .threads import prefer_openmp, threading_layer

__all__ = ["INLINE", "JIT", "PARALLEL_JIT", "prepare", "threading_layer", "use_own_cache"]

_prepared = False


def prepare() -> None:
    """Clear cached kernels compiled from older sources, then put OpenMP first in the threading
    layer's order (unless the user chose one), keeping a registering process's own cache
    folder through that change. Idempotent; cheap after the first call."""
    global _prepared
    if _prepared:
        return
    drop_stale_cache()
    prefer_openmp()
    keep_own_cache()
    _prepared = True
