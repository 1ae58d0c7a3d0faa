"""The effects library, each against its closed form: yield (rate independent, opposite to
the motion), shear thinning (force ∝ rate^n), the meniscus (Willett's closed form), the paste
on the mould (walls only), rolling resistance (k_r·θ up to μ_r·R*·|F_n|), the squeeze film
(Reynolds' pressure integrated over the film), the plastic film (the yield stress's pressure
integrated likewise), and what every effect declares about itself."""

import math

import numpy as np
import pytest
from scipy.integrate import quad

from pcdem_cli.config.contact import ContactConfig
from pcdem_cli.laws.contract import contact
from pcdem_cli.laws.effects import (
    capillary,
    chain,
    film_yield,
    layer_bearing,
    lubrication,
    paste_yield,
    registry,
    rolling_resistance,
    shear_thinning,
    wall_adhesion,
    wall_friction,
)
from pcdem_cli.laws.geometry import paste_overlap_volume

R, T = 5e-3, 1e-3  # core radius, paste thickness (m)
U = 1.5e-3  # layer overlap (m)
NO_SPIN = (0.0, 0.0, 0.0)  # relative angular velocity, or torque so far
ZERO = (0.0,) * 7  # the forces and torque of a law that gives none


def added(effect, params, u=U, u_dot=1e-3, wall=False):
    """Normal force the effect adds to a law force of zero."""
    c = contact(u, u_dot, 1e-4, R, T, R, T, wall)
    row, hist = np.array(params, dtype=float), np.zeros(len(effect.HISTORY))
    fn, *_ = effect.apply(c, ZERO, row, hist)
    return fn


UNCAPPED = math.inf  # a yield effect's packed cap ω² when none is set
NO_BRIDGE = 0.0  # a film effect's packed bridge volume when its film ends at the layers


def _yield_path(speeds, dt=1e-4, params=(2e5, 1e-5, UNCAPPED), u=U):
    """paste_yield forces along a path of prescribed approach speeds (one per step)."""
    hist = np.zeros(1)
    row = np.array(params)
    out = []
    for u_dot in speeds:
        fn, *_ = paste_yield.apply(contact(u, u_dot, dt, R, T, R, T), ZERO, row, hist)
        out.append(fn)
    return np.array(out), hist


def test_paste_yield_builds_over_delta_then_holds_the_yield_force_at_any_speed():
    limit = 2e5 * paste_overlap_volume(U, R, T, R, T, False)
    for speed in (1e-3, 1e-2, 1e-1):  # travel per step 1e-7 .. 1e-5 m
        steps = int(round(3e-5 / (speed * 1e-4)))  # 3 δ of approach
        f, _ = _yield_path([speed] * steps)
        # elastic: k_y·Δu with k_y = Y·V_u/δ, until the yield force
        assert f[0] == pytest.approx(min(limit * speed * 1e-4 / 1e-5, limit), rel=1e-12)
        assert f[-1] == pytest.approx(limit, rel=1e-12)  # rate independent
        assert f.max() <= limit * (1 + 1e-12)
        g, _ = _yield_path([-speed] * steps)  # separating: it holds the spheres together
        assert g[-1] == pytest.approx(-limit, rel=1e-12)


def test_paste_yield_reverses_over_two_delta_and_resets_when_apart():
    limit = 2e5 * paste_overlap_volume(U, R, T, R, T, False)
    speed, dt = 1e-3, 1e-4  # 0.1 µm per step, δ = 10 µm
    f, hist = _yield_path([speed] * 200 + [-speed] * 300)
    assert f[199] == pytest.approx(limit)
    # after the reversal the force falls linearly by 2·limit over 2δ = 200 steps
    assert f[199 + 100] == pytest.approx(0.0, abs=1e-9 * limit)
    assert f[199 + 200] == pytest.approx(-limit, rel=1e-9)
    assert np.all(np.diff(f[200:400]) < 0)
    out = paste_yield.apply(contact(-1e-4, speed, dt, R, T, R, T), ZERO,
                            np.array([2e5, 1e-5, UNCAPPED]),
                            hist)
    assert out[0] == 0.0 and hist[0] == 0.0  # layers apart: no bridge, nothing stored


def test_paste_yield_spring_is_capped_at_m_eff_omega_squared_whatever_the_step():
    """k_y = min(Y·V_u/δ, m_eff·ω²): a light pair gets the cap, a heavy one Y and δ as written,
    and neither depends on the step."""
    limit = 2e5 * paste_overlap_volume(U, R, T, R, T, False)
    omega2, speed = 1e4, 1e-6
    for dt in (1e-3, 1e-4):
        light = contact(U, speed, dt, R, T, R, T, m_eff=1e-6)  # cap 1e-2 N/m
        fn, *_ = paste_yield.apply(light, ZERO, np.array([2e5, 1e-5, omega2]), np.zeros(1))
        assert 1e-6 * omega2 < limit / 1e-5
        assert fn == pytest.approx(1e-6 * omega2 * speed * dt, rel=1e-12)
        heavy = contact(U, speed, dt, R, T, R, T, m_eff=1.0)  # cap 1e4 N/m, above Y·V_u/δ
        fn, *_ = paste_yield.apply(heavy, ZERO, np.array([2e5, 1e-5, omega2]), np.zeros(1))
        assert fn == pytest.approx(limit / 1e-5 * speed * dt, rel=1e-12)


@pytest.mark.parametrize("omega2", [UNCAPPED, 2e5])
def test_paste_yield_force_follows_the_path_not_the_step(omega2):
    """The return mapping at three step sizes along the same path (approach 30 µm, reverse
    15 µm, approach 5 µm): the same force at every common time, capped (the cap binds: the
    force builds over Y·V_u/(m_eff·ω²) = 35 µm, not δ) or not."""
    row = np.array([2e5, 1e-5, omega2])
    legs = ((3e-5, 1.0), (1.5e-5, -1.0), (5e-6, 1.0))  # (travel, direction)
    speed, forces = 1e-3, {}
    for dt in (1e-4, 5e-5, 2.5e-5):
        hist, out = np.zeros(1), []
        for travel, sign in legs:
            for _ in range(int(round(travel / (speed * dt)))):
                c = contact(U, sign * speed, dt, R, T, R, T, m_eff=1.0)
                out.append(paste_yield.apply(c, ZERO, row, hist)[0])
        forces[dt] = np.array(out)
    coarse = forces[1e-4]
    for dt, f in forces.items():
        every = int(round(1e-4 / dt))
        np.testing.assert_allclose(f[every - 1::every], coarse, rtol=1e-9,
                                   atol=1e-12 * np.abs(coarse).max())
    assert np.ptp(coarse) > 0.0


def test_paste_yield_base_is_scaled_by_K_like_table_2():
    fields = {"paste_yield": {"yield_base_N_per_m3": 6.2e4}}
    row_1 = registry.pack_effects(ContactConfig(scaling_K=1.0, effects=fields).effects)
    row_k = registry.pack_effects(ContactConfig(scaling_K=1e5, effects=fields).effects, 1e5)
    changed = np.flatnonzero(row_1 != row_k)
    assert changed.size == 1  # Y only: δ is a length, the same in both pastes
    assert row_k[changed[0]] == pytest.approx(6.2e9, rel=1e-12)


def test_shear_thinning_grows_as_the_rate_to_the_power_n():
    v_u = paste_overlap_volume(U, R, T, R, T, False)
    ref = shear_thinning.REFERENCE_SPEED_M_PER_S
    assert added(shear_thinning, [3e5, 0.4], u_dot=ref) == pytest.approx(3e5 * v_u, rel=1e-12)
    slow, fast = (added(shear_thinning, [3e5, 0.4], u_dot=v) for v in (1e-4, 1e-2))
    assert fast / slow == pytest.approx(100.0**0.4, rel=1e-12)
    assert added(shear_thinning, [3e5, 0.4], u_dot=-1e-2) == pytest.approx(-fast)
    # n = 1 is a Newtonian dashpot of coefficient B V_u / v_ref
    assert added(shear_thinning, [3e5, 1.0], u_dot=2e-3) == pytest.approx(
        3e5 * v_u * 2e-3 / ref, rel=1e-12)


VOLUME = 1.0e-8  # a 10 µL bridge (m³)


def willett(separation, radius, volume, gamma):
    """Willett et al. (2000), equal spheres, written out here from the paper."""
    s = 0.5 * separation * math.sqrt(radius / volume)
    return 2.0 * math.pi * radius * gamma / (1.0 + 2.1 * s + 10.0 * s * s)


def bridge(u, hist=None, gamma=0.072, volume=VOLUME, angle=0.0, r_j=R, t_j=T, wall=False):
    """The meniscus's normal force at layer overlap u (a wall: r_j = t_j = 0, as the engine
    builds its contact)."""
    c = contact(u, 1e-3, 1e-4, R, T, r_j, t_j, wall)
    hist = np.zeros(1) if hist is None else hist
    fn, *_ = capillary.apply(c, ZERO, np.array([gamma, volume, angle]), hist)
    return fn


def test_capillary_is_willetts_meniscus_whatever_the_motion():
    gamma = 0.072
    # two equal cores: R = 2R* = R; the separation is the core gap, 2T − U
    for u_dot in (-1e-2, 0.0, 1e-2):
        assert added(capillary, [gamma, VOLUME, 0.0], u_dot=u_dot) == pytest.approx(
            -willett(2.0 * T - U, R, VOLUME, gamma), rel=1e-12)
    # at core contact the Laplace-Young limit of a small bridge, 2πRγ (Derjaguin's 4πR*γ)
    assert added(capillary, [gamma, VOLUME, 0.0], u=2.0 * T + 1e-5) == pytest.approx(
        -2.0 * math.pi * R * gamma, rel=1e-12)
    # a sphere on a wall: the equal-sphere form at R = 2R_i
    assert bridge(T - 2e-4, gamma=gamma, r_j=0.0, t_j=0.0, wall=True) == pytest.approx(
        -willett(2e-4, 2.0 * R, VOLUME, gamma), rel=1e-12)
    assert added(capillary, [gamma, VOLUME, 0.0], u=-1e-5) == 0.0


def test_capillary_unequal_cores_use_their_harmonic_mean():
    gamma, r_j = 0.05, 2.0 * R
    assert bridge(2.0 * T, gamma=gamma, r_j=r_j) == pytest.approx(
        -2.0 * math.pi * (2.0 * R * r_j / (R + r_j)) * gamma, rel=1e-12)


def test_capillary_volume_defaults_to_the_paste_overlapped_at_core_contact():
    volume = paste_overlap_volume(2.0 * T, R, T, R, T, False)
    assert added(capillary, [0.07, 0.0, 0.0]) == pytest.approx(
        -willett(2.0 * T - U, R, volume, 0.07), rel=1e-12)


def test_capillary_bridge_ruptures_at_lians_distance_and_reforms_at_the_next_touch():
    volume = 1e-9  # 1 µL: the rupture (1 mm, 1.3 mm) comes before the layers part (2T = 2 mm)
    for angle in (0.0, 0.6):
        rupture = (1.0 + 0.5 * angle) * volume ** (1.0 / 3.0)  # Lian et al. (1993)
        hist = np.zeros(1)
        # separating: 2T − u grows past the rupture distance (u > 0: the layers still touch)
        assert bridge(2.0 * T - 0.99 * rupture, hist, volume=volume, angle=angle) < 0.0
        assert bridge(2.0 * T - 1.01 * rupture, hist, volume=volume, angle=angle) == 0.0
        assert hist[0] == 1.0
        # approaching again without the layers parting: still broken
        assert bridge(2.0 * T - 0.5 * rupture, hist, volume=volume, angle=angle) == 0.0
        # the layers part, then touch: a new bridge
        assert bridge(-1e-6, hist, volume=volume, angle=angle) == 0.0 and hist[0] == 0.0
        assert bridge(2.0 * T - 0.5 * rupture, hist, volume=volume, angle=angle) == pytest.approx(
            -willett(0.5 * rupture, R, volume, 0.072), rel=1e-12)


def test_capillary_contact_angle_is_refused_at_a_right_angle_or_beyond():
    with pytest.raises(ValueError):
        capillary.Params(surface_tension_N_per_m=0.07, contact_angle_rad=0.5 * math.pi)


def test_willetts_steepest_slope_is_the_one_the_step_uses():
    s = np.linspace(0.0, 1.0, 200_001)
    slope = (2.1 + 20.0 * s) / (1.0 + 2.1 * s + 10.0 * s * s) ** 2
    assert capillary.WILLETT_STEEPEST == pytest.approx(slope.max(), rel=2e-3)
    assert capillary.WILLETT_STEEPEST >= slope.max()  # a bound, never below


def test_every_effect_declares_its_signature_and_where_it_applies():
    for effect in registry.EFFECTS:
        assert set(effect.SIGNATURE) == {"rate", "phase", "range", "mix"}, effect.NAME
        assert set(effect.APPLIES_TO) <= {"two_sphere", "specimen"}
        assert effect.APPLIES_TO or effect.NOT_A_CANDIDATE, effect.NAME  # tried, or why not
        assert len(effect.pack(effect.Params.model_validate(
            _example(effect)))) == len(effect.PARAMS)


def _example(effect) -> dict:
    required = [n for n, f in effect.Params.model_fields.items() if f.is_required()]
    return {n: 1.0 for n in required}


def _slide(params, steps, ds, wall=True, normal=(0.0, 0.0, 1.0)):
    hist = np.zeros(3)
    out = None
    for _ in range(steps):
        c = contact(U, 0.0, 1e-4, R, T, 0.0 if wall else R, 0.0 if wall else T, wall, ds=ds,
                    n=normal)
        out = wall_adhesion.apply(c, ZERO, np.array(params), hist)
    return out, hist


def test_wall_adhesion_acts_at_walls_only_against_the_sliding():
    params = [4e5, 1e5, 1e-5]
    v_u = paste_overlap_volume(U, R, T, 0.0, 0.0, True)
    for step in (1e-7, 1e-6, 1e-5):  # sliding speed 1 mm/s to 10 cm/s at dt = 1e-4 s
        ds = np.array([0.6, -0.8, 0.0]) * step
        first, _ = _slide(params, 1, ds)
        # elastic at first: k_s·|Δs| with k_s = S·V_u/δ
        assert np.linalg.norm(first[1:4]) == pytest.approx(min(4e5 * v_u * step / 1e-5,
                                                               4e5 * v_u), rel=1e-9)
        out, _ = _slide(params, int(3e-5 / step), ds)  # 3 δ of sliding
        assert out[0] == pytest.approx(-1e5 * v_u, rel=1e-12)  # adhesion pulls onto the wall
        shear = np.array(out[1:4])
        assert out[4:] == NO_SPIN  # no torque
        assert np.linalg.norm(shear) == pytest.approx(4e5 * v_u, rel=1e-9)  # rate independent
        assert shear @ ds == pytest.approx(-np.linalg.norm(shear) * np.linalg.norm(ds))
    pair, _ = _slide(params, 5, np.array([3e-7, -4e-7, 0.0]), wall=False)
    assert pair == (0.0,) * 7


def _rub(mu, steps, ds, law=(2.0, 0.7, -0.3, 0.0, 0.0, 0.0, 0.0), wall=True, n=(0.0, 0.0, 1.0),
         hist=None):
    """wall_friction's forces after ``steps`` steps of sliding ``ds`` under the forces ``law``
    of everything before it in the chain."""
    hist = np.zeros(3) if hist is None else hist
    row = np.array(wall_friction.pack(wall_friction.Params(friction_coefficient=mu)))
    out = None
    for _ in range(steps):
        c = contact(U, 0.0, 1e-4, R, T, 0.0 if wall else R, 0.0 if wall else T, wall, ds=ds,
                    n=n)
        out = wall_friction.apply(c, law, row, hist)
    return out, hist


def test_wall_friction_replaces_the_walls_shear_by_coulomb_on_the_normal_force():
    """At a wall the tangential force before it (the law's and the paste's) is replaced: an
    elastic spring μ_w·N/δ, then sliding at μ_w·N against the motion, whatever the speed."""
    mu, n_force, delta = 0.2, 2.0, 1e-5
    for step in (1e-7, 1e-6, 1e-5):  # 1 mm/s to 10 cm/s at dt = 1e-4 s
        ds = np.array([0.6, -0.8, 0.0]) * step
        first, _ = _rub(mu, 1, ds)
        assert np.linalg.norm(first[1:4]) == pytest.approx(
            min(mu * n_force * step / delta, mu * n_force), rel=1e-12)
        out, _ = _rub(mu, int(3e-5 / step), ds)  # 3 δ of sliding
        assert out[0] == 2.0 and out[4:] == NO_SPIN  # the normal force and torque untouched
        shear = np.array(out[1:4])
        assert np.linalg.norm(shear) == pytest.approx(mu * n_force, rel=1e-12)
        assert shear @ ds == pytest.approx(-np.linalg.norm(shear) * np.linalg.norm(ds))
    # a frictionless mould: no shear at all, whatever came before
    assert _rub(0.0, 5, np.array([1e-6, 0.0, 0.0]))[0][1:4] == (0.0, 0.0, 0.0)
    # a wall that pulls (the films in tension) holds nothing by friction
    pulled = (-0.5, 0.7, -0.3, 0.0, 0.0, 0.0, 0.0)
    assert _rub(0.3, 5, np.array([1e-6, 0.0, 0.0]), law=pulled)[0][1:4] == (0.0, 0.0, 0.0)
    # pair contacts are untouched
    law = (2.0, 0.7, -0.3, 0.0, 0.1, 0.2, 0.3)
    assert _rub(0.2, 5, np.array([1e-6, 0.0, 0.0]), law=law, wall=False)[0] == law


def test_wall_friction_turns_with_the_contact_and_resets_when_apart():
    ds = np.array([1e-6, 0.0, 0.0])
    _, hist = _rub(0.2, 40, ds)
    out, _ = _rub(0.2, 1, np.zeros(3), n=(1.0, 0.0, 0.0), hist=hist)  # stored along the normal
    assert out[1:4] == (0.0, 0.0, 0.0)
    _, hist = _rub(0.2, 40, ds)
    row = np.array(wall_friction.pack(wall_friction.Params(friction_coefficient=0.2)))
    wall_friction.apply(contact(-1e-4, 0.0, 1e-4, R, T, 0.0, 0.0, True), ZERO, row, hist)
    assert list(hist) == [0.0, 0.0, 0.0]


def test_wall_friction_in_the_chain_takes_the_paste_shear_off_the_wall_only():
    """Through the compiled chain: layer_bearing's shear at a wall is replaced by μ_w·N, and a
    pair contact gets the same forces as without the mould's friction, bit for bit."""
    bearing = {"yield_stress_Pa": 5e3, "friction_coefficient": 0.3}
    plain = ContactConfig(effects={"layer_bearing": bearing}).effects
    oiled = ContactConfig(effects={"layer_bearing": bearing,
                                   "wall_friction": {"friction_coefficient": 0.1}}).effects

    def slide(effects, wall):
        row = registry.pack_effects(effects)
        hist = np.zeros(len(registry.history_names()))
        for _ in range(60):
            c = contact(U, 0.0, 1e-4, R, T, 0.0 if wall else R, 0.0 if wall else T, wall,
                        ds=(1e-6, 0.0, 0.0))
            out = chain.apply_effects(c, (0.4, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0), row, hist)
        return out

    assert slide(oiled, False) == slide(plain, False)
    walled = slide(oiled, True)
    assert walled[0] == slide(plain, True)[0]  # the normal force as before
    assert walled[1] == pytest.approx(-0.1 * walled[0], rel=1e-12)  # μ_w·N, not the paste's
    paste = 5e3 * layer_bearing.contact_disc_area(U, R + T, 0.0, True) + 0.3 * walled[0]
    assert slide(plain, True)[1] == pytest.approx(-paste, rel=1e-12)  # what it replaced


def test_every_effect_states_what_it_adds_to_the_stable_step():
    volume, radius = 2e-9, 2.5e-3
    expected = {  # (stiffness N/m, dashpot N·s/m), from each module's formula
        "normal_dashpot": {"coefficient_N_s_per_m": 3.0},
        "paste_yield": {"yield_base_N_per_m3": 1e10},
        "shear_thinning": {"coefficient_N_per_m3": 1e9, "exponent": 0.5},
        "capillary": {"surface_tension_N_per_m": 0.07},
        "wall_adhesion": {"shear_base_N_per_m3": 3e9},
        "lubrication": {"viscosity_Pa_s": 2.0, "min_gap_m": 4e-5},
        "film_yield": {"yield_stress_Pa": 40.0},
        "layer_bearing": {"yield_stress_Pa": 40.0},
        "herschel_bulkley": {"consistency_Pa_s_n": 2.0, "min_gap_m": 4e-5},
        "wall_friction": {"friction_coefficient": 0.2},
        "rolling_resistance": {"coefficient": 0.1, "tangential_stiffness_N_per_m": 2e3},
    }
    values = {"normal_dashpot": (0.0, 3.0),
              "paste_yield": (1e10 * volume / 1e-5, 0.0),  # before its cap m_eff·ω²
              "shear_thinning": (0.0, 0.5 * 1e9 * volume / 1e-3),
              "capillary": (math.pi * 2 * radius * 0.07 * capillary.WILLETT_STEEPEST
                            * math.sqrt(2 * radius / volume), 0.0),  # dF/dS at its steepest
              "wall_adhesion": (3e9 * volume / 1e-5, 0.0),
              "lubrication": (0.0, 6.0 * math.pi * 2.0 * radius**2 / 4e-5),  # at the cut-off
              "film_yield": (math.inf, 0.0),  # unbounded before its cap (the gap, not V_u)
              "layer_bearing": (math.inf, 0.0),  # likewise (the contact disc, not V_u)
              # its yield spring likewise; its Newtonian film at the cut-off, ending at 2R*
              "herschel_bulkley": (math.inf, 6.0 * math.pi * 2.0 * radius**2 / 4e-5
                                   * (1 - 4e-5 / (2 * radius)) ** 2),
              "wall_friction": (math.inf, 0.0),  # its spring follows N: the cap binds
              "rolling_resistance": (2.5 * 2e3, 0.0)}
    assert set(expected) == set(registry.effect_names())
    totals = {False: [0.0, 0.0], True: [0.0, 0.0]}  # the uncapped effects', the capped ones'
    for name, fields in expected.items():
        effect = registry.get_effect(name)
        got = effect.step_limits(effect.Params.model_validate(fields), volume, radius)
        assert got == pytest.approx(values[name], rel=1e-12), name
        total = totals[getattr(effect, "CAPPED", False)]
        total[0], total[1] = total[0] + got[0], total[1] + got[1]
    enabled = {n: registry.get_effect(n).Params.model_validate(f) for n, f in expected.items()}
    for capped, total in totals.items():
        assert registry.step_limits(enabled, volume, radius, capped=capped) == pytest.approx(
            tuple(total), rel=1e-12)
    assert {n for n in expected if getattr(registry.get_effect(n), "CAPPED", False)} == {
        "paste_yield", "film_yield", "layer_bearing", "herschel_bulkley", "wall_friction"}


def test_a_stage_caps_every_unset_yield_spring_at_its_frequency():
    enabled = {"paste_yield": paste_yield.Params(yield_base_N_per_m3=1e9),
               "film_yield": film_yield.Params(yield_stress_Pa=40.0,
                                               cap_frequency_rad_per_s=7.0),
               "capillary": capillary.Params(surface_tension_N_per_m=0.07)}
    capped = registry.with_frequency_caps(enabled, 300.0)
    assert capped["paste_yield"].cap_frequency_rad_per_s == 300.0
    assert capped["film_yield"].cap_frequency_rad_per_s == 7.0  # set by the user: kept
    assert capped["capillary"] is enabled["capillary"]
    assert paste_yield.pack(capped["paste_yield"])[2] == 300.0**2
    assert paste_yield.pack(enabled["paste_yield"])[2] == math.inf


# Rolling resistance: two equal spheres of outer radius R + T pressed with F_n, i rolling on j.
MU_R, K_T, F_N = 0.1, 1.0e3, 2.0
R_STAR = (R + T) / 2.0
K_R = K_T * R_STAR**2  # EPSD2, β = 1
LIMIT = MU_R * R_STAR * F_N


def roll(spin, steps, dt=1e-3, normal=(0.0, 0.0, 1.0), hist=None, wall=False,
         params=(MU_R, K_T, 1.0), fn=F_N):
    """Torques (steps, 3) on i for a constant relative angular velocity ``spin``."""
    hist = np.zeros(len(rolling_resistance.HISTORY)) if hist is None else hist
    row = np.array(params, dtype=float)
    out = []
    for _ in range(steps):
        c = contact(U, 0.0, dt, R, T, R, T, wall, n=normal, w=spin)
        f = rolling_resistance.apply(c, (fn, 0.3, 0.0, 0.0, *NO_SPIN), row, hist)
        assert f[:4] == (fn, 0.3, 0.0, 0.0)  # the forces pass through untouched
        out.append(f[4:])
    return np.array(out)


def test_rolling_torque_grows_as_k_r_theta_then_holds_at_mu_r_r_star_f_n():
    """Imposed rolling about y at 0.5 rad/s: M_y = -k_r·θ while below the limit, then the limit;
    rolling back unloads elastically from there (k_r again), up to the opposite limit."""
    dt, speed = 1e-3, 0.5
    hist = np.zeros(3)
    forward = roll((0.0, speed, 0.0), 400, dt, hist=hist)
    theta = speed * dt * np.arange(1, 401)
    np.testing.assert_allclose(forward[:, 1], -np.minimum(K_R * theta, LIMIT), rtol=1e-12)
    assert theta[-1] > 2.0 * LIMIT / K_R  # the limit was reached, and held
    np.testing.assert_array_equal(forward[:, [0, 2]], 0.0)
    back = roll((0.0, -speed, 0.0), 400, dt, hist=hist)
    np.testing.assert_allclose(back[:, 1], np.minimum(-LIMIT + K_R * theta, LIMIT), rtol=1e-12)


def test_rolling_torque_ignores_twist_and_turns_with_the_contact():
    # a spin about the normal is twisting, not rolling
    np.testing.assert_array_equal(roll((0.0, 0.0, 3.0), 10), 0.0)
    # a rigid turn of the contact normal, no relative rotation: the stored torque follows the
    # tangent plane and keeps its magnitude
    hist = np.zeros(3)
    m0 = roll((0.0, 0.2, 0.0), 20, hist=hist)[-1]
    angle = 0.3
    n = (np.sin(angle), 0.0, np.cos(angle))
    m1 = roll(NO_SPIN, 1, normal=n, hist=hist)[-1]
    assert np.linalg.norm(m1) == pytest.approx(np.linalg.norm(m0), rel=1e-12)
    assert m1 @ np.array(n) == pytest.approx(0.0, abs=1e-15)


def test_rolling_limit_uses_r_star_of_the_outer_radii_and_the_wall_radius():
    spin = (2.0, 0.0, 0.0)  # far past the limit in 100 steps
    pair = roll(spin, 100)[-1]
    assert pair[0] == pytest.approx(-LIMIT, rel=1e-12)
    wall = roll(spin, 100, wall=True)[-1]
    assert wall[0] == pytest.approx(-MU_R * (R + T) * F_N, rel=1e-12)  # R* = R_T,i
    # the limit acts on |F_n| (a cohesive contact in tension resists rolling too)
    assert roll(spin, 100, fn=-F_N)[-1][0] == pytest.approx(-LIMIT, rel=1e-12)
    # the stiffness factor scales k_r only
    soft = roll((0.0, 0.5, 0.0), 3, params=(MU_R, K_T, 0.25))
    np.testing.assert_allclose(soft[:, 1], -0.25 * K_R * 0.5e-3 * np.arange(1, 4), rtol=1e-12)


def test_zero_rolling_coefficient_gives_no_torque():
    np.testing.assert_array_equal(roll((1.0, 2.0, 0.0), 50, params=(0.0, K_T, 1.0)), 0.0)


def test_the_chain_returns_the_rolling_torque():
    cfg = ContactConfig(law="hooke", effects={"rolling_resistance": {
        "coefficient": MU_R, "tangential_stiffness_N_per_m": K_T}})
    row = registry.pack_effects(cfg.effects)
    hist = np.zeros(len(registry.history_names()))
    c = contact(U, 0.0, 1e-3, R, T, R, T, w=(0.0, 0.5, 0.0))
    out = chain.apply_effects(c, (F_N, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0), row, hist)
    assert out == pytest.approx((F_N, 0.0, 0.0, 0.0, 0.0, -K_R * 0.5e-3, 0.0), rel=1e-12)
    assert registry.history_names()[-3:] == tuple(f"rolling_resistance.{s}" for s in
                                                  rolling_resistance.HISTORY)


# Squeeze film: two equal cores of radius R (R* = R/2) with layers T, core gap h = 2T − u.
def reynolds_force(h, h_edge, speed, mu, r_star):
    """Reynolds' thin-film pressure, p(s) = 6μv ∫ₛᵃ σ/h(σ)³ dσ with h(σ) = h + σ²/2R*,
    integrated over the film disc out to where the local gap reaches H (numerically)."""
    edge = math.sqrt(2.0 * r_star * (h_edge - h))

    def pressure(s):
        return 6.0 * mu * speed * quad(lambda x: x / (h + x * x / (2 * r_star)) ** 3, s, edge,
                                       epsabs=0.0, epsrel=1e-11)[0]

    return quad(lambda s: 2.0 * math.pi * s * pressure(s), 0.0, edge, epsabs=0.0,
                epsrel=1e-10, limit=200)[0]


@pytest.mark.parametrize("gap", [1e-4, 5e-4, 1.5e-3])
def test_squeeze_film_is_reynolds_pressure_over_the_paste_film(gap):
    mu, speed = 3.0, 2e-3
    got = added(lubrication, (mu, 1e-6, NO_BRIDGE), u=2 * T - gap, u_dot=speed)
    assert got == pytest.approx(reynolds_force(gap, 2 * T, speed, mu, R / 2), rel=1e-7)


def test_squeeze_film_tends_to_reynolds_6_pi_mu_r_star2_v_over_h_and_opposes_the_motion():
    mu, speed, gap = 3.0, 2e-3, 1e-6
    reynolds = 6.0 * math.pi * mu * (R / 2) ** 2 * speed / gap
    assert added(lubrication, (mu, 1e-7, NO_BRIDGE), u=2 * T - gap, u_dot=speed) == pytest.approx(
        reynolds * (1 - gap / (2 * T)) ** 2, rel=1e-12)
    assert added(lubrication, (mu, 1e-7, NO_BRIDGE), u=2 * T - gap, u_dot=speed) / reynolds > 0.998
    separating = added(lubrication, (mu, 1e-7, NO_BRIDGE), u=2 * T - gap, u_dot=-speed)
    assert separating == pytest.approx(-reynolds * (1 - gap / (2 * T)) ** 2, rel=1e-12)


def test_squeeze_film_is_cut_off_at_the_roughness_and_vanishes_as_the_layers_part():
    mu, speed, h_min = 3.0, 2e-3, 5e-5
    at_cut = added(lubrication, (mu, h_min, NO_BRIDGE), u=2 * T - h_min, u_dot=speed)
    for gap in (2e-5, 0.0, -1e-5):  # inside the roughness, at core contact, cores overlapping
        assert added(lubrication, (mu, h_min, NO_BRIDGE), u=2 * T - gap, u_dot=speed) == at_cut
    assert added(lubrication, (mu, h_min, NO_BRIDGE), u=1e-9, u_dot=speed) == pytest.approx(
        0.0, abs=1e-9)
    assert added(lubrication, (mu, h_min, NO_BRIDGE), u=-1e-4, u_dot=speed) == 0.0
    # at a wall: R* is the particle's radius and the film is its own layer
    c = contact(T - 2e-4, speed, 1e-4, R, T, 0.0, 0.0, True)  # the contract's wall: r_j = t_j = 0
    wall = lubrication.apply(c, ZERO, np.array([mu, 1e-6, NO_BRIDGE]), np.zeros(0))[0]
    assert wall == pytest.approx(reynolds_force(2e-4, T, speed, mu, R), rel=1e-7)


def test_squeeze_film_viscosity_is_in_the_pastes_own_unit_not_scaled_by_K():
    p = lubrication.Params(viscosity_Pa_s=2.0)
    assert registry.scaled(lubrication, p, 1e5) == p
    packed = registry.pack_effects({"lubrication": p}, scaling_K=1e5)
    assert 2.0 in packed and 2e5 not in packed


# Plastic film: |dp/ds| = 2τ_y/h(s) over the same film as the squeeze film.
def plastic_film_force(h, h_edge, tau, r_star):
    """p(s) = 2τ_y ∫ₛᵃ dσ/h(σ), integrated over the film disc (numerically)."""
    edge = math.sqrt(2.0 * r_star * (h_edge - h))

    def pressure(s):
        return 2.0 * tau * quad(lambda x: 1.0 / (h + x * x / (2 * r_star)), s, edge,
                                epsabs=0.0, epsrel=1e-11)[0]

    return quad(lambda s: 2.0 * math.pi * s * pressure(s), 0.0, edge, epsabs=0.0,
                epsrel=1e-10, limit=200)[0]


def _film_path(speeds, params=(40.0, 1e-5, UNCAPPED, NO_BRIDGE), u=U, dt=1e-4):
    hist = np.zeros(1)
    out = [film_yield.apply(contact(u, v, dt, R, T, R, T), ZERO, np.array(params), hist)[0]
           for v in speeds]
    return np.array(out)


@pytest.mark.parametrize("gap", [1e-5, 3e-4, 1.5e-3])
def test_film_yield_is_the_plastic_pressure_over_the_paste_film(gap):
    tau = 40.0
    limit = film_yield.film_limit(gap, 2 * T, R / 2, tau)
    assert limit == pytest.approx(plastic_film_force(gap, 2 * T, tau, R / 2), rel=1e-7)
    # 15 µm > δ: held
    forces = _film_path([1e-3] * 150, params=(tau, 1e-5, UNCAPPED, NO_BRIDGE), u=2 * T - gap)
    assert forces[-1] == pytest.approx(limit, rel=1e-12)


def test_film_yield_peaks_at_core_contact_and_vanishes_as_the_layers_part():
    tau, r_star = 40.0, R / 2
    at_contact = film_yield.film_limit(0.0, 2 * T, r_star, tau)
    assert at_contact == pytest.approx(4 * math.pi * tau * r_star * math.sqrt(2 * r_star * 2 * T))
    assert film_yield.film_limit(-1e-5, 2 * T, r_star, tau) == at_contact  # cores overlapping
    gaps = np.linspace(0.0, 2 * T, 9)
    values = [film_yield.film_limit(g, 2 * T, r_star, tau) for g in gaps]
    assert all(a > b for a, b in zip(values[:-1], values[1:], strict=True))  # falls ...
    assert values[-1] == 0.0  # ... to nothing where the layers part


def test_film_yield_opposes_the_motion_at_any_speed_and_reverses_through_its_spring():
    limit = film_yield.film_limit(2 * T - U, 2 * T, R / 2, 40.0)
    slow, fast = _film_path([1e-4] * 2000), _film_path([1e-1] * 5)
    assert slow[-1] == pytest.approx(limit) and fast[-1] == pytest.approx(limit)
    back = _film_path([1e-3] * 300 + [-1e-3] * 300)
    assert back[299] == pytest.approx(limit) and back[-1] == pytest.approx(-limit)
    assert -limit < back[300] < limit  # a reversal crosses over within 2δ, not at once


def test_film_yield_stress_is_in_the_pastes_own_unit_not_scaled_by_K():
    p = film_yield.Params(yield_stress_Pa=42.0)
    assert registry.scaled(film_yield, p, 1e5) == p


def test_film_forces_do_not_grow_with_the_aggregates_volume():
    """At equal strain (gap, layers and radii all scaled by s) a film force grows as s², so
    its stress is the same for every size; paste_yield's Y·V_u grows as s³."""
    s = 2.0
    film = [film_yield.film_limit(0.2 * T * k, 2 * T * k, R / 2 * k, 1e3) for k in (1.0, s)]
    assert film[1] / film[0] == pytest.approx(s**2, rel=1e-12)
    volume = [paste_overlap_volume(U * k, R * k, T * k, R * k, T * k, False) for k in (1.0, s)]
    assert volume[1] / volume[0] == pytest.approx(s**3, rel=1e-12)
    # the squeeze film at equal strain rate (speed ∝ s): 6πμR*²v/h ∝ s², too
    lub = [added(lubrication, (3.0, 1e-9, NO_BRIDGE), u=1.8 * T, u_dot=1e-3)]
    c = contact(1.8 * T * s, 1e-3 * s, 1e-4, R * s, T * s, R * s, T * s, False)
    lub.append(lubrication.apply(c, ZERO, np.array([3.0, 1e-9, NO_BRIDGE]), np.zeros(0))[0])
    assert lub[1] / lub[0] == pytest.approx(s**2, rel=1e-12)


@pytest.mark.parametrize("effect, field, value", [
    ("film_yield", "yield_stress_Pa", -5.0),            # a negative yield stress
    ("film_yield", "yield_stress_Pa", 4.2e6),           # τ_y × K: a paste near set, not fresh
    ("lubrication", "viscosity_Pa_s", 4.9e4),           # mPa·s given for Pa·s, or μ × K
    ("layer_bearing", "yield_stress_Pa", 4.2e6),        # likewise
])
def test_a_film_outside_a_pastes_range_is_refused(effect, field, value):
    with pytest.raises(ValueError, match=field):
        ContactConfig(effects={effect: {field: value}})


@pytest.mark.parametrize("tan_phi", [-0.3, 3.0])  # negative; φ = 72°, past the 63° cap
def test_the_layers_friction_outside_its_range_is_refused(tan_phi):
    with pytest.raises(ValueError, match="friction_coefficient"):
        ContactConfig(effects={"layer_bearing": {"yield_stress_Pa": 5e3,
                                                 "friction_coefficient": tan_phi}})


@pytest.mark.parametrize("effect", ["film_yield", "lubrication", "layer_bearing"])
def test_a_film_needs_a_law_with_a_paste_layer(effect):
    first = registry.get_effect(effect).Params.model_fields
    field = next(iter(first))
    with pytest.raises(ValueError, match=f"effects.{effect}: a paste film needs a law with a "
                                         "paste layer"):
        ContactConfig(law="hooke", effects={effect: {field: 1.0}})
    ContactConfig(law="burger", effects={effect: {field: 1.0}})  # accepted


def test_null_switches_off_an_inherited_effect():
    on = ContactConfig(effects={"paste_yield": {"yield_base_N_per_m3": 1.0}})
    assert "paste_yield" in on.effects
    assert ContactConfig(effects={"paste_yield": None}).effects == {}


# The layers' bearing capacity: N_c·τ_y over the disc where the outer spheres meet.
def test_layer_bearing_is_the_bearing_capacity_over_the_contact_disc():
    tau, n_c = 2e3, layer_bearing.SHIELD_SMOOTH_PUNCH
    a = R + T
    d = 2 * a - U
    disc = math.pi * (a * a - (d / 2) ** 2)  # equal spheres: the radical plane halves d
    assert layer_bearing.contact_disc_area(U, a, a, False) == pytest.approx(disc, rel=1e-12)
    # unequal spheres: the circle where the two spheres meet, from the law of cosines
    b = 2 * a
    d = a + b - U
    cos_i = (d * d + a * a - b * b) / (2 * d * a)
    assert layer_bearing.contact_disc_area(U, a, b, False) == pytest.approx(
        math.pi * (a * math.sqrt(1 - cos_i**2)) ** 2, rel=1e-10)
    # a wall: the cap's base, and at small overlap 2πR*u for a pair (R* of the outer radii)
    assert layer_bearing.contact_disc_area(U, a, 0.0, True) == pytest.approx(
        math.pi * (2 * a * U - U * U), rel=1e-12)
    small = 1e-7
    assert layer_bearing.contact_disc_area(small, a, a, False) == pytest.approx(
        2 * math.pi * (a / 2) * small, rel=1e-6)
    hist = np.zeros(4)
    for _ in range(100):  # 100 µm of approach, δ = 10 µm: fully yielded
        force = layer_bearing.apply(contact(U, 1e-3, 1e-3, R, T, R, T), ZERO,
                                    np.array([tau, n_c, 0.0, 0.0, 1e-5, UNCAPPED]), hist)[0]
    assert force == pytest.approx(n_c * tau * layer_bearing.contact_disc_area(U, a, a, False))
    back = layer_bearing.apply(contact(U, -1e-3, 2e-2, R, T, R, T), ZERO,
                               np.array([tau, n_c, 0.0, 0.0, 1e-5, UNCAPPED]), hist)[0]
    assert back == pytest.approx(-force)  # 2δ back: the force against the motion again


def test_layer_bearing_does_not_grow_with_the_aggregates_volume():
    s = 1.78
    areas = [layer_bearing.contact_disc_area(U * k, (R + T) * k, (R + T) * k, False)
             for k in (1.0, s)]
    assert areas[1] / areas[0] == pytest.approx(s**2, rel=1e-12)
    assert layer_bearing.contact_disc_area(0.0, R + T, R + T, False) == 0.0


def test_layer_bearing_shears_at_the_yield_stress_over_the_disc():
    tau, delta = 2e3, 1e-5
    a = R + T
    limit = tau * layer_bearing.contact_disc_area(U, a, a, False)
    hist = np.zeros(4)
    row = np.array([tau, layer_bearing.SHIELD_SMOOTH_PUNCH, 1.0, 0.0, delta, UNCAPPED])
    forces = []
    for _ in range(40):  # slide 1 µm a step along x, at rest in the normal direction
        c = contact(U, 0.0, 1e-4, R, T, R, T, ds=(1e-6, 0.0, 0.0))
        forces.append(layer_bearing.apply(c, ZERO, row, hist)[1])
    assert forces[4] == pytest.approx(-limit * 5e-6 / delta)  # elastic: k_t = limit/δ
    assert forces[-1] == pytest.approx(-limit)  # then it slides at τ_y·πa², against the motion
    # a turned contact plane keeps the stored force's magnitude, in the new plane
    c = contact(U, 0.0, 1e-4, R, T, R, T, n=(1.0, 0.0, 0.0))
    _, fx, fy, fz, *_ = layer_bearing.apply(c, ZERO, row, hist)
    assert fx == 0.0 and math.hypot(fy, fz) == 0.0  # stored along x, now the normal: gone


def test_layer_bearing_shear_is_mohr_coulomb_on_the_normal_force_the_contact_carries():
    """τ = τ_y + σ·tan φ over the disc: the cap is τ_y·πa² + tan φ·N, N the normal force of the
    contact so far (the law's and the films' before it) and its own bearing force."""
    tau, mu, delta, law_fn = 2e3, 0.3, 1e-5, 0.05
    a = R + T
    area = layer_bearing.contact_disc_area(U, a, a, False)
    row = np.array([tau, layer_bearing.SHIELD_SMOOTH_PUNCH, 1.0, mu, delta, UNCAPPED])
    hist = np.zeros(4)
    law = (law_fn,) + ZERO[1:]
    for _ in range(100):  # 100 µm of approach at rest tangentially: the bearing fully yielded
        fn = layer_bearing.apply(contact(U, 1e-3, 1e-3, R, T, R, T), law, row, hist)[0]
    bearing = fn - law_fn
    assert bearing == pytest.approx(layer_bearing.SHIELD_SMOOTH_PUNCH * tau * area)
    forces = []
    for _ in range(60):  # then slide 1 µm a step along x, the normal travel stopped
        c = contact(U, 0.0, 1e-4, R, T, R, T, ds=(1e-6, 0.0, 0.0))
        forces.append(layer_bearing.apply(c, law, row, hist)[1])
    limit = tau * area + mu * (law_fn + bearing)
    assert forces[2] == pytest.approx(-limit * 3e-6 / delta)  # elastic: k_t = limit/δ
    assert forces[-1] == pytest.approx(-limit)
    # a pull (a meniscus, a film held in tension) takes nothing from the cohesion
    pulled = (-10.0,) + ZERO[1:]
    out = layer_bearing.apply(contact(U, 0.0, 1e-4, R, T, R, T, ds=(1e-6, 0.0, 0.0)), pulled,
                              row, hist)
    assert out[1] == pytest.approx(-tau * area)
