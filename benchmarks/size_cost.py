"""Cost per particle-step at N = 20000 against N = 5000, paired within one process.

Usage: python benchmarks/size_cost.py [--rounds 6] [--steps 1000] [--threads 1]

Settles both pour-cylinder packings (stage A of pour_cylinder.md, on two threads), then runs
stage-B blocks of ``--steps`` steps on each in turn, round by round, on ``--threads``
threads, and prints the cost per particle-step of each block and their ratio. Alternating the
two systems a few seconds apart lets both see nearly the same machine (see
thread_scaling.py); the median ratio is the figure to quote (the target: at most 1.25).
"""

import argparse
import statistics
import time

import numba

import pcdem_cli.engine  # noqa: F401 (chooses the threading layer before any kernel runs)
from pcdem_cli.jit import threading_layer
from pcdem_cli.protocols import pour_benchmark as pb


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=6)
    parser.add_argument("--steps", type=int, default=1000, help="steps per timed block")
    parser.add_argument("--threads", type=int, default=1)
    args = parser.parse_args()
    numba.set_num_threads(min(2, numba.config.NUMBA_NUM_THREADS))
    small, big = pb.settled(pb.STANDARD), pb.settled(pb.BIG)
    numba.set_num_threads(args.threads)
    print(f"{args.steps} steps per block, {numba.get_num_threads()} thread(s), "
          f"layer {threading_layer()}")
    print(f"{'round':>5}{'us/particle-step N=5000':>25}{'N=20000':>10}{'ratio':>8}")
    ratios = []
    for r in range(args.rounds):
        cost = []
        for sim in (small, big):
            t0 = time.perf_counter()
            sim.run(args.steps)
            cost.append((time.perf_counter() - t0) / (args.steps * sim.particles.n) * 1e6)
        ratios.append(cost[1] / cost[0])
        print(f"{r + 1:>5}{cost[0]:>25.4f}{cost[1]:>10.4f}{ratios[-1]:>8.2f}", flush=True)
    print(f"median ratio {statistics.median(ratios):.2f} (range {min(ratios):.2f}-"
          f"{max(ratios):.2f})")


if __name__ == "__main__":
    main()
