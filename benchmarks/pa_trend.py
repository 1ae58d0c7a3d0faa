"""§6.2's two statements on several glass runs, as `pcdem paper` reads them: the stress of the
mean curve at strain 0.05 (similar for all P/A: within a factor 1.5) and the strain at which
the mean curve reaches 0.5 MPa (later for a higher P/A).

    python benchmarks/pa_trend.py RUN_DIR [RUN_DIR ...]    (in P/A order)

Each RUN_DIR is a `pcdem run` output folder (its curves.csv: the mean curve in `mean_MPa`, one
column per seed). The thresholds are the paper section's (`paper.sections.glass`), so this
is the same reading on runs of another model, e.g. the per-area paste's variants. Prints a
Markdown table and the two verdicts.
"""

import csv
import sys
from pathlib import Path

import numpy as np

from pcdem_cli.measure.press_curve import StressStrain, strain_at_stress, stress_at_strain
from pcdem_cli.paper.sections.glass import FIRST_STRETCH_STRAIN, RISE_MPA, SIMILAR_FACTOR
from pcdem_cli.units import MPA


def mean_curve(run: Path) -> tuple[StressStrain, int]:
    """The mean curve of a run folder (stress in Pa, as the paper reads it) and its specimens."""
    with open(run / "curves.csv", newline="") as f:
        rows = [r for r in csv.DictReader(f) if r["mean_MPa"]]
    strain = np.array([float(r["strain"]) for r in rows])
    stress = np.array([float(r["mean_MPa"]) for r in rows]) * MPA
    return StressStrain(strain, stress, "mean"), int(rows[0]["specimens"])


def main(runs: list[Path]) -> None:
    print(f"| run | specimens | stress at strain {FIRST_STRETCH_STRAIN:g} (MPa) | "
          f"strain at {RISE_MPA:g} MPa |")
    print("|---|---|---|---|")
    first, rises = [], []
    for run in runs:
        curve, n = mean_curve(run)
        first.append(stress_at_strain(curve, FIRST_STRETCH_STRAIN) / MPA)
        rises.append(strain_at_stress(curve, RISE_MPA * MPA))
        shown = "not reached" if rises[-1] is None else f"{rises[-1]:.3f}"
        print(f"| {run} | {n} | {first[-1]:.3f} | {shown} |")
    spread = max(first) / min(first)
    ordered = [float("inf") if r is None else r for r in rises]
    later = all(b >= a for a, b in zip(ordered[:-1], ordered[1:], strict=True))
    print(f"\nfirst stretch: a factor {spread:.2f} apart (similar: ≤ {SIMILAR_FACTOR:g}) -> "
          f"{'holds' if spread <= SIMILAR_FACTOR else 'differs'}")
    print(f"the rise later for a higher P/A -> {'holds' if later else 'differs'}")


if __name__ == "__main__":
    main([Path(a) for a in sys.argv[1:]])
