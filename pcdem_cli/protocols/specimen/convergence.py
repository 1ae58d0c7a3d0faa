"""Does the curve depend on the numerics? Rerun the compaction with half the step and with half
the inertia scaling, from the same struck-off specimen, and compare.

The deposition is chaotic: a different step gives a different packing, whose curve differs by
the specimen-to-specimen scatter, not by a numerical error. So the specimen is deposited and
struck off once, copied, and only the compaction, the stage the quasi-static argument is about,
is repeated: default numerics, half the time step, half the inertia scaling (its time step
shrinks by sqrt(2) with it). Reported: the relative change of the stress at strains 0.05, 0.10
and 0.15; the default numerics pass when every change is below ``TOLERANCE``.
"""

import copy
import dataclasses
import json
import math
from pathlib import Path

import numpy as np

from ...analysis.press_curve import stress_at_strain
from ...analysis.tables import markdown, write_csv
from ...progress import Progress
from . import compaction, deposition, strike_off
from .run import STRAINS, prepare, press_test, simulated_curve
from .stage import RunContext

TOLERANCE = 0.05


class MemoryRecord:
    """Stands in for the run file: keeps the series in memory, drops snapshots."""

    def __init__(self):
        self.series: dict[str, dict[str, list]] = {}

    def append(self, stage: str, sample: dict) -> None:
        for k, v in sample.items():
            self.series.setdefault(stage, {}).setdefault(k, []).append(v)

    def snapshot(self, *args) -> None:
        pass

    def arrays(self, stage: str) -> dict[str, np.ndarray]:
        return {k: np.asarray(v) for k, v in self.series[stage].items()}


def variants(numerics):
    c = numerics.compaction
    half_dt = dataclasses.replace(c, dt_s=0.5 * c.dt_s)
    half_f = dataclasses.replace(c, mass_scaling=0.5 * c.mass_scaling,
                                 dt_s=c.dt_s / math.sqrt(2.0))
    return {"default": numerics,
            "half time step": dataclasses.replace(numerics, compaction=half_dt),
            "half inertia scaling": dataclasses.replace(numerics, compaction=half_f)}


def check_convergence(cfg, out_dir: Path, config_path: str, quiet: bool = False) -> dict:
    progress = None if quiet else (lambda stage: Progress(f"convergence {stage}"))
    seed = cfg.numerics.seed
    pop, numerics, _, sim = prepare(cfg, seed)
    ctx = RunContext(sim, cfg, numerics, MemoryRecord(), progress)
    deposition.run(ctx)
    strike_off.run(ctx)
    test = press_test(cfg)
    rows, curves = [], {}
    for name, var in variants(numerics).items():
        record = MemoryRecord()
        run_ctx = RunContext(copy.deepcopy(sim), cfg, var, record, progress)
        compaction.run(run_ctx, pop)
        curves[name] = simulated_curve(record.arrays(compaction.NAME), test)
        row = {"variant": name, "dt_s": var.compaction.dt_s,
               "mass_scaling": var.compaction.mass_scaling}
        for e in STRAINS:
            value = stress_at_strain(curves[name], e)
            row[f"stress_{e:.2f}_MPa"] = None if value is None else value * 1e-6
        rows.append(row)
    result = _changes(rows)
    out_dir.mkdir(parents=True, exist_ok=True)
    write_csv(out_dir / "convergence.csv", rows)
    (out_dir / "convergence.md").write_text(
        f"# Convergence of the compaction numerics ({cfg.name}, seed {seed})\n\n"
        + markdown(rows) + "\n" + f"Largest relative change of the stress at strains "
        f"{', '.join(f'{e:.2f}' for e in STRAINS)}: {result['largest_change']}; tolerance "
        f"{TOLERANCE:g}; passed: {result['passed']}.\n")
    (out_dir / "convergence.json").write_text(json.dumps({"rows": rows, **result}, indent=2))
    _plot(curves, out_dir / "convergence.png", cfg.name)
    return result


def _changes(rows: list[dict]) -> dict:
    base = rows[0]
    changes = []
    for row in rows[1:]:
        for e in STRAINS:
            key = f"stress_{e:.2f}_MPa"
            if base[key] is not None and row[key] is not None and base[key] > 0.0:
                changes.append(abs(row[key] - base[key]) / base[key])
    largest = max(changes) if changes else None
    return {"largest_change": largest, "tolerance": TOLERANCE,
            "passed": None if largest is None else largest < TOLERANCE}


def _plot(curves: dict, path: Path, name: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.0, 4.2), constrained_layout=True)
    for label, c in curves.items():
        ax.plot(c.strain, c.stress_Pa * 1e-6, label=label)
    ax.set_xlabel("strain")
    ax.set_ylabel("stress (MPa)")
    ax.set_title(f"{name}: compaction numerics")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    fig.savefig(path, dpi=150)
    plt.close(fig)
