"""Two-thread speed-up of a bare parallel loop under each of Numba's threading layers.

Usage: python benchmarks/threading_layers.py [--layers omp tbb workqueue] [--rounds 40]

A ``prange`` loop over 5000 items of pure arithmetic (m square roots each, m = 4, 40, 400:
about 45 us, 450 us and 4.5 ms of work on one thread), timed on 1 and 2 threads in
alternated rounds of 20 calls; prints the median time and the median per-round speed-up.
A DEM step is two such loops of a few hundred microseconds, so the cost of waking the pool
decides the engine's two-thread gain (docs/engine.md, "Threads"). Each layer runs in a process
of its own (the layer is chosen once per process); a layer that is not installed says so.
"""

import argparse
import os
import subprocess
import sys

SIZES = (4, 40, 400)


def _measure(rounds: int) -> None:
    import time

    import numba
    import numpy as np
    from numba import njit, prange

    @njit(parallel=True, error_model="numpy")
    def work(out, m):
        for i in prange(out.shape[0]):
            s = 0.0
            for k in range(m):
                s += np.sqrt(i + k + 1.0)
            out[i] = s

    out = np.zeros(5000)
    for m in SIZES:
        times = {1: [], 2: []}
        for t in (1, 2):
            numba.set_num_threads(t)
            work(out, m)
        for _ in range(rounds):
            for t in (1, 2):
                numba.set_num_threads(t)
                t0 = time.perf_counter()
                for _ in range(20):
                    work(out, m)
                times[t].append((time.perf_counter() - t0) / 20)
        one, two = np.array(times[1]), np.array(times[2])
        print(f"{numba.threading_layer():<10}{np.median(one) * 1e6:>12.0f}"
              f"{np.median(two) * 1e6:>12.0f}{np.median(one / two):>10.2f}", flush=True)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--layers", nargs="+", default=["omp", "tbb", "workqueue"])
    parser.add_argument("--rounds", type=int, default=40)
    parser.add_argument("--child", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.child:
        _measure(args.rounds)
        return
    print(f"{'layer':<10}{'1 thread us':>12}{'2 threads us':>12}{'speed-up':>10}")
    for layer in args.layers:
        env = {**os.environ, "NUMBA_THREADING_LAYER": layer, "NUMBA_NUM_THREADS": "2"}
        done = subprocess.run([sys.executable, __file__, "--child", "--rounds",
                               str(args.rounds)], env=env, capture_output=True, text=True)
        if done.returncode != 0:
            print(f"{layer:<10} not available ({done.stderr.strip().splitlines()[-1]})")
            continue
        print(done.stdout, end="")


if __name__ == "__main__":
    main()
