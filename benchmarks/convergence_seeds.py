"""The convergence check over several specimens: does the *mean* curve depend on the numerics?

Usage: python benchmarks/convergence_seeds.py CONFIG [--seeds 1 2 3 4 5 6] [--out DIR]
                                              [--reuse]

For each seed, runs `pcdem run CONFIG --check-convergence` with ``numerics.seed`` set (through a
small config that extends CONFIG), then averages, per variant (default, half time step, half
inertia scaling), the stress at strains 0.05 and 0.10 over the seeds that reached them, and
prints the per-seed table and the relative change of the means with the seed-to-seed scatter.
One specimen's curve is chaotic: any perturbation moves the steps of its rise, so the check that
can converge is the one on the ensemble.
"""

import argparse
import csv
import statistics
import subprocess
import sys
from pathlib import Path

STRAINS = ("0.05", "0.10")


def run_seed(config: Path, seed: int, out: Path, reuse: bool) -> list[dict]:
    folder = out / f"seed_{seed}"
    table = folder / "convergence.csv"
    if not (reuse and table.is_file()):
        folder.mkdir(parents=True, exist_ok=True)
        cfg = folder / "config.yaml"
        cfg.write_text(f"extends: {config.resolve()}\nnumerics:\n  seed: {seed}\n")
        subprocess.run([sys.executable, "-m", "pcdem_cli", "run", str(cfg), "--out",
                        str(folder), "--check-convergence", "--quiet"], check=True,
                       capture_output=True)
    with table.open() as fh:
        return list(csv.DictReader(fh))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("config", type=Path)
    parser.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3, 4, 5, 6])
    parser.add_argument("--out", type=Path, default=Path("results/convergence_seeds"))
    parser.add_argument("--reuse", action="store_true")
    args = parser.parse_args()
    values: dict[str, dict[str, list[float]]] = {}
    print("| seed | variant | " + " | ".join(f"stress at {e} (MPa)" for e in STRAINS) + " |")
    print("|---|---|" + "---|" * len(STRAINS))
    for seed in args.seeds:
        for row in run_seed(args.config, seed, args.out, args.reuse):
            cells = [row[f"stress_{e}_MPa"] for e in STRAINS]
            print(f"| {seed} | {row['variant']} | " + " | ".join(c or "-" for c in cells) + " |")
            for e, c in zip(STRAINS, cells, strict=True):
                if c:
                    values.setdefault(row["variant"], {}).setdefault(e, []).append(float(c))
    base = values["default"]
    print("\n| variant | " + " | ".join(f"mean at {e} (change, s.d. over seeds)" for e in STRAINS)
          + " |")
    print("|---|" + "---|" * len(STRAINS))
    for variant, by_strain in values.items():
        cells = []
        for e in STRAINS:
            v = by_strain.get(e, [])
            if len(v) < 2:
                cells.append("-")
                continue
            mean, sd = statistics.mean(v), statistics.stdev(v)
            change = (mean - statistics.mean(base[e])) / statistics.mean(base[e])
            cells.append(f"{mean:.4f} ({change:+.1%}, s.d. {sd:.4f}, n {len(v)})")
        print(f"| {variant} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
