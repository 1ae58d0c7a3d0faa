"""Cost of one whole engine step (pair forces, the particle pass with its walls, integration)
with a paste law, on the settled pour-cylinder packing given a paste layer.

Usage: python benchmarks/step_cost.py [--law burger] [--threads 1] [--blocks 5]

Settles the packing of pour_cylinder.md with Hooke (stage A; saved to
results/bench/settled_pour.npz and reused by the next runs), gives every particle a paste layer
inside the same outer radius (core 0.8 R, layer 0.2 R), and times blocks of 1000 steps with the
chosen law (K = 1e5). Prints the median time per step and a checksum of the positions, which
two codes that compute the same thing print alike: run it in two checkouts side by side (each
pinned to a core, `taskset -c 0` / `-c 1`, then swapped) for a paired comparison.
"""

import argparse
import time
from pathlib import Path

import numba
import numpy as np

from pcdem_cli.config.contact import ContactConfig
from pcdem_cli.engine import state, walls
from pcdem_cli.engine.simulation import Simulation
from pcdem_cli.laws import registry
from pcdem_cli.protocols import pour_benchmark as pb

CACHE = Path("results/bench/settled_pour.npz")
CORE_FRACTION = 0.8
BLOCK = 1000


def settled_state() -> dict:
    if not CACHE.is_file():
        sim = pb.settled(pb.STANDARD)
        p = sim.particles
        CACHE.parent.mkdir(parents=True, exist_ok=True)
        np.savez(CACHE, x=p.position, v=p.velocity, w=p.angular_velocity, r=p.outer_radius)
    return dict(np.load(CACHE))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--law", default="burger")
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--blocks", type=int, default=5)
    args = parser.parse_args()
    numba.set_num_threads(args.threads)
    d = settled_state()
    particles = state.spheres(d["x"], CORE_FRACTION * d["r"], pb.DENSITY,
                              layer_thickness=(1.0 - CORE_FRACTION) * d["r"])
    particles.velocity[:] = d["v"]
    particles.angular_velocity[:] = d["w"]
    row = registry.get_law(args.law).pack(ContactConfig(law=args.law, scaling_K=1e5))
    mould = [walls.plane((0.0, 0.0, 0.0), (0.0, 0.0, 1.0)),
             walls.cylinder((0.0, 0.0, 0.0), (0.0, 0.0, 1.0), pb.STANDARD.cylinder_diameter / 2,
                            pb.WALL_HEIGHT)]
    sim = Simulation(particles, mould, law=args.law, params=row, dt=pb.DT,
                     skin=pb.SKIN_FRACTION * pb.DIAMETER, gravity=pb.GRAVITY)
    sim.run(500)  # compiles, and the contacts form
    times = []
    for _ in range(args.blocks):
        t0 = time.perf_counter()
        sim.run(BLOCK)
        times.append((time.perf_counter() - t0) / BLOCK)
    live = int((sim.history[:, 0] != 0).sum())
    print(f"{args.law}: {np.median(times) * 1e6:.1f} us/step (median of {args.blocks} blocks of "
          f"{BLOCK}), {live} contacts, {numba.get_num_threads()} thread(s), position checksum "
          f"{sim.particles.position.sum():.15e}")


if __name__ == "__main__":
    main()
