"""The automatic time step against independent stability limits.

- contacts in parallel: a pre-compressed chain of elastic spheres between two walls, run by
  the engine, is stable just below the leapfrog limit 2/sqrt(λ_max) of its stiffness matrix
  (computed here with numpy) and blows up just above it; that limit is 1/sqrt(2) of the
  per-contact bound of ``stable_time_step``, well inside the shipped safety factor;
- the Burgers element: its dashpots are in series with the Maxwell spring, so the step it
  needs is the spring's, not the "dashpot alone" bound 2·m/η (which is why the specimen
  numerics give it no explicit dashpot).
"""

import numpy as np
import pytest

from pcdem_cli.config.numerics import TimeStepConfig
from pcdem_cli.engine import walls
from pcdem_cli.engine.numerics import EngineHealthError, stable_time_step
from pcdem_cli.laws.burgers_step import burgers_step

from .helpers import MASS, RADIUS, STIFFNESS, hooke_params, simulation

N_CHAIN = 8
PRELOAD = 0.05 * RADIUS  # overlap of every contact (pairs and walls) at rest


def _chain_limit():
    """2/sqrt(λ_max) of M^-1 K for the chain: K = k·tridiag(-1, 2, -1), walls as fixed ends."""
    k = STIFFNESS * (2.0 * np.eye(N_CHAIN) - np.eye(N_CHAIN, k=1) - np.eye(N_CHAIN, k=-1))
    return 2.0 / np.sqrt(np.linalg.eigvalsh(k / MASS)[-1])


def _run_chain(dt, steps=3000):
    """Largest kinetic energy over the run relative to the initial one (inf on a blow-up)."""
    pitch = 2.0 * RADIUS - PRELOAD
    x0 = RADIUS - PRELOAD
    x = np.zeros((N_CHAIN, 3))
    x[:, 0] = x0 + pitch * np.arange(N_CHAIN)
    length = x[-1, 0] + RADIUS - PRELOAD
    v = np.zeros_like(x)
    v[:, 0] = np.random.default_rng(5).normal(0.0, 1e-4, N_CHAIN)  # all modes excited
    box = [walls.plane((0, 0, 0), (1, 0, 0)), walls.plane((length, 0, 0), (-1, 0, 0))]
    sim = simulation(x, v, box, params=hooke_params(1.0, 0.0, clip=False), dt=dt,
                     check_every=100)
    ke0 = sim.kinetic_energy()
    worst = 1.0
    try:
        for _ in range(steps // 100):
            sim.run(100)
            worst = max(worst, sim.kinetic_energy() / ke0)
            if not np.isfinite(worst) or worst > 1e6:
                return np.inf
    except EngineHealthError:
        return np.inf
    return worst


def test_chain_is_stable_just_below_its_eigenvalue_limit_and_not_above():
    limit = _chain_limit()
    assert _run_chain(0.97 * limit) < 2.0
    assert _run_chain(1.03 * limit) == np.inf


def test_contacts_in_parallel_lower_the_limit_within_the_shipped_safety_factor():
    """Per-contact bound sqrt(2m/k); the chain's, with two contacts per particle, is about
    1/sqrt(2) of it (Gershgorin: z contacts lower it by sqrt(z) at most, so safety s holds
    up to z = 1/s² contacts of the stiffest kind on the lightest particle)."""
    pair = stable_time_step(STIFFNESS, MASS, 1.0).dt
    ratio = _chain_limit() / pair
    assert ratio == pytest.approx(1.0 / np.sqrt(2.0), rel=0.02)
    shipped = TimeStepConfig().safety_factor
    assert shipped * pair < _chain_limit()
    assert 1.0 / shipped**2 >= 12  # the densest packing of equal spheres


def _burgers_oscillation(m, dt, k_m, eta_m, k_k, eta_k, steps=4000):
    """A mass on one Burgers element, the engine's kick-drift leapfrog; returns |u| at the end
    relative to the start (u: overlap, the element's force pushes the mass out)."""
    u, v, f, f_k, u_prev = 1e-6, 0.0, 0.0, 0.0, 0.0
    for _ in range(steps):
        f, f_k = burgers_step(u - u_prev, dt, f, f_k, k_m, eta_m, k_k, eta_k)
        u_prev = u
        v -= dt * f / m
        u += dt * v
        if not np.isfinite(u) or abs(u) > 1.0:
            return np.inf
    return abs(u) / 1e-6


@pytest.mark.parametrize("mass", [38.0, 0.4])
def test_burgers_element_needs_the_spring_step_not_the_dashpot_one(mass):
    """Coefficients of a G0.22 paste contact (K·B·V_u, V_u = 7e-9 m³): the step is stable up to
    2/sqrt(k_m/m) although there dt·η_m/(2m) is 30 to 300 times the dashpot-alone bound."""
    k, volume = 1.0e5, 7.0e-9
    k_m, eta_m = k * 7.60e7 * volume, k * 6.18e7 * volume
    k_k, eta_k = k * 5.23e6 * volume, k * 1.43e6 * volume
    spring = 2.0 / np.sqrt(k_m / mass)
    assert 0.95 * spring * eta_m / (2.0 * mass) > 25.0  # the dashpot-alone bound, far exceeded
    assert _burgers_oscillation(mass, 0.95 * spring, k_m, eta_m, k_k, eta_k) < 1.0
    assert _burgers_oscillation(mass, 1.05 * spring, k_m, eta_m, k_k, eta_k) == np.inf
