"""Cost per step over a long run: it must not grow with the length of the contact history.

Usage: python benchmarks/history_cost.py [--blocks 10] [--steps 4000] [--threads 1]

The settled pour-cylinder packing (stage A of pour_cylinder.md) is shaken: the floor moves up
and down at 0.1 m/s, reversing every 250 steps (a 0.25 mm stroke, about 35 times the static
overlap mg/k), so contacts keep breaking and forming and the bed slowly rearranges. The run goes on in blocks
of ``--steps`` steps; for each block the script prints the time per step (only the engine's
``run`` is timed), the contacts formed so far (live contacts sampled every 250 steps and
counted by particle ids when first seen: a lower bound), the live contacts, the rows of the
contact-history table and the rebuilds. A per-step cost that depended on the history would
grow with the contacts formed; pcdem's table has one row per listed pair and is rebuilt, not
appended to, so it should stay flat within the machine's noise.
"""

import argparse
import time

import numba
import numpy as np

import pcdem_cli.engine  # noqa: F401 (chooses the threading layer before any kernel runs)
from pcdem_cli.engine.walls import VELOCITY
from pcdem_cli.protocols import pour_benchmark as pb

FLOOR = 0  # wall slot of the floor in pour_benchmark.build
FLOOR_SPEED = 0.1  # m/s
HALF_PERIOD = 250  # steps between reversals


def _live_contact_keys(sim) -> np.ndarray:
    owner, partner = sim.contact_pairs()
    ids = sim.particles.ids
    return ids[owner].astype(np.int64) * sim.particles.n + ids[partner]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--blocks", type=int, default=10)
    parser.add_argument("--steps", type=int, default=4000, help="steps per block")
    parser.add_argument("--threads", type=int, default=1)
    args = parser.parse_args()
    numba.set_num_threads(args.threads)
    sim = pb.build(pb.STANDARD)
    sim.run(pb.STEPS_A)
    seen = set(_live_contact_keys(sim).tolist())
    first = len(seen)
    print(f"N = {sim.particles.n}, threads {numba.get_num_threads()}, {len(seen)} contacts "
          f"after settling; floor shaken at {FLOOR_SPEED} m/s, reversing every "
          f"{HALF_PERIOD} steps")
    print(f"{'block':>5}{'steps':>9}{'us/step':>9}{'contacts formed':>17}{'live':>7}"
          f"{'history rows':>14}{'rebuilds':>10}")
    direction = 1.0
    costs = []
    for block in range(args.blocks):
        seconds = 0.0
        for _ in range(args.steps // HALF_PERIOD):
            sim.walls[FLOOR, VELOCITY + 2] = direction * FLOOR_SPEED
            direction = -direction
            t0 = time.perf_counter()
            sim.run(HALF_PERIOD)
            seconds += time.perf_counter() - t0
            seen.update(_live_contact_keys(sim).tolist())
        costs.append(seconds / args.steps * 1e6)
        print(f"{block + 1:>5}{sim.step_count - pb.STEPS_A:>9}{costs[-1]:>9.0f}"
              f"{len(seen) - first:>17}{int((sim.history[:, 0] != 0).sum()):>7}"
              f"{sim.history.shape[0]:>14}{sim.rebuilds:>10}", flush=True)
    half = len(costs) // 2
    print(f"mean cost per step, first half of the blocks {np.mean(costs[:half]):.0f} us, "
          f"second half {np.mean(costs[half:]):.0f} us "
          f"(ratio {np.mean(costs[half:]) / np.mean(costs[:half]):.2f})")


if __name__ == "__main__":
    main()
