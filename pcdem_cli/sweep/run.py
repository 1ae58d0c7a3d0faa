"""``pcdem sweep``: load and check the sweep, run what is missing, write tables and figures.

The output folder holds ``sweep.yaml`` (the sweep file as given), ``sweep.json`` (variants and
provenance), ``variants/<hash>/`` (one run folder per variant, as ``pcdem run`` writes it, with
its resolved ``config.yaml``), the tables (``results``) and the figures (``plots``).
"""

import hashlib
import shutil
import time
from dataclasses import dataclass, field
from pathlib import Path

import yaml

from ..analysis.run_report import write_report
from ..config.loader import load_model
from ..interrupt import Interrupted, interrupted
from ..io.json_files import read_json, write_json
from ..progress import Progress, format_seconds
from ..protocols.specimen.cost import estimate
from ..protocols.specimen.ensemble import link_specimens
from ..provenance import versions
from .execute import (
    CONFIG_FILE,
    DONE,
    FAILED,
    Task,
    require_dask,
    run_tasks,
    specimen_status,
)
from .metrics import needs_pores, pores_extras
from .plots import plot_sweep
from .results import seed_rows, variant_rows, write_tables
from .spec import SweepSpec
from .variants import Variant, build_variants, describe_point

VARIANTS = "variants"


def load_sweep(spec_path: Path) -> tuple[SweepSpec, list[Variant]]:
    """The sweep file and every variant, all validated (ConfigError otherwise)."""
    spec = load_model(spec_path, SweepSpec)
    return spec, build_variants(spec, spec_path)


def dry_run_rows(spec: SweepSpec, variants: list[Variant]) -> list[dict]:
    rows = []
    for v in variants:
        cost = estimate(v.config)
        rows.append({"point": v.index, "variant": v.name, "values": describe_point(v.point),
                     "particles_poured": cost.n_poured, "dt_compaction_s": cost.dt_compaction_s,
                     "steps": cost.steps, "estimated_s": cost.wall_s * spec.seeds})
    return rows


@dataclass
class SweepOutcome:
    variants: int
    specimens: int
    skipped: int  # finished before this invocation
    ran: int
    failed: int  # failed in this invocation
    wall_s: float
    written: list[str] = field(default_factory=list)


def run_sweep(spec_path: Path, out_dir: Path, workers: int, dask: str | None = None,
              quiet: bool = False, pool=None) -> SweepOutcome:
    """``pool``: an already open ``execute.Pool`` (tests); otherwise one is opened."""
    started = time.perf_counter()
    if dask is not None and pool is None:
        require_dask()  # before any folder is made
    spec, variants = load_sweep(spec_path)
    # absolute: a worker of a remote Dask cluster need not share this process's directory
    vdir = (out_dir / VARIANTS).resolve()
    _prepare_folders(spec_path, spec, variants, out_dir)
    tasks = [Task(vdir / v.name, v.config.model_dump(mode="json"), s,
                  pores=needs_pores(spec.metrics), pores_extras=pores_extras(spec.metrics),
                  config_label=(vdir / v.name / CONFIG_FILE).relative_to(vdir.parent).as_posix())
             for v in variants for s in v.seeds(spec.seeds)
             if specimen_status(vdir / v.name, s) != DONE]
    total = len(variants) * spec.seeds
    title = spec.name or spec_path.stem
    status = {}
    if tasks:
        progress = None if quiet else TaskProgress("sweep", total, total - len(tasks))
        try:
            status = run_tasks(tasks, workers, dask, progress, pool)
        except KeyboardInterrupt as err:
            rows = seed_rows(spec, variants, vdir, compute_pores=False)
            write_tables(out_dir, spec, rows, title)
            raise SweepInterrupted(sum(r["status"] == DONE for r in rows), total,
                                   interrupted(err)) from None
        finally:
            if progress is not None:
                progress.done()
    written = finish(out_dir, spec, variants, title)
    return SweepOutcome(len(variants), total, total - len(tasks), len(tasks),
                        sum(s == FAILED for s in status.values()),
                        time.perf_counter() - started, written)


class SweepInterrupted(Exception):
    """The sweep was stopped by a signal; its tables list what was finished."""

    def __init__(self, done: int, total: int, signal: Interrupted | None = None):
        self.done, self.total = done, total
        self.signal = signal or Interrupted()
        super().__init__(f"interrupted by {self.signal.name}: {done} of {total} specimens "
                         "finished (sweep.csv lists them); run the same command again to "
                         "continue")


def _prepare_folders(spec_path: Path, spec: SweepSpec, variants: list[Variant],
                     out_dir: Path) -> None:
    vdir = out_dir / VARIANTS
    vdir.mkdir(parents=True, exist_ok=True)
    if spec_path.resolve() != (out_dir / "sweep.yaml").resolve():
        shutil.copyfile(spec_path, out_dir / "sweep.yaml")
    listing = {"sweep": str(spec_path),
               "sweep_sha256": hashlib.sha256(spec_path.read_bytes()).hexdigest(),
               "name": spec.name, "mode": spec.mode,
               "seeds": spec.seeds, "metrics": spec.metrics, "versions": versions(),
               "variants": [{"point": v.index, "variant": v.name, "values": v.point,
                             "config_sha256": v.sha256} for v in variants]}
    write_json(out_dir / "sweep.json", listing)
    for v in variants:
        folder = vdir / v.name
        folder.mkdir(exist_ok=True)
        config = v.config.model_dump(mode="json")
        (folder / CONFIG_FILE).write_text(yaml.safe_dump(config, sort_keys=False),
                                          encoding="utf-8")
        write_json(folder / "variant.json",
                   {"point": v.index, "values": v.point, "config_sha256": v.sha256})


def finish(out_dir: Path, spec: SweepSpec, variants: list[Variant], title: str) -> list[str]:
    """Each variant's run report (once its finished seeds change), then the sweep's tables
    and figures."""
    vdir = out_dir / VARIANTS
    for v in variants:
        report_variant(vdir / v.name, v.seeds(spec.seeds))
    rows = seed_rows(spec, variants, vdir)
    written = write_tables(out_dir, spec, rows, title)
    return written + plot_sweep(out_dir, spec, variant_rows(spec, rows), vdir)


def report_variant(variant_dir: Path, seeds: list[int]) -> list[int]:
    """The run report of a variant folder over its finished ``seeds``, rewritten only when
    they changed since the last one; returns the finished seeds."""
    done = [s for s in seeds if specimen_status(variant_dir, s) == DONE]
    if done and _reported_seeds(variant_dir) != done:
        link_specimens(variant_dir, done)
        write_report(variant_dir)
    return done


def _reported_seeds(variant_dir: Path):
    path = variant_dir / "summary.json"
    if not path.is_file():
        return None
    return read_json(path).get("seeds")


class TaskProgress:
    """One line over the tasks of the work (``label``: sweep, paper): done / failed /
    running, ETA. ``costs`` ({task: estimated seconds}) weighs the fraction done, so a few
    long tasks among many short ones do not throw the ETA off (default: tasks count alike)."""

    def __init__(self, label: str, total: int, skipped: int, noun: str = "specimen(s)",
                 costs: dict | None = None):
        self.label, self.noun, self.costs = label, noun, costs
        self.total, self.skipped, self.slots = total, skipped, 1
        self.line = Progress(label, interval_s=1.0)

    def start(self, pool) -> None:
        self.slots = pool.slots
        self.line.stream.write(f"[{self.label}] {self.total - self.skipped} {self.noun} to "
                               f"run on {pool.description}; {self.skipped} already "
                               "finished\n")

    def __call__(self, status: dict, n_tasks: int) -> None:
        finished = len(status)
        failed = sum(s == FAILED for s in status.values())
        running = min(self.slots, n_tasks - finished)
        fraction = finished / n_tasks
        if self.costs:
            fraction = sum(self.costs[t] for t in status) / sum(self.costs.values())
        self.line.update(fraction, done=f"{self.skipped + finished}/{self.total}",
                         failed=failed, running=running)

    def done(self) -> None:
        self.line.done()


def human_outcome(outcome: SweepOutcome, out_dir: Path) -> str:
    failed = f", {outcome.failed} failed (see sweep.md)" if outcome.failed else ""
    return (f"{outcome.variants} variant(s), {outcome.specimens} specimen(s): "
            f"{outcome.skipped} already finished, {outcome.ran} run{failed}; "
            f"{format_seconds(outcome.wall_s)}\nwrote {out_dir}/"
            + ", ".join(outcome.written))

