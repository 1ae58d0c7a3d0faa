"""Cost per step over a long run: it must not grow with the length of the contact history.

Usage: python benchmarks/history_cost.py [--blocks 10] [--steps 4000] [--threads 1]

The settled pour-cylinder packing (stage A of pour_cylinder.md) is shaken: the floor moves up
and down at 0.1 m/s, reversing every 250 steps (a 0.25 mm stroke, about 35 times the static
overlap mg/k), so contacts keep breaking and forming and the bed slowly rearranges. The run
goes on in blocks of ``--steps`` steps; for each block the script prints the time per step
(only the engine's ``run`` is timed), the contacts formed so far (live contacts sampled every
250 steps and counted by particle ids when first seen: a lower bound), the live contacts, the
rows of the contact-history table and the rebuilds. A per-step cost that depended on the
history would grow with the contacts formed; pcdem's table has one row per listed pair and is
rebuilt, not appended to, so it should stay flat.

The speed of a shared or virtual machine drifts by tens of per cent over minutes, so after each
block the same first block is run again from a copy of the settled state (no history behind
it): the ratio of the two costs is the figure that must stay flat.
"""

import argparse
import copy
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


def _block(sim, steps, seen=None) -> float:
    """Run one block of the shaking schedule; the seconds spent in the engine."""
    seconds = 0.0
    direction = 1.0
    for _ in range(steps // HALF_PERIOD):
        sim.walls[FLOOR, VELOCITY + 2] = direction * FLOOR_SPEED
        direction = -direction
        t0 = time.perf_counter()
        sim.run(HALF_PERIOD)
        seconds += time.perf_counter() - t0
        if seen is not None:
            seen.update(_live_contact_keys(sim).tolist())
    return seconds


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--blocks", type=int, default=10)
    parser.add_argument("--steps", type=int, default=4000, help="steps per block")
    parser.add_argument("--threads", type=int, default=1)
    args = parser.parse_args()
    numba.set_num_threads(args.threads)
    sim = pb.settled(pb.STANDARD)
    settled = copy.deepcopy(sim)
    seen = set(_live_contact_keys(sim).tolist())
    first = len(seen)
    print(f"N = {sim.particles.n}, threads {numba.get_num_threads()}, {len(seen)} contacts "
          f"after settling; floor shaken at {FLOOR_SPEED} m/s, reversing every "
          f"{HALF_PERIOD} steps")
    print(f"{'block':>5}{'steps':>9}{'us/step':>9}{'fresh us/step':>15}{'ratio':>7}"
          f"{'contacts formed':>17}{'live':>7}{'history rows':>14}{'rebuilds':>10}")
    ratios = []
    for block in range(args.blocks):
        cost = _block(sim, args.steps, seen) / args.steps * 1e6
        fresh = _block(copy.deepcopy(settled), args.steps) / args.steps * 1e6
        ratios.append(cost / fresh)
        print(f"{block + 1:>5}{sim.step_count - pb.STEPS_A:>9}{cost:>9.0f}{fresh:>15.0f}"
              f"{ratios[-1]:>7.2f}{len(seen) - first:>17}"
              f"{int((sim.history[:, 0] != 0).sum()):>7}{sim.history.shape[0]:>14}"
              f"{sim.rebuilds:>10}", flush=True)
    half = len(ratios) // 2
    print(f"cost / fresh cost, mean over the first half of the blocks "
          f"{np.mean(ratios[:half]):.2f}, over the second half {np.mean(ratios[half:]):.2f}")


if __name__ == "__main__":
    main()
