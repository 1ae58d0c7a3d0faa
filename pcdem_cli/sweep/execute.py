"""Run a sweep's tasks (one specimen of one variant each) on an executor, resumably.

The same code path serves local worker processes and a Dask cluster: both are driven through the
``concurrent.futures`` interface (Dask's ``Client.get_executor()``). A task writes its specimen
folder ``<variant>/specimens/seed_<s>/`` in the shared output folder; ``summary.json`` there
(written last) marks it done, ``error.json`` marks it failed. A re-run skips what is done and
retries the rest, so a sweep killed midway continues where it stopped.
"""

import json
import shutil
import signal
import traceback
from concurrent.futures import FIRST_COMPLETED, wait
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path

import numba

from ..config.mix import MixConfig
from ..engine.numerics import EngineHealthError
from ..errors import UserError
from ..protocols.specimen.ensemble import specimen_dir
from ..protocols.specimen.run import run_specimen
from ..worker_pool import worker_pool

CONFIG_FILE = "config.yaml"  # the variant's resolved config, `pcdem run` reads it as it is
ERROR_FILE = "error.json"
DONE, FAILED, MISSING = "done", "failed", "missing"


@dataclass(frozen=True, eq=False)  # hashed by identity: one task, one entry
class Task:
    variant_dir: Path
    config: dict  # the resolved config (plain data: travels to any worker)
    seed: int


def specimen_status(variant_dir: Path, seed: int) -> str:
    d = specimen_dir(variant_dir, seed)
    if (d / "summary.json").is_file():
        return DONE
    return FAILED if (d / ERROR_FILE).is_file() else MISSING


def read_error(variant_dir: Path, seed: int) -> str:
    path = specimen_dir(variant_dir, seed) / ERROR_FILE
    return json.loads(path.read_text(encoding="utf-8"))["error"] if path.is_file() else ""


def run_task(config: dict, seed: int, variant_dir: str) -> str:
    """Worker side: one specimen, one Numba thread. A failed run is recorded, not raised."""
    numba.set_num_threads(1)
    out = specimen_dir(Path(variant_dir), seed)
    if out.exists():  # what an interrupted or failed attempt left
        shutil.rmtree(out)
    previous = _interruptible()
    try:
        run_specimen(MixConfig.model_validate(config), seed, out,
                     str(Path(variant_dir) / CONFIG_FILE))
        return DONE
    except EngineHealthError as err:
        _record_failure(out, seed, "the run stopped: " + "; ".join(err.lines), "")
    except Exception as err:  # noqa: BLE001 - one variant's crash must not stop the others
        _record_failure(out, seed, f"{type(err).__name__}: {err}", traceback.format_exc())
    finally:
        _restore(previous)
    return FAILED


def _record_failure(out: Path, seed: int, message: str, trace: str) -> None:
    out.mkdir(parents=True, exist_ok=True)
    text = json.dumps({"seed": seed, "error": message, "traceback": trace}, indent=2)
    (out / ERROR_FILE).write_text(text + "\n", encoding="utf-8")


def _ignore_interrupt() -> None:
    """Initializer of local workers: an idle worker ignores Ctrl-C (the sweep handles it)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)


def _interruptible():
    """A busy worker stops its specimen on Ctrl-C (its folder is redone on the next run)."""
    try:
        return signal.signal(signal.SIGINT, signal.default_int_handler)
    except ValueError:  # not the main thread (an in-process Dask worker): nothing to change
        return None


def _restore(previous) -> None:
    if previous is not None:
        signal.signal(signal.SIGINT, previous)


@dataclass
class Pool:
    executor: object  # a concurrent.futures.Executor
    slots: int  # tasks that run at once
    description: str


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
        with worker_pool(workers, initializer=_ignore_interrupt) as pool:
            yield Pool(pool, workers, f"{workers} local worker process(es)")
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


def execute(tasks: list[Task], pool: Pool, on_update=None) -> dict[Task, str]:
    """Run every task; returns its status. At most ``pool.slots`` tasks are submitted at a
    time, so on Ctrl-C nothing waits in a queue: the running ones stop, the rest never start
    (KeyboardInterrupt is re-raised)."""
    waiting = iter(tasks)
    in_flight: dict = {}
    status: dict[Task, str] = {}

    def submit_next() -> None:
        task = next(waiting, None)
        if task is not None:
            future = pool.executor.submit(run_task, task.config, task.seed,
                                          str(task.variant_dir))
            in_flight[future] = task

    try:
        for _ in range(pool.slots):
            submit_next()
        while in_flight:
            finished, _ = wait(in_flight, return_when=FIRST_COMPLETED)
            for future in finished:
                task = in_flight.pop(future)
                status[task] = _outcome(future, task)
                submit_next()
            if on_update is not None:
                on_update(status, len(tasks))
    except KeyboardInterrupt:
        for future in in_flight:
            future.cancel()
        raise
    return status


def _outcome(future, task: Task) -> str:
    try:
        return future.result()
    except Exception as err:  # noqa: BLE001 - the worker process itself died
        _record_failure(specimen_dir(task.variant_dir, task.seed), task.seed,
                        f"the worker died: {type(err).__name__}: {err}", "")
        return FAILED
