"""Several specimens of one config (seeds seed, seed + 1, ...), on all cores.

One specimen uses every Numba thread in this process. Several run in worker processes with one
Numba thread each (specimens are independent, so processes scale better than threads and
never oversubscribe the cores). Each specimen writes its own folder
``specimens/seed_<s>/``; the run folder's ``run.h5`` links them (HDF5 external links), so one
file opens every specimen.
"""

import functools
import os
from pathlib import Path

import h5py
import numba

from ...config.mix import MixConfig
from ...progress import Progress
from ...worker_pool import worker_pool
from .run import run_specimen


def specimen_dir(out_dir: Path, seed: int) -> Path:
    return out_dir / "specimens" / f"seed_{seed}"


def _progress(label: str, interval_s: float, stage: str) -> Progress:
    return Progress(f"{label}{stage}", interval_s=interval_s)


def _run_in_worker(cfg: MixConfig, seed: int, out_dir: Path, config_path: str, quiet: bool,
                   compare_laws: tuple[str, ...]):
    numba.set_num_threads(1)
    progress = None if quiet else functools.partial(_progress, f"seed {seed} ", 10.0)
    return run_specimen(cfg, seed, specimen_dir(out_dir, seed), config_path, progress,
                        compare_laws)


def run_specimens(cfg: MixConfig, seeds: list[int], out_dir: Path, config_path: str,
                  workers: int | None = None, quiet: bool = False,
                  compare_laws: tuple[str, ...] = ()) -> list[dict]:
    """Run every seed; returns their summaries in seed order."""
    out_dir.mkdir(parents=True, exist_ok=True)
    workers = min(len(seeds), workers or os.cpu_count() or 1)
    if workers <= 1 or len(seeds) == 1:
        summaries = []
        for seed in seeds:
            progress = None if quiet else functools.partial(
                _progress, f"seed {seed} " if len(seeds) > 1 else "", 0.5)
            summaries.append(run_specimen(cfg, seed, specimen_dir(out_dir, seed), config_path,
                                          progress, compare_laws))
    else:
        with worker_pool(workers) as pool:
            futures = [pool.submit(_run_in_worker, cfg, s, out_dir, config_path, quiet,
                                   compare_laws) for s in seeds]
            summaries = [f.result() for f in futures]
    link_specimens(out_dir, seeds)
    return summaries


def link_specimens(out_dir: Path, seeds: list[int]) -> None:
    """``run.h5`` of the run folder: one external link per specimen, ``/seed_<s>``."""
    with h5py.File(out_dir / "run.h5", "w") as h5:
        h5.attrs["seeds"] = seeds
        for seed in seeds:
            rel = specimen_dir(Path("."), seed) / "run.h5"
            h5[f"seed_{seed}"] = h5py.ExternalLink(str(rel), "/")
