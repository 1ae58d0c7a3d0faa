"""Python driver of the engine: owns the arrays, rebuilds the neighbour list, checks health.

``Simulation.run(n)`` calls the compiled loop (``stepper.run_steps``), which stops early when
the Verlet list needs a rebuild; the driver then reorders the particles in cell order,
rebuilds the pair list and carries the contact history over, and calls again. Every
``check_every`` steps it runs ``numerics.check_health`` and raises ``EngineHealthError``.
No I/O and no printing happen here; protocols decide what to record.
"""

import numba
import numpy as np

from .. import interrupt, jit
from ..laws import contact_force
from . import neighbors, warmup
from .forces import largest_overlap_fraction
from .history import carry_over
from .numerics import EngineHealthError, HealthLimits, check_health
from .state import PairArrays, ParticleArrays, Particles, WallArrays
from .stepper import run_steps
from .walls import ORIGIN, near_walls, wall_arrays

#: default health-check interval, steps
CHECK_EVERY = 1000
#: systems smaller than this run on one thread: waking the thread pool twice per step costs
#: more than the work. Where the break-even lies depends on the work per particle, measured on
#: 2 idle cores with the OpenMP layer: a G0.22 specimen (Burger law, yield, walls, 201
#: particles) compacts 1.35x faster on two threads than on one (benchmarks/run_budget.py
#: --threads 1 against the default), the settled Hooke pour 0.9x with its lowest 200 and 0.5x
#: with 40 (benchmarks/thread_scaling.py --keep N). 100 keeps toy systems serial and gives the
#: specimens their threads. (Under TBB, once the default, the break-even was near 1000.) On
#: cores shared with other processes the pool's spinning costs far more: ``--threads 1``.
SERIAL_BELOW = 100


class Simulation:
    """A DEM system of spheres and analytic walls with one contact law.

    particles: ``state.Particles`` (copied); walls: iterable of (kind, row) from
    ``walls``; law: a registered law name; params: its packed float64 row
    (``laws.contact_force.packed_params``); dt: time step, s; skin: Verlet skin, m; damping:
    local non-viscous damping coefficient (0 = off). Building one prepares Numba for the run
    (``pcdem_cli.jit.prepare``: stale cached kernels cleared, the threading layer chosen).
    """

    def __init__(self, particles: Particles, walls=(), *, law: str, params, dt: float,
                 skin: float, gravity=(0.0, 0.0, -9.81), damping: float = 0.0,
                 limits: HealthLimits = HealthLimits(), check_every: int = CHECK_EVERY):
        jit.prepare()
        self.particles = particles.permuted(np.arange(particles.n))
        self.wall_kinds, self.walls = wall_arrays(walls)
        self.law_name = law
        self.law = contact_force.law_id(law)
        self.params = np.ascontiguousarray(params, dtype=np.float64)
        self.n_history = contact_force.history_width(law, self.params)
        self.dt = float(dt)
        self.skin = float(skin)
        self.gravity = np.asarray(gravity, dtype=np.float64)
        self.damping = float(damping)
        self.limits = limits
        self.check_every = int(check_every)
        self.step_count = 0
        self.rebuilds = 0
        self.contacts_lost = 0
        n, n_walls = self.particles.n, len(self.wall_kinds)
        self.wall_history = np.zeros((n, n_walls, self.n_history))
        self.wall_force = np.zeros((n, n_walls, 3))
        self.reaction = np.zeros((n_walls, 3))
        self.owner = np.zeros(0, dtype=np.int64)
        self.partner = np.zeros(0, dtype=np.int64)
        self.history = np.zeros((0, self.n_history))
        self._rebuild(np.arange(n, dtype=np.int64))

    @property
    def time(self) -> float:
        return self.step_count * self.dt

    @property
    def wall_origins(self) -> np.ndarray:
        return self.walls[:, ORIGIN:ORIGIN + 3]

    def _reach(self) -> float:
        t_max = float(self.particles.layer_thickness.max()) if self.particles.n else 0.0
        return contact_force.contact_reach(self.law, t_max, t_max, self.params)

    def _rebuild(self, new_slot_of_old: np.ndarray) -> None:
        """Reorder in cell order and rebuild pairs; new_slot_of_old maps the current slots
        to slots of ``self.particles`` (-1: removed) before the reordering."""
        p = self.particles
        reach_skin = self._reach() + self.skin
        cell = 2.0 * float(p.outer_radius.max()) + reach_skin if p.n else 1.0
        order, lo, size, dims = neighbors.cell_order(p.position, cell)
        self.particles = p = p.permuted(order)
        self.wall_history = np.ascontiguousarray(self.wall_history[order])
        self.wall_force = np.ascontiguousarray(self.wall_force[order])
        slot_after_sort = np.empty(p.n, dtype=np.int64)
        slot_after_sort[order] = np.arange(p.n)
        new_slot = np.where(new_slot_of_old >= 0,
                            slot_after_sort[np.maximum(new_slot_of_old, 0)], -1)
        row_start, partner = neighbors.build_pairs(p.position, p.outer_radius, p.ids, lo, size,
                                                   dims, reach_skin)
        owner = neighbors.pair_owners(row_start)
        self.history, lost = carry_over(self.owner, self.partner, self.history, new_slot,
                                        row_start, partner, self.n_history)
        self.contacts_lost += int(lost)
        self.owner, self.partner, self.row_start = owner, partner, row_start
        self.partner_start, self.partner_pairs = neighbors.build_partner_index(partner, p.n)
        m = partner.shape[0]
        self.force = np.zeros((m, 3))
        self.moment = np.zeros((m, contact_force.moment_width(self.law_name, self.params)))
        self.arm = np.zeros((m, 2))
        self.wall_near = near_walls(self.wall_kinds, self.walls, p.position, p.outer_radius,
                                    reach_skin)
        self.position_at_rebuild = p.position.copy()
        self.wall_origin_at_rebuild = self.walls[:, ORIGIN:ORIGIN + 3].copy()
        self.rebuilds += 1

    def run(self, n_steps: int) -> None:
        """Advance n_steps time steps."""
        left = int(n_steps)
        next_check = self.check_every - self.step_count % self.check_every
        while left > 0:
            interrupt.check()  # a signal received stops the run here, between two chunks
            if self._walls_moved_half_skin():  # a wall moved by hand (a protocol's)
                self._rebuild(np.arange(self.particles.n, dtype=np.int64))
            chunk = min(left, next_check)
            done, stale = self._run_chunk(chunk)
            left -= done
            next_check -= done
            if stale:
                self._rebuild(np.arange(self.particles.n, dtype=np.int64))
            if next_check == 0:
                self.check()
                next_check = self.check_every

    def _walls_moved_half_skin(self) -> bool:
        moved = self.walls[:, ORIGIN:ORIGIN + 3] - self.wall_origin_at_rebuild
        return bool(((moved**2).sum(axis=1) > (0.5 * self.skin) ** 2).any())

    def _run_chunk(self, n_steps: int) -> tuple[int, bool]:
        threads = numba.get_num_threads()
        if self.particles.n < SERIAL_BELOW:
            numba.set_num_threads(1)
        try:
            return self._run_compiled(n_steps)
        finally:
            numba.set_num_threads(threads)

    def kernel_arrays(self) -> tuple[ParticleArrays, PairArrays, WallArrays]:
        """The arrays the compiled kernels take, grouped as they take them (views, no copy)."""
        p = self.particles
        return (ParticleArrays(p.position, p.velocity, p.angular_velocity,
                               self.position_at_rebuild, p.core_radius, p.layer_thickness,
                               p.mass_inertial, p.mass_gravity, p.moment_of_inertia, p.flags),
                PairArrays(self.owner, self.partner, self.row_start, self.partner_start,
                           self.partner_pairs, self.history, self.force, self.moment, self.arm),
                WallArrays(self.wall_kinds, self.walls, self.wall_origin_at_rebuild,
                           self.wall_near, self.wall_history,
                           self.wall_force, self.reaction))

    def _run_compiled(self, n_steps: int) -> tuple[int, bool]:
        half_skin2 = (0.5 * self.skin) ** 2
        particles, pairs, walls = self.kernel_arrays()
        warmup.compile_split((particles, pairs, self.law, self.params, self.dt),
                             (particles, pairs, walls, self.law, self.params, self.gravity,
                              self.damping, self.dt))
        done, stale = run_steps(n_steps, self.dt, half_skin2, particles, pairs, walls, self.law,
                                self.params, self.gravity, self.damping)
        self.step_count += done
        return done, stale

    def check(self) -> None:
        """Raise EngineHealthError if the state is unphysical."""
        p = self.particles
        overlap = largest_overlap_fraction(self.owner, self.partner, p.position, p.outer_radius)
        problems = check_health(p.position, p.velocity, overlap, self.limits, self.step_count,
                                self.dt)
        if problems:
            raise EngineHealthError(problems)

    def remove(self, mask: np.ndarray) -> None:
        """Delete the particles of the current slots where mask is True (and their contacts).

        The state is checked first: particles flung away by a blow-up between two periodic
        checks are what a removal would take out, and the run must not go on without them."""
        self.check()
        keep = np.flatnonzero(~np.asarray(mask, dtype=bool))
        new_slot = np.full(self.particles.n, -1, dtype=np.int64)
        new_slot[keep] = np.arange(keep.size)
        self.particles = self.particles.permuted(keep)
        self.wall_history = self.wall_history[keep]
        self.wall_force = self.wall_force[keep]
        self._rebuild(new_slot)

    def shift(self, mask: np.ndarray, offset) -> None:
        """Move the particles of the current slots where mask is True by ``offset`` (m), at
        rest: a protocol's placement step (their contacts are rebuilt from the new geometry)."""
        mask = np.asarray(mask, dtype=bool)
        self.particles.position[mask] += np.asarray(offset, dtype=np.float64)
        self.particles.velocity[mask] = 0.0
        self.particles.angular_velocity[mask] = 0.0
        self._rebuild(np.arange(self.particles.n, dtype=np.int64))

    def set_law(self, law: str, params) -> None:
        """Switch to another compiled contact law; every contact restarts from a clean history
        (the laws' history layouts differ), its force rebuilt from the geometry at once."""
        self.law_name = law
        self.law = contact_force.law_id(law)
        self.params = np.ascontiguousarray(params, dtype=np.float64)
        self.n_history = contact_force.history_width(law, self.params)
        self.history = np.zeros((self.owner.size, self.n_history))
        self.wall_history = np.zeros((self.particles.n, len(self.wall_kinds), self.n_history))
        self._rebuild(np.arange(self.particles.n, dtype=np.int64))

    def set_skin(self, skin: float) -> None:
        """Change the Verlet skin (fast flows want a wide one, slow ones a thin one)."""
        self.skin = float(skin)
        self._rebuild(np.arange(self.particles.n, dtype=np.int64))

    def set_wall(self, k: int, wall) -> None:
        """Replace wall slot k by ``wall`` (kind, row); its contacts start afresh."""
        kind, row = wall
        self.wall_kinds[k] = kind
        self.walls[k] = row
        self.wall_history[:, k, :] = 0.0
        self.wall_force[:, k, :] = 0.0
        self.reaction[k] = 0.0
        self._rebuild(np.arange(self.particles.n, dtype=np.int64))  # its near list from here

    def contact_pairs(self) -> tuple[np.ndarray, np.ndarray]:
        """(owner, partner) slots of the particle-particle contacts with a live state."""
        live = self.history[:, 0] != 0.0
        return self.owner[live], self.partner[live]

    def numerics(self) -> dict:
        """The numerical choices in effect, for the run's provenance record."""
        p = self.particles
        scaling = p.mass_inertial / p.mass_gravity if p.n else np.ones(1)
        return {"law": self.law_name, "dt_s": self.dt, "skin_m": self.skin,
                "local_damping": self.damping,
                "inertia_scaling_min": float(scaling.min()),
                "inertia_scaling_max": float(scaling.max()),
                "threads": numba.get_num_threads(),
                "threading_layer": jit.threading_layer(), "steps": self.step_count,
                "rebuilds": self.rebuilds, "contacts_lost_at_rebuild": self.contacts_lost}

    def kinetic_energy(self) -> float:
        """Translational + rotational kinetic energy, J (inertial masses, half-step velocities)."""
        p = self.particles
        return float(0.5 * (p.mass_inertial * (p.velocity**2).sum(axis=1)).sum()
                     + 0.5 * (p.moment_of_inertia * (p.angular_velocity**2).sum(axis=1)).sum())
