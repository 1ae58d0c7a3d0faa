"""Hooke benchmark law: restitution against the damped-oscillator solution, Coulomb stick/slip."""

import math

import numpy as np
import pytest
from scipy.optimize import brentq

from pcdem_cli.config.contact import ContactConfig
from pcdem_cli.laws import hooke
from pcdem_cli.laws.contract import contact

MASS = 2640.0 * 4.0 / 3.0 * math.pi * 0.004**3  # 8 mm benchmark sphere (kg)
M_EFF = MASS / 2.0
NORMAL = (1.0, 0.0, 0.0)


def kin(*a):
    """The contract's Contact from the old positional arguments (u .. m_eff, ds, n)."""
    return contact(*a[:9], ds=a[9:12], n=a[12:15])


def _collide(params, v0=0.5, steps_per_contact=20000):
    """Head-on collision of two spheres in the relative coordinate; returns v_out / v_in."""
    k_n = params[hooke.PARAMS.index("k_n")]
    omega0 = math.sqrt(k_n / M_EFF)
    dt = math.pi / omega0 / steps_per_contact
    hist = np.zeros(len(hooke.HISTORY))
    u, v = 0.0, v0  # v = du/dt, approaching
    for _ in range(10 * steps_per_contact):
        u += v * dt
        if u <= 0.0 and v < 0.0:
            return -v / v0
        fn = hooke.force(
            kin(u, v, dt, 0.004, 0.0, 0.004, 0.0, False, M_EFF, 0.0, 0.0, 0.0, *NORMAL),
            params,
            hist,
        )[0]
        v -= fn / M_EFF * dt
    raise AssertionError("the spheres never separated")


@pytest.mark.parametrize("e", [0.2, 0.5, 0.9])
def test_unclipped_restitution_matches_damped_oscillator(e):
    params = hooke.pack(ContactConfig(law="hooke", hooke=hooke.Params(restitution=e)))
    params[hooke.PARAMS.index("clip_attractive")] = 0.0
    zeta = hooke.damping_factor(e)
    analytic = math.exp(-math.pi * zeta / math.sqrt(1.0 - zeta**2))
    assert analytic == pytest.approx(e, rel=1e-12)
    assert _collide(params) == pytest.approx(analytic, rel=2e-3)


def _clipped_restitution_analytic(e):
    """Rebound speed when the total force k·u + c·u̇ first reaches zero (it then stays clipped)."""
    zeta = hooke.damping_factor(e)
    w0 = 1.0
    wd = w0 * math.sqrt(1.0 - zeta**2)

    def u(t):
        return math.exp(-zeta * w0 * t) * math.sin(wd * t) / wd

    def udot(t):
        return math.exp(-zeta * w0 * t) * (math.cos(wd * t) - zeta * w0 / wd * math.sin(wd * t))

    t_star = brentq(
        lambda t: w0**2 * u(t) + 2 * zeta * w0 * udot(t), 0.5 * math.pi / wd, math.pi / wd
    )
    return -udot(t_star)


def test_clipped_restitution_analytic_and_at_the_benchmark_step():
    """Continuous-time clipped restitution is 0.550; at the benchmark's dt = 1e-5 s (about 60
    steps per contact) the time discretisation lifts it to the ≈ 0.554 the reference codes report.
    """
    params = hooke.pack(ContactConfig(law="hooke"))
    expected = _clipped_restitution_analytic(0.5)
    assert expected == pytest.approx(0.5503, abs=5e-4)
    assert _collide(params) == pytest.approx(expected, rel=2e-3)
    omega0 = math.sqrt(params[hooke.PARAMS.index("k_n")] / M_EFF)
    steps_at_benchmark_dt = round(math.pi / omega0 / 1.0e-5)
    e_benchmark = _collide(params, steps_per_contact=steps_at_benchmark_dt)
    assert e_benchmark == pytest.approx(0.554, abs=3e-3)


def test_normal_force_never_attractive_and_gap_forgets():
    params = hooke.pack(ContactConfig(law="hooke"))
    hist = np.zeros(len(hooke.HISTORY))
    fn = hooke.force(
        kin(1e-5, -10.0, 1e-5, 0.004, 0, 0.004, 0, False, M_EFF, 0, 0, 0, *NORMAL), params, hist
    )[0]
    assert fn == 0.0 and hist[0] == 1.0
    out = hooke.force(
        kin(-1e-6, 0.0, 1e-5, 0.004, 0, 0.004, 0, False, M_EFF, 0, 0, 0, *NORMAL), params, hist
    )
    assert out == (0.0, 0.0, 0.0, 0.0) and not hist.any()
    assert hooke.reach(0.0, 0.0, params) == 0.0


def test_block_on_plane_stick_then_slip():
    """Constant normal load, imposed sliding: F_t = -min(k_t·s, μ·F_n) along the slip."""
    cfg = ContactConfig(law="hooke")
    params = hooke.pack(cfg)
    k_n, k_t, mu = cfg.hooke.stiffness_N_per_m, params[3], cfg.hooke.friction
    u = 1e-4
    hist = np.zeros(len(hooke.HISTORY))
    ds = 1e-7
    for step in range(1, 200):
        fn, fx, fy, fz = hooke.force(
            kin(u, 0.0, 1e-5, 0.004, 0, 0.004, 0, True, MASS, 0.0, ds, 0.0, 0.0, 0.0, 1.0),
            params,
            hist,
        )
        assert fn == pytest.approx(k_n * u)
        assert fy == pytest.approx(-min(k_t * ds * step, mu * k_n * u), rel=1e-12)
        assert fx == 0.0 and fz == 0.0
    # Reversing the slip unloads the spring elastically from the Coulomb limit.
    fy_before = fy
    _, _, fy, _ = hooke.force(
        kin(u, 0.0, 1e-5, 0.004, 0, 0.004, 0, True, MASS, 0.0, -ds, 0.0, 0.0, 0.0, 1.0),
        params,
        hist,
    )
    assert fy == pytest.approx(fy_before + k_t * ds)


def test_tangential_spring_follows_a_rotating_normal():
    params = hooke.pack(ContactConfig(law="hooke"))
    hist = np.zeros(len(hooke.HISTORY))
    hooke.force(
        kin(1e-4, 0.0, 1e-5, 0.004, 0, 0.004, 0, False, M_EFF, 0.0, 1e-7, 0.0, 1.0, 0.0, 0.0),
        params,
        hist,
    )
    magnitude = math.hypot(*hist[1:])
    # The pair rotates by 30 degrees about z: the old force must be brought into the new plane.
    a = math.radians(30.0)
    n = (math.cos(a), math.sin(a), 0.0)
    _, fx, fy, fz = hooke.force(
        kin(1e-4, 0.0, 1e-5, 0.004, 0, 0.004, 0, False, M_EFF, 0.0, 0.0, 0.0, *n), params, hist
    )
    assert fx * n[0] + fy * n[1] + fz * n[2] == pytest.approx(0.0, abs=1e-15)
    assert math.hypot(fx, fy, fz) == pytest.approx(magnitude, rel=1e-12)


def test_py_func_agrees_with_compiled():
    params = hooke.pack(ContactConfig(law="hooke"))
    args = (2e-5, 0.3, 1e-5, 0.004, 0.0, 0.004, 0.0, False, M_EFF, 1e-7, 0.0, 0.0, 0.0, 0.0, 1.0)
    a = hooke.force(kin(*args), params, np.zeros(4))
    b = hooke.force.py_func(kin(*args), params, np.zeros(4))
    assert a == pytest.approx(b, rel=1e-14)
