"""The compiled time loop: steps until done or until the neighbour list must be rebuilt.

Per step: pair forces (parallel over pairs), the fused per-particle pass (parallel over
particles, which also returns the largest displacement since the rebuild), the reaction of
recorded walls, then the prescribed wall motion. The loop returns after the first step at
which some particle or wall has moved more than skin/2 since the last rebuild, so the Python
driver rebuilds and calls again; rebuilds are rare, so the Python overhead is paid once per
rebuild, not once per step.
"""

from numba import njit

from ..jit import JIT
from .forces import pair_forces
from .integrate import advance_particles
from .walls import ORIGIN, RECORD, VELOCITY


@njit(**JIT)
def _wall_reactions(walls, wall_force, reaction):
    """reaction[k] = force of the particles on recorded wall k (fixed summation order)."""
    for k in range(walls.shape[0]):
        if walls[k, RECORD] == 0.0:
            continue
        sx = sy = sz = 0.0
        for i in range(wall_force.shape[0]):
            sx -= wall_force[i, k, 0]
            sy -= wall_force[i, k, 1]
            sz -= wall_force[i, k, 2]
            wall_force[i, k, 0] = wall_force[i, k, 1] = wall_force[i, k, 2] = 0.0
        reaction[k, 0] = sx
        reaction[k, 1] = sy
        reaction[k, 2] = sz


@njit(**JIT)
def run_steps(n_steps, dt, half_skin2, particles, pairs, wall_arrays, law, params, gravity,
              damping):
    """Advance up to n_steps; returns (steps done, whether the pair list must be rebuilt).

    ``particles``, ``pairs``, ``wall_arrays``: ``state.ParticleArrays``, ``PairArrays``,
    ``WallArrays``; ``law``, ``params``: the law id and the packed row (``laws.contact_force``).
    """
    walls, origin_ref = wall_arrays.rows, wall_arrays.origin_ref
    for step in range(n_steps):
        pair_forces(particles, pairs, law, params, dt)
        largest = advance_particles(particles, pairs, wall_arrays, law, params, gravity, damping,
                                    dt)
        _wall_reactions(walls, wall_arrays.force, wall_arrays.reaction)
        for k in range(walls.shape[0]):
            moved2 = 0.0
            for d in range(3):
                walls[k, ORIGIN + d] += dt * walls[k, VELOCITY + d]
                moved2 += (walls[k, ORIGIN + d] - origin_ref[k, d]) ** 2
            largest = max(largest, moved2)
        if largest > half_skin2:
            return step + 1, True
    return n_steps, False
