"""Which threading layer runs the engine's parallel kernels: OpenMP first.

A time step launches two parallel loops (pair forces, then the per-particle pass), each of a
few hundred microseconds, so the cost of waking the thread pool is paid twice per step.
Numba's default order tries TBB first; on the 2-core development machine (a virtual machine)
a parallel loop of 45 us of work ran 0.93x as fast on two TBB threads as on one, and one of
450 us 1.29x, against 1.71x and 1.83x with OpenMP, whose threads wait spinning for a moment
before they sleep (docs/engine.md, "Threads"; benchmarks/threading_layers.py). So pcdem asks
for OpenMP first, then TBB, then Numba's own workqueue, unless the user has chosen
(``NUMBA_THREADING_LAYER`` or ``NUMBA_THREADING_LAYER_PRIORITY``). The spinning has a price
when other processes want the cores (the same 45 us loop took 8 ms on two OpenMP threads with
two other busy processes): there, one thread, or TBB, is the better choice. The choice must
be made before the first parallel loop runs; it is also written into the environment so that
worker processes make the same one.
"""

import os

import numba

PRIORITY = ("omp", "tbb", "workqueue")
_USER_CHOICES = ("NUMBA_THREADING_LAYER", "NUMBA_THREADING_LAYER_PRIORITY")


def prefer_openmp() -> None:
    """Put OpenMP first in Numba's threading-layer order, unless the user chose one."""
    if any(name in os.environ for name in _USER_CHOICES):
        return
    os.environ["NUMBA_THREADING_LAYER_PRIORITY"] = " ".join(PRIORITY)
    numba.config.THREADING_LAYER_PRIORITY = list(PRIORITY)


def threading_layer() -> str:
    """The layer in use, or "not started" before the first parallel loop has run."""
    try:
        return numba.threading_layer()
    except ValueError:
        return "not started"
