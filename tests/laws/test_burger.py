"""Burger state machine: phases, continuity across every phase change, dissipation ≥ 0, cores,
breakage, and the paper's contrast with Kelvin-Voigt after load removal."""

import numpy as np
import pytest

from pcdem_cli.config.contact import ContactConfig
from pcdem_cli.laws import burger
from pcdem_cli.laws.burger import CORE, LOAD, STRICTION, TENSION, UNLOAD
from pcdem_cli.laws.contract import contact
from pcdem_cli.laws.driver import Pair, linear_ramps, run_force_history, run_overlap_history

PAIR = Pair(4e-3, 0.3e-3, 4e-3, 0.3e-3)
U_CMAX = 0.6e-3
SPEED = 20e-3 / 60.0  # the press speed, 20 mm/min


def kin(*a):
    """The contract's Contact from the old positional arguments (u .. m_eff, ds, n)."""
    return contact(*a[:9], ds=a[9:12], n=a[12:15])


def _run(points, dt=1e-3, **burger_params):
    cfg = ContactConfig(burger=burger_params) if burger_params else ContactConfig()
    t, u = linear_ramps(points, dt)
    return cfg, run_overlap_history(cfg, PAIR, t, u)


def _cycle(u_max, u_min, alpha=0.3, psi=0.5, beta=0.8, dt=1e-3):
    down = u_max / SPEED
    back = (u_max - u_min) / SPEED
    return _run(
        [(0.0, 0.0), (down, u_max), (down + back, u_min)], dt, alpha=alpha, psi=psi, beta=beta
    )


def _max_jump_ratio(rec):
    """Largest |ΔF| between samples relative to the largest ΔF inside a single phase."""
    df = np.abs(np.diff(rec.force_N))
    state = rec.state["state"]
    same = state[1:] == state[:-1]
    changed = ~same & (state[1:] != 0) & (state[:-1] != 0)
    return df[changed].max() / df[same].max() if changed.any() else 0.0


def test_full_cycle_visits_every_paste_phase_without_force_jumps():
    _, rec = _cycle(0.4e-3, -0.4e-3, alpha=0.3, psi=0.2, beta=0.8 * 1.5)
    phases = set(rec.state["state"])
    assert {LOAD, UNLOAD, TENSION, STRICTION} <= phases
    assert _max_jump_ratio(rec) < 1.5


def test_unloading_line_reaches_the_axis_at_one_minus_alpha_umax():
    _, rec = _cycle(0.4e-3, 0.0, alpha=0.3)
    u, f, s = rec.overlap_m, rec.force_N, rec.state["state"]
    unload = s == UNLOAD
    b = np.argmax(u)
    slope = f[b] / (0.3 * u[b])
    assert f[unload] == pytest.approx(slope * (u[unload] - 0.7 * u[b]), rel=1e-9, abs=1e-15)
    first_tension = np.argmax(s == TENSION)
    assert rec.state["u_b"][first_tension] == pytest.approx(0.7 * u[b], rel=1e-12)


def test_alpha_zero_printed_line_drops_the_force_at_once():
    """α = 0 without elastic recovery (the printed law): nothing is recovered; on the first
    retreating step the force leaves the loading branch and the tensile element starts from
    zero at u_max (vertical BC)."""
    down = 0.4e-3 / SPEED
    _, rec = _run(
        [(0.0, 0.0), (down, 0.4e-3), (down + 0.1e-3 / SPEED, 0.3e-3)],
        1e-3,
        alpha=0.0,
        elastic_recovery=False,
    )
    b = np.argmax(rec.overlap_m)
    assert rec.force_N[b] > 0 and rec.force_N[b + 1] < 0
    step_force = burger.pack(ContactConfig())[burger.B_KM]  # bounded by k_m·Δu of one step
    assert abs(rec.force_N[b + 1]) < step_force * rec.volume_m3[b] * SPEED * 1e-3 * 1.01


def test_alpha_zero_elastic_recovery_unloads_along_the_maxwell_spring():
    """α = 0 with elastic recovery (default): the line from B ends at u_max - F_B/k_m, k_m the
    Maxwell stiffness V_u(u_max)·K·B_k,mn, so the first retreating step lowers the force by
    k_m·Δu instead of dropping all of it."""
    _, rec = _cycle(0.4e-3, 0.3e-3, alpha=0.0)
    u, f, s = rec.overlap_m, rec.force_N, rec.state["state"]
    b = np.argmax(u)
    k_m = burger.pack(ContactConfig())[burger.B_KM] * burger.paste_overlap_volume(
        u[b], PAIR.core_radius_i_m, PAIR.paste_i_m, PAIR.core_radius_j_m, PAIR.paste_j_m, False
    )
    u_c = u[b] - f[b] / k_m
    unload = s == UNLOAD
    assert unload.sum() > 3
    assert f[unload] == pytest.approx(k_m * (u[unload] - u_c), rel=1e-9, abs=1e-15)
    first_tension = np.argmax(s == TENSION)
    assert rec.state["u_b"][first_tension] == pytest.approx(u_c, rel=1e-12)
    assert f[b + 1] == pytest.approx(f[b] - k_m * (u[b] - u[b + 1]), rel=1e-9)


def test_tension_peak_is_psi_fc_max_then_striction_to_u_beta_then_broken():
    # Fast separation so the tensile element reaches F_t,max before the overlap is used up.
    cfg, rec = _run(
        [(0.0, 0.0), (1.2, 0.4e-3), (1.3, -0.6e-3)], 1e-4, alpha=0.0, psi=0.5, beta=1.333
    )
    s, f, u = rec.state["state"], rec.force_N, rec.overlap_m
    f_c_max = f[s == LOAD].max()
    assert f.min() == pytest.approx(-0.5 * f_c_max, rel=1e-12)
    stri = s == STRICTION
    u_b = rec.state["u_b"][stri][0]
    u_beta = u_b * (0.8 - 1.333) / 0.8
    assert u_beta < 0.0  # β > 0.8: the meniscus survives into the gap
    d = np.argmax(stri)
    line = f[d] * (u[stri] - u_beta) / (u[d] - u_beta)
    assert f[stri] == pytest.approx(line, rel=1e-9)
    broken = np.flatnonzero((s == 0) & (np.arange(len(s)) > d))[0]
    assert u[broken] <= u_beta < u[broken - 1]
    assert f[broken] == 0.0
    assert -u_beta <= burger.reach(0.3e-3, 0.3e-3, burger.pack(cfg))


def test_reloading_climbs_the_unloading_line_and_resumes_the_element():
    _, rec = _run([(0, 0), (1.2, 0.4e-3), (1.5, 0.3e-3), (1.8, 0.4e-3), (2.4, 0.5e-3)], alpha=0.5)
    s = rec.state["state"]
    assert UNLOAD in set(s)
    assert s[-1] == LOAD
    assert _max_jump_ratio(rec) < 1.5
    # Back at u_max the force is the one the element had there (no jump, no lost force).
    b = np.argmax(rec.overlap_m[: len(s) // 2])
    k = np.flatnonzero(np.isclose(rec.overlap_m, rec.overlap_m[b], rtol=0, atol=1e-12))
    assert rec.force_N[k[-1]] == pytest.approx(rec.force_N[b], rel=1e-3)


def test_cores_eq17_elastic_and_back_onto_the_paste_unloading():
    cfg, rec = _run([(0, 0), (2.0, 0.62e-3), (2.1, 0.5e-3)], 1e-4, alpha=0.3)
    s, f, u = rec.state["state"], rec.force_N, rec.overlap_m
    core = s == CORE
    assert core.any()
    f_core = rec.state["f_core"][core][0]
    k_in = cfg.core.stiffness_N_per_m
    assert f[core] == pytest.approx(f_core + k_in * (u[core] - U_CMAX), rel=1e-12)
    after = np.flatnonzero(~core & (np.arange(len(s)) > np.flatnonzero(core)[-1]))[0]
    assert s[after] == UNLOAD and rec.state["u_max"][after] == pytest.approx(U_CMAX)
    assert f[after] <= f_core


@pytest.mark.parametrize(
    "points",
    [
        [(0, 0), (1.2, 0.4e-3), (2.4, 0.0), (3.6, 0.4e-3), (4.8, 0.0)],
        [(0, 0), (1.2, 0.4e-3), (1.5, 0.35e-3), (1.8, 0.4e-3), (2.2, 0.2e-3), (2.6, 0.4e-3)],
        [(0, 0), (1.9, 0.62e-3), (2.4, 0.2e-3), (3.0, 0.62e-3)],
    ],
)
@pytest.mark.parametrize("alpha", [0.0, 0.4])
def test_no_energy_created_on_a_closed_cycle(points, alpha):
    _, rec = _run(points, 1e-3, alpha=alpha, psi=0.5, beta=1.0)
    assert rec.overlap_m[-1] == pytest.approx(
        rec.overlap_m[0] if points[-1][1] == 0 else points[-1][1]
    )
    work = np.sum(0.5 * (rec.force_N[1:] + rec.force_N[:-1]) * np.diff(rec.overlap_m))
    assert work >= 0.0


def test_kelvin_voigt_recovers_everything_burger_keeps_a_permanent_overlap():
    """Paper §4.3.1: load, hold, remove the load. KV creeps back to zero overlap through its
    dashpot; the Burger law recovers its elastic part α·u_max at once and keeps the rest."""
    t = np.arange(0.0, 8.0 + 1e-9, 2e-3)
    f = np.where(t <= 2.0, 1.0e-3, 0.0)
    kv = run_force_history(ContactConfig(law="kelvin_voigt"), PAIR, t, f)
    bu = run_force_history(ContactConfig(burger={"alpha": 0.3}), PAIR, t, f)
    k_removed = np.searchsorted(t, 2.0, side="right")
    u_kv, u_bu = kv.overlap_m, bu.overlap_m
    # KV: no instantaneous recovery, then a slow, complete one.
    assert u_kv[k_removed] > 0.95 * u_kv[k_removed - 1]
    assert u_kv[-1] < 0.02 * u_kv[k_removed - 1]
    # Burger: instantaneous drop to (1 - α)·u_max, then nothing more.
    u_max = u_bu[k_removed - 1]
    assert u_bu[k_removed] == pytest.approx(0.7 * u_max, rel=1e-6)
    assert u_bu[-1] == pytest.approx(0.7 * u_max, rel=1e-6)


def test_py_func_matches_compiled():
    cfg = ContactConfig()
    params = burger.pack(cfg)
    us = np.linspace(0, 0.45e-3, 50).tolist() + np.linspace(0.45e-3, -0.1e-3, 50).tolist()
    h1 = np.zeros(len(burger.HISTORY))
    h2 = np.zeros(len(burger.HISTORY))
    for u in us:
        args = (u, 0.0, 1e-2, 4e-3, 3e-4, 4e-3, 3e-4, False, 1e-3, 1e-7, 0, 0, 0, 0, 1.0)
        a = burger.force(kin(*args), params, h1)
        b = burger.force.py_func(kin(*args), params, h2)
        assert a == pytest.approx(b, rel=1e-12, abs=1e-300)
