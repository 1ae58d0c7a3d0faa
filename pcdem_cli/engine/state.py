"""Struct-of-arrays particle state.

Every per-particle quantity is one contiguous NumPy array (float64, or int for ids and
flags), indexed by the particle's *current slot*. The engine reorders slots in cell order at
each neighbour-list rebuild for memory locality; ``ids`` follows the particles, so
``ids[k]`` is the stable identity of the particle now in slot k.

Masses: ``mass_inertial`` divides forces (it may be scaled up, "mass scaling"), while
``mass_gravity`` gives the weight and always keeps the true mass.
"""

from collections import namedtuple
from dataclasses import dataclass, fields

import numpy as np

#: flag bit: the particle does not move (its forces are still computed)
FLAG_FIXED = 1

# What the compiled kernels take, grouped (Numba passes a namedtuple of arrays as one typed
# record; the kernels unpack it before their loops, so the grouping costs nothing).
#: the particles: positions, half-step velocities, positions at the last rebuild, radii,
#: masses, moments of inertia, flags (``Particles`` and ``Simulation.position_at_rebuild``)
ParticleArrays = namedtuple("ParticleArrays", ("x", "v", "w", "x_ref", "core_radius", "layer",
                                               "mass_inertial", "mass_gravity", "inertia",
                                               "flags"))
#: the listed pairs (CSR rows by owner, the partner index), their contact history and the
#: per-pair force, moment and lever arms the pair kernel writes
PairArrays = namedtuple("PairArrays", ("owner", "partner", "row_start", "partner_start",
                                       "partner_pairs", "history", "force", "moment", "arm"))
#: the walls: kinds, rows, their origins at the last rebuild, which are near each particle, the
#: wall-contact history, the forces on recorded walls and their summed reactions
WallArrays = namedtuple("WallArrays", ("kinds", "rows", "origin_ref", "near", "history", "force",
                                       "reaction"))


@dataclass
class Particles:
    """Particle arrays; all have the particle count as first dimension."""

    position: np.ndarray  # (n, 3) m
    velocity: np.ndarray  # (n, 3) m/s, leapfrog half step t - dt/2
    angular_velocity: np.ndarray  # (n, 3) rad/s, half step
    core_radius: np.ndarray  # (n,) m, r
    layer_thickness: np.ndarray  # (n,) m, t (paste layer; 0 for plain spheres)
    mass_inertial: np.ndarray  # (n,) kg, divides forces
    mass_gravity: np.ndarray  # (n,) kg, gives the weight
    moment_of_inertia: np.ndarray  # (n,) kg m^2, isotropic (sphere)
    flags: np.ndarray  # (n,) int32, FLAG_* bits
    ids: np.ndarray  # (n,) int64, stable identity

    @property
    def n(self) -> int:
        return self.position.shape[0]

    @property
    def outer_radius(self) -> np.ndarray:
        return self.core_radius + self.layer_thickness

    def permuted(self, order: np.ndarray) -> "Particles":
        """The same particles in slots ``order`` (new slot k holds old slot order[k])."""
        return Particles(**{f.name: np.ascontiguousarray(getattr(self, f.name)[order])
                            for f in fields(self)})


def spheres(position, radius, density, layer_thickness=None, layer_density=None,
            inertia_scaling: float = 1.0) -> Particles:
    """Particles at rest from centres, core radii and densities.

    The paste layer (thickness ``layer_thickness``, density ``layer_density``) adds to the
    mass; the moment of inertia is that of a homogeneous sphere of the total mass and outer
    radius (the layer is thin). ``inertia_scaling`` multiplies the inertial mass and moment
    only (mass scaling); the weight keeps the true mass.
    """
    position = np.ascontiguousarray(position, dtype=np.float64)
    n = position.shape[0]
    r = np.broadcast_to(np.asarray(radius, dtype=np.float64), (n,)).copy()
    t = (np.zeros(n) if layer_thickness is None
         else np.broadcast_to(np.asarray(layer_thickness, dtype=np.float64), (n,)).copy())
    rho_core = np.broadcast_to(np.asarray(density, dtype=np.float64), (n,))
    rho_layer = rho_core if layer_density is None else np.broadcast_to(
        np.asarray(layer_density, dtype=np.float64), (n,))
    volume_core = 4.0 / 3.0 * np.pi * r**3
    volume_layer = 4.0 / 3.0 * np.pi * ((r + t) ** 3 - r**3)
    mass = rho_core * volume_core + rho_layer * volume_layer
    inertia = 0.4 * mass * (r + t) ** 2
    return Particles(
        position=position.copy(),
        velocity=np.zeros((n, 3)),
        angular_velocity=np.zeros((n, 3)),
        core_radius=r,
        layer_thickness=t,
        mass_inertial=mass * inertia_scaling,
        mass_gravity=mass.copy(),
        moment_of_inertia=inertia * inertia_scaling,
        flags=np.zeros(n, dtype=np.int32),
        ids=np.arange(n, dtype=np.int64),
    )
