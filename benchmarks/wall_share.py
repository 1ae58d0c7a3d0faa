"""How much of what the press measures the mould's wall carries, specimen by specimen.

    PYTHONPATH=. python benchmarks/wall_share.py RUN_DIR [RUN_DIR ...]

Each RUN_DIR is a `pcdem run` output folder. The compaction records the plate's load, the
base's load and the mould wall's vertical drag (protocols/specimen/compaction.py); at rest the
plate's load and the bed's weight are carried by the base and the wall. The wall's share,
drag / (load + weight), is read at strains 0.05 and 0.10 and at the stop: a share that differs
between two mixes is a difference the press measures that is not the bed's own resistance.
The residual (load + weight − base − drag) / (load + weight) says how close to rest the
samples are. Prints a Markdown table, one row per run (mean ± standard error over its
specimens).
"""

import json
import math
import sys
from pathlib import Path

import numpy as np

from pcdem_cli.io.run_file import read_series
from pcdem_cli.protocols.specimen.observe import GRAVITY

STRAINS = (0.05, 0.10)


def specimen_shares(folder: Path, mass_kg: float) -> list[float] | None:
    """Wall share at STRAINS and at the stop, and the largest residual after the pre-load."""
    series = read_series(folder / "run.h5", "compaction")
    if "wall_drag_N" not in series:
        return None  # a run from before the wall was recorded
    strain, load = series["strain"], series["load_N"]
    base, drag = series["base_load_N"], series["wall_drag_N"]
    pressed = load + mass_kg * GRAVITY
    after = strain > 0.0
    share = drag / pressed
    values = [float(np.interp(s, strain[after], share[after])) if strain[-1] >= s else math.nan
              for s in STRAINS]
    residual = np.abs(pressed - base - drag)[after] / pressed[after]
    return [*values, float(share[-1]), float(np.median(residual))]


def mean_se(values: list[float]) -> str:
    v = np.array([x for x in values if not math.isnan(x)])
    if v.size == 0:
        return "–"
    se = v.std(ddof=1) / math.sqrt(v.size) if v.size > 1 else 0.0
    return f"{v.mean():.3f} ± {se:.3f}" + (f" (n={v.size})" if v.size < len(values) else "")


def row(run: Path) -> str:
    summary = json.loads((run / "summary.json").read_text())
    rows = []
    for spec in summary["specimens"]:
        folder = run / "specimens" / f"seed_{spec['seeds'][0]}"
        shares = specimen_shares(folder, spec["specimen_mass_kg"])
        if shares is not None:
            rows.append(shares)
    if not rows:
        return f"| {run.name} | {summary['mix']} | 0 | – | – | – | – |"
    cols = list(zip(*rows, strict=True))
    return (f"| {run.name} | {summary['mix']} | {len(rows)} | "
            + " | ".join(mean_se(list(c)) for c in cols) + " |")


def main(runs: list[str]) -> None:
    print("| run | mix | specimens | wall share at 0.05 | at 0.10 | at the stop "
          "| median residual |")
    print("|---|---|---|---|---|---|---|")
    for run in runs:
        print(row(Path(run)))


if __name__ == "__main__":
    main(sys.argv[1:])
