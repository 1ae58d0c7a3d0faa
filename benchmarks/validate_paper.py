"""The cross-mix facts the paper publishes, checked on pcdem runs (§3.2, §6.2, Figs. 15-16).

Usage: python benchmarks/validate_paper.py [--out results/validation] [--seeds N] [--reuse]

Runs (or, with --reuse, reads finished runs from) one folder per config below and prints a
Markdown table: per mix the specimens, mass, initial porosity, settlement at rest, plate travel
to the pre-load, final porosity (as a lab measures it, and with the overlaps discounted) beside
the mix's design void content, the stop and the stress at strain 0.05 (mean ± s.d. over the
specimens where there are several); then the cross-mix facts:

- glass P/A: G0.15 vs G0.22: "the first part of the curve is similar for all P/A ratios";
  the stress at strains 0.02-0.05 of the two mean curves;
- limestone grading: Ca0.29 (5-12 mm) vs Cb0.29 (9-20 mm): "the average pressure needed to
  compact the specimens from Cb0.29 is lower" in the final stretch (mean stress over the last
  20 % of the common strain range);
- P/A (§6.2): the rise comes later for a higher P/A (the strain where each glass mix's mean
  curve reaches 0.5 MPa).

``--seeds`` defaults to each config's ``protocol.specimens`` (the paper's 5 glass, 3 limestone).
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
from pcdem_cli.config import load_config
from pcdem_cli.mix.population import build_population

CONFIGS = ("G015", "G017", "G020", "G022", "Ca029", "Cb029")


def run(config: str, out: Path, seeds: int, reuse: bool) -> RunFolder | None:
    """The finished run folder, or None (with the run's message) if the run stopped."""
    folder = out / config.replace("/", "_")
    if not (reuse and (folder / "summary.json").is_file()):
        seeds_arg = [] if seeds is None else ["--seeds", str(seeds)]
        done = subprocess.run([sys.executable, "-m", "pcdem_cli", "run", f"configs/{config}.yaml",
                               "--out", str(folder), *seeds_arg, "--quiet"],
                              capture_output=True, text=True)
        if done.returncode != 0:
            print(f"{config}: {done.stderr.strip()}")
            return None
    return RunFolder(folder)


def _ms(specimens: list[dict], key: str, spec: str) -> str:
    """Mean ± s.d. of a key over the specimens that have it."""
    v = np.array([x[key] for x in specimens if x.get(key) is not None], dtype=float)
    if v.size == 0:
        return "-"
    if v.size == 1:
        return format(v[0], spec)
    return f"{format(v.mean(), spec)} ± {format(v.std(ddof=1), spec)}"


def _strain_at(ens, stress_Pa: float) -> float | None:
    """First strain at which the mean curve reaches ``stress_Pa`` (linear between points)."""
    ok = ~np.isnan(ens.mean_Pa)
    strain, stress = ens.strain[ok], ens.mean_Pa[ok]
    above = np.flatnonzero(stress >= stress_Pa)
    if above.size == 0:
        return None
    k = int(above[0])
    if k == 0:
        return float(strain[0])
    return float(np.interp(stress_Pa, stress[k - 1:k + 1], strain[k - 1:k + 1]))


def design_voids(config: str) -> float:
    """1 − aggregate − paste volume per m³ of the mix's mass balance (Table 1)."""
    pop = build_population(load_config(Path("configs") / f"{config}.yaml"))
    return 1.0 - pop.aggregate_volume_per_m3 - pop.paste_volume_per_m3


def mean_curve(run: RunFolder):
    return ensemble([c for c in run.curves if c.strain.size >= 2])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=Path("results/validation"))
    parser.add_argument("--seeds", type=int, default=None)
    parser.add_argument("--reuse", action="store_true")
    args = parser.parse_args()
    runs = {c: run(c, args.out, args.seeds, args.reuse) for c in CONFIGS}
    runs = {c: r for c, r in runs.items() if r is not None}
    summaries = {c: json.loads((args.out / c.replace("/", "_") / "summary.json").read_text())
                 for c in runs}
    print("| mix | specimens | mass (kg) | initial porosity | settlement at rest (mm) | "
          "plate travel to the pre-load (mm) | final porosity | discounted | design void "
          "content | stop | stress at 0.05 (MPa) | wall time per specimen (s) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for c, s in summaries.items():
        per = [x for x in s["specimens"]]
        at = s["stress_at_strain"]["0.05"]
        print(f"| {c} | {len(per)} | {_ms(per, 'specimen_mass_kg', '.3f')} | "
              f"{_ms(per, 'initial_porosity', '.3f')} | "
              f"{_ms(per, 'settlement_at_rest_mm', '.2f')} | "
              f"{_ms(per, 'plate_travel_to_preload_mm', '.1f')} | "
              f"{_ms(per, 'final_porosity', '.3f')} | "
              f"{_ms(per, 'final_porosity_discounted', '.3f')} | {design_voids(c):.3f} | "
              f"{s['stop_reason']} | {'-' if at is None else f'{at:.3f}'} | "
              f"{s['wall_time_s'] / len(per):.0f} |")
    rises = {c: _strain_at(mean_curve(runs[c]), 0.5e6) for c in runs if c.startswith("G")}
    print("\nrise (§6.2, later for a higher P/A): strain at 0.5 MPa of the mean curve, "
          + ", ".join(f"{c} {'-' if v is None else f'{v:.3f}'}" for c, v in rises.items()))
    if "G015" not in runs or "G022" not in runs:
        return
    g15, g22 = mean_curve(runs["G015"]), mean_curve(runs["G022"])
    grid = np.linspace(0.02, 0.05, 7)
    a = np.interp(grid, g15.strain, g15.mean_Pa) / 1e6
    b = np.interp(grid, g22.strain, g22.mean_Pa) / 1e6
    print(f"\nP/A (§6.2): stress at strains 0.02-0.05, G0.15 {np.round(a, 4).tolist()} MPa, "
          f"G0.22 {np.round(b, 4).tolist()} MPa")
    if "Ca029" not in runs or "Cb029" not in runs:
        return
    pair = compare_final_stretch(mean_curve(runs["Cb029"]), mean_curve(runs["Ca029"]))
    if pair is not None:
        cb, ca = pair
        print(f"grading (§3.2): final stretch mean stress Cb0.29 {cb / 1e6:.3f} MPa, "
              f"Ca0.29 {ca / 1e6:.3f} MPa; Cb lower: {cb < ca}")


if __name__ == "__main__":
    main()
