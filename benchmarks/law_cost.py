"""Cost per step of each compiled contact law on the same settled packing.

Usage: python benchmarks/law_cost.py [--threads T]

Settles the pour-cylinder packing with Hooke (stage A of pour_cylinder.md), then gives every
particle a paste layer inside the same outer radius (core 0.8 R, layer 0.2 R, so the contact
network is unchanged) and times the pair-force kernel with each law, positions frozen, on the
same pair list. Prints the time per step of the pair kernel and its ratio to Hooke. The laws'
parameters are their config defaults (the Burger law with the paper's Table 2 and K = 1e5).
"""

import argparse
import time

import numba
import numpy as np

from pcdem_cli.config.contact import ContactConfig
from pcdem_cli.engine.forces import pair_forces
from pcdem_cli.laws import contact_force, registry
from pcdem_cli.protocols import pour_benchmark as pb

CORE_FRACTION = 0.8  # of the outer radius; the rest is paste
REPEATS = 2000


def _time_pair_kernel(sim, law, params, n_hist):
    particles, pairs, _ = sim.kernel_arrays()
    history = np.zeros((sim.owner.size, n_hist))
    args = (particles, pairs._replace(history=history), law, params, sim.dt)
    pair_forces(*args)
    t0 = time.perf_counter()
    for _ in range(REPEATS):
        pair_forces(*args)
    return (time.perf_counter() - t0) / REPEATS, int((history[:, 0] != 0).sum())


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--threads", type=int, default=1)
    args = parser.parse_args()
    numba.set_num_threads(args.threads)
    sim = pb.settled(pb.STANDARD)
    outer = sim.particles.outer_radius.copy()
    sim.particles.core_radius[:] = CORE_FRACTION * outer
    sim.particles.layer_thickness[:] = outer - sim.particles.core_radius
    config = ContactConfig()
    costs = {}
    for module in registry.LAWS:
        name = module.NAME
        params = module.pack(pb.hooke_contact() if name == "hooke" else config)
        costs[name] = _time_pair_kernel(sim, contact_force.law_id(name), params,
                                        len(module.HISTORY))
    base = costs["hooke"][0]
    print(f"pairs listed: {sim.owner.size}, threads: {numba.get_num_threads()}")
    print(f"{'law':<14}{'pair kernel us/step':>20}{'contacts':>10}{'vs hooke':>10}")
    for name, (seconds, contacts) in costs.items():
        print(f"{name:<14}{seconds * 1e6:>20.0f}{contacts:>10}{seconds / base:>10.2f}")


if __name__ == "__main__":
    main()
