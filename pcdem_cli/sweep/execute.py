"""Run a sweep's tasks (one specimen of one variant each) on an executor, resumably.

The same code path serves local worker processes and a Dask cluster: both are driven through the
``concurrent.futures`` interface (Dask's ``Client.get_executor()``). A task writes its specimen
folder ``<variant>/specimens/seed_<s>/`` in the shared output folder; ``summary.json`` there
(written last) marks it done, ``error.json`` marks it failed. A re-run skips what is done and
retries the rest, so a sweep killed midway continues where it stopped.

A failing task never stops the others: an exception in the specimen is recorded in its
``error.json``. A worker that dies (killed, out of memory) breaks a local pool: the pool stops
the other workers, whose tasks record that they were interrupted (``interrupted.json``) as
they close their files. Those are run again in a fresh pool; the task without that mark is
the one whose worker died, and its ``error.json`` says so.
"""

import shutil
import traceback
from collections.abc import Callable
from concurrent.futures import FIRST_COMPLETED, wait
from concurrent.futures.process import BrokenProcessPool
from contextlib import ExitStack, contextmanager
from dataclasses import dataclass
from pathlib import Path

import numba

from ..config.mix import MixConfig
from ..engine.numerics import EngineHealthError
from ..errors import UserError
from ..io.json_files import read_json, write_json
from ..pores.specimen import pores_record
from ..protocols.specimen.ensemble import specimen_dir
from ..protocols.specimen.run import run_specimen
from ..worker_pool import worker_pool

CONFIG_FILE = "config.yaml"  # the variant's resolved config, `pcdem run` reads it as it is
ERROR_FILE = "error.json"
INTERRUPTED_FILE = "interrupted.json"  # an attempt stopped by a signal: redone, not failed
DONE, FAILED, MISSING = "done", "failed", "missing"


@dataclass(frozen=True, eq=False)  # hashed by identity: one task, one entry
class Task:
    """One specimen of one variant. ``execute`` runs anything with a ``folder`` (where its
    outputs, ``error.json`` and ``interrupted.json`` go), ``slots`` (the cores it takes) and a
    ``submit(executor)`` whose function records its own failures and returns DONE or FAILED,
    as ``run_task`` does."""

    variant_dir: Path
    config: dict  # the resolved config (plain data: travels to any worker)
    seed: int
    threads: int = 1  # Numba threads of the specimen (the results do not depend on them)
    pores: bool = False  # also its pores (pores.json), for a sweep's pores metrics
    pores_extras: tuple[bool, bool] = (False, False)  # and its whole section, its pore sizes
    # the config as the specimen's summary names it: relative to the sweep's or the paper's
    # folder, so a folder moved or committed elsewhere names its own file (None: the absolute
    # path of the variant's config)
    config_label: str | None = None

    @property
    def folder(self) -> Path:
        return specimen_dir(self.variant_dir, self.seed)

    @property
    def slots(self) -> int:
        return self.threads

    def submit(self, executor):
        return executor.submit(run_task, self.config, self.seed, str(self.variant_dir),
                               self.threads, self.pores, self.pores_extras, self.config_label)


def specimen_status(variant_dir: Path, seed: int) -> str:
    d = specimen_dir(variant_dir, seed)
    if (d / "summary.json").is_file():
        return DONE
    return FAILED if (d / ERROR_FILE).is_file() else MISSING


def read_error(variant_dir: Path, seed: int) -> str:
    path = specimen_dir(variant_dir, seed) / ERROR_FILE
    return read_json(path)["error"] if path.is_file() else ""


def run_task(config: dict, seed: int, variant_dir: str, threads: int = 1,
             pores: bool = False, pores_extras: tuple[bool, bool] = (False, False),
             config_label: str | None = None) -> str:
    """Worker side: one specimen on ``threads`` Numba threads (one unless the task takes
    several slots), then its pores if asked (``pores_extras``: the whole section's flow, the
    pore sizes). A failed run is recorded, not raised."""
    numba.set_num_threads(max(1, min(threads, numba.config.NUMBA_NUM_THREADS)))
    out = specimen_dir(Path(variant_dir), seed)
    if out.exists():  # what an interrupted or failed attempt left
        shutil.rmtree(out)

    def work():
        label = config_label or str(Path(variant_dir) / CONFIG_FILE)
        summary = run_specimen(MixConfig.model_validate(config), seed, out, label)
        if pores:
            section, sizes = pores_extras
            pores_record(out, summary["final_porosity"], section=section, sizes=sizes)

    return recorded_run(out, work, seed=seed)


def recorded_run(out: Path, work, **identity) -> str:
    """Worker side of every task: ``work()``; DONE, or FAILED with its ``error.json`` in
    ``out`` (one task's crash must not stop the others); a signal is recorded in
    ``interrupted.json`` (the task is run again) and re-raised. What an earlier attempt
    recorded in ``out`` goes first, so a task that succeeds on a rerun is not left marked
    failed."""
    for earlier in (ERROR_FILE, INTERRUPTED_FILE):
        (out / earlier).unlink(missing_ok=True)
    try:
        work()
        return DONE
    except EngineHealthError as err:
        record_failure(out, "the run stopped: " + "; ".join(err.lines), "", **identity)
    except Exception as err:  # noqa: BLE001 - recorded, the other tasks go on
        record_failure(out, f"{type(err).__name__}: {err}", traceback.format_exc(), **identity)
    except KeyboardInterrupt as err:  # what was recorded is closed; say so, go on
        record_interrupted(out, err, **identity)
        raise
    return FAILED


def record_failure(out: Path, message: str, trace: str, **identity) -> None:
    """``error.json`` in ``out``: the task failed (``identity``: e.g. its seed)."""
    out.mkdir(parents=True, exist_ok=True)
    write_json(out / ERROR_FILE, {**identity, "error": message, "traceback": trace})


def record_interrupted(out: Path, err: BaseException, **identity) -> None:
    """``interrupted.json`` in ``out``: a signal stopped the task; it is run again."""
    out.mkdir(parents=True, exist_ok=True)
    write_json(out / INTERRUPTED_FILE, {**identity, "signal": str(err)}, indent=None)


@dataclass
class Pool:
    executor: object  # what ``submit`` goes to: a WorkerPool, or a Dask executor
    slots: int  # tasks that run at once
    description: str
    #: a fresh local pool after a worker died (None: the cluster replaces its own workers)
    restart: Callable[[], object] | None = None


def require_dask():
    """(Client, LocalCluster) of dask.distributed, or a user error naming the extra."""
    try:
        from distributed import Client, LocalCluster
    except ImportError:
        raise UserError("--dask: Dask is not installed; install the optional extra: "
                        "pip install 'pcdem[dask]'") from None
    return Client, LocalCluster


@contextmanager
def open_pool(workers: int, dask: str | None = None):
    """Local worker processes, or a Dask cluster (``dask``: scheduler address or 'local')."""
    if dask is None:
        with ExitStack() as pools:
            def fresh():
                return pools.enter_context(worker_pool(workers))

            yield Pool(fresh(), workers, f"{workers} local worker process(es)", fresh)
        return
    Client, LocalCluster = require_dask()
    cluster = None
    if dask == "local":
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                               dashboard_address=None)
        client = Client(cluster)
    else:
        try:
            client = Client(dask, timeout="20s")
        except (OSError, TimeoutError) as err:
            raise UserError(f"--dask {dask}: cannot reach the scheduler ({err}); give its "
                            "address (tcp://host:8786) or 'local'") from None
    try:
        slots = max(1, sum(w["nthreads"] for w in client.scheduler_info()["workers"].values()))
        where = "a local Dask cluster" if cluster else f"the Dask scheduler {dask}"
        yield Pool(client.get_executor(pure=False), slots, f"{where} ({slots} slots)")
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


def execute(tasks: list, pool: Pool, on_update=None) -> dict:
    """Run every task; returns its status. Tasks are submitted in order while their slots fit
    in ``pool.slots`` (a task of several slots waits until they are free; it takes at most
    all), so on an interruption nothing waits in a queue: the running ones stop, the rest
    never start (the KeyboardInterrupt is re-raised)."""
    waiting = list(reversed(tasks))  # the next task is popped from the end
    in_flight: dict = {}
    status: dict[Task, str] = {}
    try:
        while waiting or in_flight:
            while waiting and _used(in_flight, pool) + _slots(waiting[-1], pool) <= pool.slots:
                task = waiting.pop()
                in_flight[task.submit(pool.executor)] = task
            finished, _ = wait(in_flight, return_when=FIRST_COMPLETED)
            if pool.restart is not None and any(_broke(f) for f in finished):
                wait(in_flight)  # every future of a broken pool ends at once
                done = {f: t for f, t in in_flight.items() if not _broke(f)}
                lost = [t for f, t in in_flight.items() if _broke(f)]
                in_flight.clear()
                status.update({t: _outcome(f, t) for f, t in done.items()})
                pool.executor.close()  # its workers have closed their files
                pool.executor = pool.restart()
                for task in lost:
                    if _was_interrupted(task):  # stopped by the broken pool: again
                        waiting.append(task)
                    else:
                        status[task] = _worker_died(task)
            for future in finished:
                if future in in_flight:
                    task = in_flight.pop(future)
                    status[task] = _outcome(future, task)
            if on_update is not None:
                on_update(status, len(tasks))
    except KeyboardInterrupt:
        for future in in_flight:
            future.cancel()
        raise
    return status


def _slots(task, pool: Pool) -> int:
    return min(task.slots, pool.slots)


def _used(in_flight: dict, pool: Pool) -> int:
    return sum(_slots(t, pool) for t in in_flight.values())


def run_tasks(tasks: list, workers: int, dask: str | None, progress=None, pool=None) -> dict:
    """``execute`` on ``pool``, or on a pool opened for it (``open_pool``); ``progress``
    (``start(pool)``, then called as ``on_update``) sees the pool it runs on."""
    if pool is not None:
        return execute(tasks, pool, progress)
    with open_pool(workers, dask) as opened:
        if progress is not None:
            progress.start(opened)
        return execute(tasks, opened, progress)


def _broke(future) -> bool:
    return future.done() and isinstance(future.exception(), BrokenProcessPool)


def _was_interrupted(task) -> bool:
    return (task.folder / INTERRUPTED_FILE).is_file()


def _worker_died(task) -> str:
    record_failure(task.folder, "the worker process running this task died (killed by a "
                   "signal, or out of memory)", "")
    return FAILED


def _outcome(future, task) -> str:
    try:
        return future.result()
    except Exception as err:  # noqa: BLE001 - the worker process itself died (Dask)
        record_failure(task.folder, f"the worker died: {type(err).__name__}: {err}", "")
        return FAILED
