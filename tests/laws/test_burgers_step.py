"""Trapezoidal Burgers step vs the analytic creep and relaxation solutions; 2nd-order convergence.

Constant coefficients of the size a Table 2 contact has (V_u ≈ 1e-9 m³, K = 1000), so that the
Maxwell (η_m/k_m ≈ 0.8 s) and Kelvin (η_k/k_k ≈ 0.27 s) time scales both matter.
"""

import math

import numpy as np
import pytest
from scipy.linalg import expm

from pcdem_cli.laws.burgers_step import burgers_step

VOLUME_TIMES_K = 1.0e-9 * 1000.0
K_M, ETA_M = 7.60e7 * VOLUME_TIMES_K, 6.18e7 * VOLUME_TIMES_K
K_K, ETA_K = 5.23e6 * VOLUME_TIMES_K, 1.43e6 * VOLUME_TIMES_K
COEFFS = (K_M, ETA_M, K_K, ETA_K)
DURATION = 2.0


def burgers_step_for_force(f_new, dt, f_prev, f_kelvin, k_m, eta_m, k_k, eta_k):
    """The inverse of ``burgers_step``: the overlap increment that brings the force to
    ``f_new``, and the Kelvin spring's force then (creep under an imposed force)."""
    kelvin_flow = dt / (eta_k * (1.0 + k_k * dt / (2.0 * eta_k)))
    flow = 0.5 * kelvin_flow + dt / (2.0 * eta_m)
    a = flow + 1.0 / k_m
    d = flow - 1.0 / k_m
    du = a * f_new + d * f_prev - kelvin_flow * f_kelvin
    du_k = kelvin_flow * (0.5 * (f_prev + f_new) - f_kelvin)
    return du, f_kelvin + k_k * du_k


def creep_analytic(force, t):
    return force / K_M + force * t / ETA_M + force / K_K * (1.0 - np.exp(-K_K * t / ETA_K))


def _creep_error(dt, force=0.05):
    """Hold F constant from t = 0+ (after the instantaneous spring response u = F/k_m)."""
    n = round(DURATION / dt)
    u, f_k = force / K_M, 0.0
    worst = 0.0
    for step in range(1, n + 1):
        du, f_k = burgers_step_for_force(force, dt, force, f_k, *COEFFS)
        u += du
        exact = creep_analytic(force, step * dt)
        worst = max(worst, abs(u - exact) / exact)
    return worst


def _creep_error_overlap_imposed(dt, force=0.05):
    """Impose the analytic creep overlap history and check the force stays at F."""
    n = round(DURATION / dt)
    f, f_k = force, 0.0
    worst = 0.0
    for step in range(1, n + 1):
        du = creep_analytic(force, step * dt) - creep_analytic(force, (step - 1) * dt)
        f, f_k = burgers_step(du, dt, f, f_k, *COEFFS)
        worst = max(worst, abs(f - force) / force)
    return worst


def relaxation_analytic(u0, t):
    """F(t) after an overlap step u0 held constant: exact solution of the linear 2x2 system
    d/dt [F, f_k] = M [F, f_k] with F(0+) = k_m·u0, f_k(0) = 0."""
    m = np.array([[-K_M / ETA_M - K_M / ETA_K, K_M * K_K / ETA_K], [1.0 / ETA_K, -K_K / ETA_K]])
    return (expm(m * t) @ np.array([K_M * u0, 0.0]))[0]


def _relaxation_error(dt, u0=1e-4):
    n = round(DURATION / dt)
    f, f_k = K_M * u0, 0.0
    f0 = f
    worst = 0.0
    for step in range(1, n + 1):
        f, f_k = burgers_step(0.0, dt, f, f_k, *COEFFS)
        worst = max(worst, abs(f - relaxation_analytic(u0, step * dt)) / f0)
    return worst


@pytest.mark.parametrize(
    ("error", "dt0"),
    [
        (_creep_error, 0.02),
        (_creep_error_overlap_imposed, 0.02),
        # Relaxation is governed by the fast time scale η_k/k_m ≈ 0.02 s, so it needs finer steps.
        (_relaxation_error, 0.002),
    ],
)
def test_within_one_percent_and_second_order(error, dt0):
    dts = (dt0, dt0 / 2, dt0 / 4)
    errors = [error(dt) for dt in dts]
    assert errors[0] < 0.01
    orders = [math.log2(errors[i] / errors[i + 1]) for i in range(len(dts) - 1)]
    for order in orders:
        assert order == pytest.approx(2.0, abs=0.15)


def test_step_load_gives_the_instantaneous_spring():
    """A sudden overlap u0 over a tiny step loads the Maxwell spring alone: F → k_m·u0."""
    f, _ = burgers_step(1e-4, 1e-9, 0.0, 0.0, *COEFFS)
    assert f == pytest.approx(K_M * 1e-4, rel=1e-6)


def test_inverse_step_inverts_the_step():
    du, fk_a = burgers_step_for_force(0.031, 0.01, 0.02, 3e-4, *COEFFS)
    f, fk_b = burgers_step(du, 0.01, 0.02, 3e-4, *COEFFS)
    assert f == pytest.approx(0.031, rel=1e-12) and fk_a == pytest.approx(fk_b, rel=1e-12)


def test_long_time_creep_rate_is_the_maxwell_dashpot():
    """Sanity of the physics, independent of the closed form: late creep rate → F/η_m."""
    force, dt = 0.05, 0.01
    f_k = 0.0
    rates = []
    for _ in range(2000):
        du, f_k = burgers_step_for_force(force, dt, force, f_k, *COEFFS)
        rates.append(du / dt)
    assert rates[-1] == pytest.approx(force / ETA_M, rel=1e-6)
    assert f_k == pytest.approx(force, rel=1e-6)  # the Kelvin spring carries it all


def _printed_creep_error(dt=0.01, force=0.05):
    """Eqs. 5-10 exactly as printed (Eq. 9 = Eq. 8, Eq. 6 with A), inverted for constant F."""
    b = 1.0 + K_K * dt / (2.0 * ETA_K)
    c = b  # printed Eq. 9
    a = dt / (2.0 * ETA_K * b) + 1.0 / K_M + dt / (2.0 * ETA_M)
    d = dt / (2.0 * ETA_K * b) - 1.0 / K_M + dt / (2.0 * ETA_M)
    u, u_k = force / K_M, 0.0
    for _ in range(round(DURATION / dt)):
        u += a * force + d * force - u_k * (1.0 - b / c)  # Eq. 5 solved for Δu
        u_k = (a * u_k + dt / (2.0 * ETA_K) * 2.0 * force) / c  # printed Eq. 6
    exact = creep_analytic(force, DURATION)
    return abs(u - exact) / exact


def test_printed_equations_fail_the_creep_test():
    """Documents the trap: the literal discretisation misses the creep by far more than 1 %."""
    assert _printed_creep_error() > 0.1
