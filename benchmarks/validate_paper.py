"""The cross-mix facts the paper publishes, checked on pcdem runs (§3.2, §6.2, Figs. 15-16).

Usage: python benchmarks/validate_paper.py [--out results/validation] [--seeds 1] [--reuse]

Runs (or, with --reuse, reads finished runs from) one folder per config below and prints a
Markdown table:

- glass P/A: G0.15 vs G0.22: "the first part of the curve is similar for all P/A ratios";
  the stress at strains 0.02-0.05 of the two mean curves;
- limestone grading: Ca0.29 (5-12 mm) vs Cb0.29 (9-20 mm): "the average pressure needed to
  compact the specimens from Cb0.29 is lower" in the final stretch (mean stress over the last
  20 % of the common strain range);
- K: G0.22 with the printed K = 1000 vs the re-calibrated 1e5 (specimen mass, porosity).
"""

import argparse
import json
import subprocess
import sys
from pathlib import Path

import numpy as np

from pcdem_cli.analysis.envelope import ensemble
from pcdem_cli.analysis.run_report import RunFolder
from pcdem_cli.analysis.validation import compare_final_stretch

CONFIGS = ("G015", "G022", "variants/G022_K1000", "Ca029", "Cb029")


def run(config: str, out: Path, seeds: int, reuse: bool) -> RunFolder | None:
    """The finished run folder, or None (with the run's message) if the run stopped."""
    folder = out / config.replace("/", "_")
    if not (reuse and (folder / "summary.json").is_file()):
        done = subprocess.run([sys.executable, "-m", "pcdem_cli", "run", f"configs/{config}.yaml",
                               "--out", str(folder), "--seeds", str(seeds), "--quiet"],
                              capture_output=True, text=True)
        if done.returncode != 0:
            print(f"{config}: {done.stderr.strip()}")
            return None
    return RunFolder(folder)


def mean_curve(run: RunFolder):
    return ensemble([c for c in run.curves if c.strain.size >= 2])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=Path("results/validation"))
    parser.add_argument("--seeds", type=int, default=1)
    parser.add_argument("--reuse", action="store_true")
    args = parser.parse_args()
    runs = {c: run(c, args.out, args.seeds, args.reuse) for c in CONFIGS}
    runs = {c: r for c, r in runs.items() if r is not None}
    summaries = {c: json.loads((args.out / c.replace("/", "_") / "summary.json").read_text())
                 for c in runs}
    print("| mix | particles | mass (kg) | initial porosity | final strain | stop | "
          "stress at 0.05 (MPa) | wall time (s) |")
    print("|---|---|---|---|---|---|---|---|")
    for c, s in summaries.items():
        at = s["stress_at_strain"]["0.05"]
        print(f"| {c} | {s['n_particles']:.0f} | {s['specimen_mass_kg']:.3f} | "
              f"{s['initial_porosity']:.3f} | {s['final_strain']:.3f} | {s['stop_reason']} | "
              f"{'-' if at is None else f'{at:.3f}'} | {s['wall_time_s']:.0f} |")
    g15, g22 = mean_curve(runs["G015"]), mean_curve(runs["G022"])
    grid = np.linspace(0.02, 0.05, 7)
    a = np.interp(grid, g15.strain, g15.mean_Pa) / 1e6
    b = np.interp(grid, g22.strain, g22.mean_Pa) / 1e6
    print(f"\nP/A (§6.2): stress at strains 0.02-0.05, G0.15 {np.round(a, 4).tolist()} MPa, "
          f"G0.22 {np.round(b, 4).tolist()} MPa")
    pair = compare_final_stretch(mean_curve(runs["Cb029"]), mean_curve(runs["Ca029"]))
    if pair is not None:
        cb, ca = pair
        print(f"grading (§3.2): final stretch mean stress Cb0.29 {cb / 1e6:.3f} MPa, "
              f"Ca0.29 {ca / 1e6:.3f} MPa; Cb lower: {cb < ca}")


if __name__ == "__main__":
    main()
