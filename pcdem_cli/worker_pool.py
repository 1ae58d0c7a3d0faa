"""Worker processes for specimens run side by side: started afresh ("spawn"), never forked, and
never outliving the work that started them.

GNU OpenMP, the engine's first-choice threading layer (``jit/threads.py``), is not
fork-safe: a child forked from a process whose OpenMP threads have run aborts at its first
parallel loop, and the pool reports a broken worker. A spawned worker imports pcdem anew
(about a second, its kernels loaded from Numba's cache) and serves every task of its pool.

Workers die with their parent. When the parent leaves the pool on an exception (an
interruption, a failure) it terminates every worker and waits for them: a busy worker gets the
SIGTERM as ``interrupt.Interrupted`` at its task's next safe point, so the task closes its
files as "interrupted" (or where it is, if no safe point comes within
``interrupt.SAFE_POINT_GRACE_S``: a cold compile); an idle one just exits. On Linux a worker
also asks the kernel for a SIGTERM if its parent dies without that chance (killed with
SIGKILL).
"""

import ctypes
import multiprocessing
import os
import signal
import sys
from concurrent.futures import ProcessPoolExecutor
from contextlib import contextmanager

from . import interrupt

#: seconds a terminated worker has to close its files before it is killed
TERMINATE_GRACE_S = 20.0
_PR_SET_PDEATHSIG = 1  # linux/prctl.h

_busy = False  # in a worker: a task is running


def _on_signal(signum, frame):
    if _busy:  # every task is a simulation: it stops at its next safe point (interrupt.check),
        interrupt.take_signal(signum, defer=True)  # or where it is if none comes in time
        return
    os._exit(128 + signum)  # idle: nothing to close


def _die_with_parent() -> None:
    if not sys.platform.startswith("linux"):
        return
    try:
        ctypes.CDLL(None, use_errno=True).prctl(_PR_SET_PDEATHSIG, signal.SIGTERM)
    except (OSError, AttributeError):
        return


def _start_worker(initializer) -> None:
    for signum in interrupt.SIGNALS:
        signal.signal(signum, _on_signal)
    _die_with_parent()
    if initializer is not None:
        initializer()


def _call(fn, *args, **kwargs):
    """A task in a worker, marked busy while it runs (see ``_on_signal``). A task stopped by
    a signal has closed its files on the way out; the worker then ends with it."""
    global _busy
    _busy = True
    try:
        return fn(*args, **kwargs)
    except interrupt.Interrupted as stop:
        os._exit(stop.exit_code)
    finally:
        _busy = False


class WorkerPool:
    """``submit`` and ``map`` of a ``ProcessPoolExecutor`` whose tasks know they are busy."""

    def __init__(self, executor: ProcessPoolExecutor):
        self.executor = executor

    def submit(self, fn, /, *args, **kwargs):
        return self.executor.submit(_call, fn, *args, **kwargs)

    def close(self) -> None:
        """Wait for the workers to end (after a worker died, the pool stops the others)."""
        self.executor.shutdown(wait=True)

    def map(self, fn, *iterables) -> list:
        """The results in order (every task submitted at once, as ``Executor.map`` does)."""
        futures = [self.submit(fn, *args) for args in zip(*iterables, strict=True)]
        return [f.result() for f in futures]


def stop_workers(executor: ProcessPoolExecutor) -> None:
    """Cancel what waits, terminate the workers (they close their files) and wait for them,
    then for the pool's manager thread. Left running, that thread closed its wake-up pipe
    while the interpreter's exit hook wrote to it ("Bad file descriptor", a traceback after
    the one-line message); ``shutdown(wait=False)`` forgets the thread, so it is kept here."""
    processes = list(getattr(executor, "_processes", {}).values())  # CPython keeps them here
    manager = getattr(executor, "_executor_manager_thread", None)
    executor.shutdown(wait=False, cancel_futures=True)
    for process in processes:
        if process.is_alive():
            process.terminate()
    for process in processes:
        process.join(TERMINATE_GRACE_S)
        if process.is_alive():
            process.kill()
            process.join()
    if manager is not None:
        manager.join(TERMINATE_GRACE_S)


@contextmanager
def worker_pool(workers: int, initializer=None):
    """A pool of ``workers`` spawned processes (``WorkerPool``); leaving it on an exception
    stops every worker first."""
    executor = ProcessPoolExecutor(max_workers=workers, initializer=_start_worker,
                                   initargs=(initializer,),
                                   mp_context=multiprocessing.get_context("spawn"))
    try:
        yield WorkerPool(executor)
    except BaseException:
        stop_workers(executor)
        raise
    executor.shutdown(wait=True)
