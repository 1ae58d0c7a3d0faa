"""Small systems for the engine verification tests (Hooke law, SI units)."""

import numpy as np

from pcdem_cli.config.contact import ContactConfig
from pcdem_cli.engine import state
from pcdem_cli.engine.simulation import Simulation
from pcdem_cli.laws import hooke

RADIUS = 0.004  # m
DENSITY = 2640.0  # kg/m^3
STIFFNESS = 1.0e4  # N/m
MASS = DENSITY * 4.0 / 3.0 * np.pi * RADIUS**3
CLIP = 4  # index of the "clip attractive normal force" switch in the Hooke row


def hooke_params(restitution=0.5, friction=0.5, ratio=2.0 / 7.0, clip=True):
    row = hooke.pack(ContactConfig(law="hooke", hooke=hooke.Params(
        stiffness_N_per_m=STIFFNESS, restitution=restitution, friction=friction,
        tangential_stiffness_ratio=ratio)))
    row[CLIP] = 1.0 if clip else 0.0
    return row


def contact_time(m_eff, restitution):
    """Duration of a linear spring-dashpot contact (unclipped): pi / damped frequency."""
    log_e = np.log(restitution)
    zeta = -log_e / np.sqrt(np.pi**2 + log_e**2)
    return np.pi / (np.sqrt(STIFFNESS / m_eff) * np.sqrt(1.0 - zeta**2))


def simulation(positions, velocities=None, walls=(), *, params, dt, gravity=(0.0, 0.0, 0.0),
               skin=0.2 * RADIUS, radius=RADIUS, **kwargs):
    particles = state.spheres(np.atleast_2d(positions), radius, DENSITY)
    if velocities is not None:
        particles.velocity[:] = np.atleast_2d(velocities)
    return Simulation(particles, walls, law="hooke", params=params, dt=dt, skin=skin,
                      gravity=gravity, **kwargs)


def by_id(sim, array):
    """Rows of a per-particle array in stable-id order (the engine reorders slots)."""
    out = np.empty_like(array)
    out[sim.particles.ids] = array
    return out
