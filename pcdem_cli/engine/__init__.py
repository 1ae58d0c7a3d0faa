"""The Numba DEM engine: neighbour search, contact history, walls, force assembly, integration.

Kernels (``neighbors``, ``history``, ``forces``, ``integrate``, ``walls``, ``stepper``) take and
return arrays only; ``simulation.Simulation`` is the thin Python driver that owns the arrays.
The algorithm and its measured performance are described in docs/engine.md.
"""

from .jit import drop_stale_cache
from .threads import prefer_openmp

drop_stale_cache()  # before any kernel can be loaded from Numba's on-disk cache
prefer_openmp()  # before the first parallel loop starts the thread pool
