"""Two-thread speed-up of stage B of the pour-cylinder benchmark, paired within one process.

Usage: python benchmarks/thread_scaling.py [--big] [--keep N] [--steps 2000] [--rounds 6]
                                           [--threads 1 2]

Settles the packing (stage A of pour_cylinder.md, on the largest thread count), then runs
blocks of ``--steps`` stage-B steps on the same system, alternating the thread counts round
by round, and prints the time per step of each block and the speed-up round by round. On a
shared or virtual machine the speed of a core drifts by tens of per cent within minutes, so
two whole-process runs (``pcdem bench pour --threads 1`` then ``--threads 2``) compare two
different machines; blocks a few seconds apart, alternated, see nearly the same one. The
median of the per-round ratios is the figure to quote. ``--keep N`` keeps only the N lowest
particles of the settled packing (a small system, run with the engine's serial threshold
lifted: where two threads stop paying, ``engine.simulation.SERIAL_BELOW``).
"""

import argparse
import statistics
import time

import numba
import numpy as np

import pcdem_cli.engine  # noqa: F401 (chooses the threading layer before any kernel runs)
from pcdem_cli.engine import simulation
from pcdem_cli.jit import threading_layer
from pcdem_cli.protocols import pour_benchmark as pb


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--big", action="store_true", help="N = 20000 instead of 5000")
    parser.add_argument("--steps", type=int, default=2000, help="steps per timed block")
    parser.add_argument("--rounds", type=int, default=6)
    parser.add_argument("--threads", type=int, nargs=2, default=[1, 2], metavar=("A", "B"))
    parser.add_argument("--keep", type=int, default=None,
                        help="keep only the N lowest particles of the settled packing")
    args = parser.parse_args()
    numba.set_num_threads(max(args.threads))
    sim = pb.settled(pb.BIG if args.big else pb.STANDARD)
    if args.keep is not None:
        z = sim.particles.position[:, 2]
        sim.remove(z > np.sort(z)[min(args.keep, z.size) - 1])
        simulation.SERIAL_BELOW = 0  # measure both thread counts on the small system
    per_step = {t: [] for t in args.threads}
    print(f"N = {sim.particles.n}, {args.steps} steps per block, layer {threading_layer()}")
    print(f"{'round':>5}" + "".join(f"{f'us/step ({t} thr)':>18}" for t in args.threads)
          + f"{'speed-up':>10}")
    for r in range(args.rounds):
        for t in args.threads:
            numba.set_num_threads(t)
            t0 = time.perf_counter()
            sim.run(args.steps)
            per_step[t].append((time.perf_counter() - t0) / args.steps)
        a, b = (per_step[t][-1] for t in args.threads)
        print(f"{r + 1:>5}{a * 1e6:>18.0f}{b * 1e6:>18.0f}{a / b:>10.2f}", flush=True)
    a, b = (per_step[t] for t in args.threads)
    ratios = [x / y for x, y in zip(a, b, strict=True)]
    n = sim.particles.n
    print(f"median speed-up {statistics.median(ratios):.2f} (range {min(ratios):.2f}-"
          f"{max(ratios):.2f}); particle-steps/s {n / statistics.median(a):.3e} on "
          f"{args.threads[0]}, {n / statistics.median(b):.3e} on {args.threads[1]}")


if __name__ == "__main__":
    main()
