"""Worker processes for specimens run side by side: started afresh ("spawn"), never forked.

GNU OpenMP, the engine's first-choice threading layer (``jit/threads.py``), is not
fork-safe: a child forked from a process whose OpenMP threads have run aborts at its first
parallel loop, and the pool reports a broken worker. A spawned worker imports pcdem anew
(about a second, its kernels loaded from Numba's cache) and serves every task of its pool.
"""

import multiprocessing
from concurrent.futures import ProcessPoolExecutor


def worker_pool(workers: int, initializer=None) -> ProcessPoolExecutor:
    """A process pool of ``workers`` spawned processes."""
    return ProcessPoolExecutor(max_workers=workers, initializer=initializer,
                               mp_context=multiprocessing.get_context("spawn"))
