"""The cold compile with and without the split over two processes (``engine/warmup.py``).

Usage: python benchmarks/cold_compile.py [--pairs 3] [--config configs/G022.yaml]

Each pair runs a cold ``pcdem bench pour --json`` (an empty Numba cache of its own) with
``PCDEM_COMPILE_SPLIT=1`` and with ``=0``, in that order or the other, alternated from pair to
pair so that a drifting machine hits both alike. Prints each run's ``compile_s`` (build and
first step) and whole-process wall time, the medians and their ratio, and whether the pour's
figures agree to the last digit. With ``--config`` it also times a cold one-specimen
``pcdem run`` of that config per pair and checks that both give the same ``summary.json``
figures.
"""

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

FIGURES = ("packing_fraction_slab", "coordination_number", "kinetic_energy_J", "top_z_m")


def _cold(cmd: list[str], split: str) -> tuple[float, str]:
    with tempfile.TemporaryDirectory() as cache:
        env = {**os.environ, "NUMBA_CACHE_DIR": cache, "PCDEM_COMPILE_SPLIT": split}
        start = time.perf_counter()
        out = subprocess.run(cmd, env=env, check=True, capture_output=True, text=True)
        return time.perf_counter() - start, out.stdout


def bench_pour(split: str) -> dict:
    wall, stdout = _cold([sys.executable, "-m", "pcdem_cli", "bench", "pour", "--json"], split)
    result = json.loads(stdout.strip().splitlines()[-1])
    return {"wall_s": wall, "compile_s": result["compile_s"],
            "figures": [result[k] for k in FIGURES]}


def specimen(config: str, split: str) -> dict:
    with tempfile.TemporaryDirectory() as out:
        wall, _ = _cold([sys.executable, "-m", "pcdem_cli", "run", config, "--seeds", "1",
                         "--out", out, "--quiet", "--no-pores"], split)
        summary = json.loads(next(Path(out).rglob("summary.json")).read_text())
    keys = ("specimen_mass_kg", "initial_porosity", "final_porosity", "max_stress_MPa")
    return {"wall_s": wall, "figures": [summary[k] for k in keys]}


def _report(name: str, runs: dict, key: str) -> None:
    split, alone = (statistics.median(r[key] for r in runs[s]) for s in ("1", "0"))
    print(f"{name} {key}: split {[round(r[key], 1) for r in runs['1']]}, alone "
          f"{[round(r[key], 1) for r in runs['0']]}; medians {split:.1f} / {alone:.1f} s "
          f"(x{split / alone:.2f})")
    same = all(r["figures"] == runs["1"][0]["figures"] for s in runs for r in runs[s])
    print(f"{name}: figures identical in every run: {same}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--pairs", type=int, default=3)
    parser.add_argument("--config", default=None)
    args = parser.parse_args()
    pour = {"1": [], "0": []}
    runs = {"1": [], "0": []}
    for k in range(args.pairs):
        for split in ("1", "0") if k % 2 == 0 else ("0", "1"):
            pour[split].append(bench_pour(split))
            print(f"pair {k + 1}, split={split}: bench pour {pour[split][-1]['compile_s']:.1f} s",
                  flush=True)
            if args.config:
                runs[split].append(specimen(args.config, split))
                print(f"pair {k + 1}, split={split}: {args.config} "
                      f"{runs[split][-1]['wall_s']:.1f} s", flush=True)
    _report("bench pour", pour, "compile_s")
    _report("bench pour", pour, "wall_s")
    if args.config:
        _report(args.config, runs, "wall_s")


if __name__ == "__main__":
    main()
