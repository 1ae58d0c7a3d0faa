"""Wall time of `pcdem run` on the paper's mixes, stage by stage (the issue's budget check).

Usage: python benchmarks/run_budget.py [--configs configs/G022.yaml configs/Ca029.yaml]
                                       [--out results/budget] [--threads T]

Runs one specimen of each config in a fresh process (warm Numba cache: a first call compiles),
and prints the whole-process wall time beside the stage times and step counts that the run
recorded in its summary.json. Budget on a 2-core machine: glass ≤ 3 min, Ca029 ≤ 10 min.
"""

import argparse
import json
import subprocess
import sys
import time
from pathlib import Path


def run_one(config: Path, out: Path, threads: int | None) -> dict:
    cmd = [sys.executable, "-m", "pcdem_cli", "run", str(config), "--out", str(out), "--seeds",
           "1", "--quiet"]
    if threads:
        cmd += ["--threads", str(threads)]
    start = time.perf_counter()
    subprocess.run(cmd, check=True, capture_output=True, text=True)
    wall = time.perf_counter() - start
    summary = json.loads((out / "summary.json").read_text())
    spec = json.loads((out / "specimens" / f"seed_{summary['seeds'][0]}" / "summary.json")
                      .read_text())
    return {"config": str(config), "wall_s": wall, "summary": summary, "stages": spec["stages"]}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--configs", nargs="+", type=Path,
                        default=[Path("configs/G022.yaml"), Path("configs/Ca029.yaml")])
    parser.add_argument("--out", type=Path, default=Path("results/budget"))
    parser.add_argument("--threads", type=int, default=None)
    args = parser.parse_args()
    print("| config | particles poured → specimen | deposition (sim s, steps) | strike-off | "
          "compaction (sim s, steps, stop) | wall time (s) |")
    print("|---|---|---|---|---|---|")
    for config in args.configs:
        r = run_one(config, args.out / config.stem, args.threads)
        st = r["stages"]
        dep, so, comp = st["deposition"], st["strike_off"], st["compaction"]
        print(f"| {config.stem} | {so['n_particles'] + so['removed']} → {so['n_particles']} | "
              f"{dep['time_s']:.2f}, {dep['steps']} | {so['time_s']:.2f}, {so['steps']} | "
              f"{comp['time_s']:.1f}, {comp['steps']}, {comp['stop_reason']} | "
              f"{r['wall_s']:.0f} |", flush=True)


if __name__ == "__main__":
    main()
