"""Numerics of a specimen run (numerics.choose_numerics) against formulas worked out here.

Full-size shipped configs: nothing is simulated, so these are instant.
"""

import dataclasses
import json
import math

import numpy as np
import pytest

from pcdem_cli.config import load_config
from pcdem_cli.laws.geometry import paste_overlap_volume
from pcdem_cli.mix.population import build_population
from pcdem_cli.protocols.specimen.convergence import variants
from pcdem_cli.protocols.specimen.numerics import choose_numerics, inertia_factors
from pcdem_cli.protocols.specimen.scene import step_field
from tests.conftest import CONFIGS
from tests.protocols.conftest import with_changes

G = 9.81


def _numerics(mix="G022", changes=None):
    cfg = load_config(CONFIGS / f"{mix}.yaml")
    if changes:
        cfg = with_changes(cfg, changes)
    pop = build_population(cfg)
    return cfg, pop, choose_numerics(cfg, pop)


def _mean_outer_diameter(pop) -> float:
    weights = np.array([c.count_fraction for c in pop.classes])
    diameters = np.array([2.0 * c.outer_radius_m for c in pop.classes])
    return float(np.average(diameters, weights=weights))


def _stop_stress(cfg) -> float:
    radius = 0.5e-3 * cfg.geometry.mould.diameter_mm
    return cfg.protocol.compaction.stop_load_kN * 1e3 / (math.pi * radius**2)


def _unscaled_inertial_number(cfg, pop) -> float:
    comp = cfg.protocol.compaction
    rate = comp.press_speed_mm_per_min * 1e-3 / 60.0 / (1e-3 * cfg.geometry.mould.height_mm)
    return rate * _mean_outer_diameter(pop) * math.sqrt(
        pop.coated_density / (comp.preload_MPa * 1e6))


def _spring_step(cfg, pop, stiffness, scaling) -> float:
    """safety × 2/ω, ω² = k / (m_min·f/2): the leapfrog bound of the stiffest pair."""
    m_min = min(c.particle_mass_kg for c in pop.classes)
    return cfg.numerics.time_step.safety_factor * 2.0 * math.sqrt(0.5 * m_min * scaling
                                                                  / stiffness)


@pytest.mark.parametrize("mix", ["G022", "Ca029"])  # one size; four sizes (number-weighted d̄)
def test_auto_core_stiffness_limits_the_core_overlap_at_twice_the_stop_stress_force(mix):
    cfg, pop, num = _numerics(mix)
    d_mean = _mean_outer_diameter(pop)
    force = 2.0 * _stop_stress(cfg) * d_mean**2
    fraction = cfg.numerics.core_stiffness.max_core_overlap_fraction
    assert num.largest_contact_force_N == pytest.approx(force, rel=1e-12)
    assert num.core_stiffness_N_per_m == pytest.approx(force / (fraction * d_mean), rel=1e-12)
    paper = cfg.contact.core.stiffness_N_per_m
    assert num.core_stiffness_paper_N_per_m == paper
    assert num.core_stiffness_N_per_m < paper
    assert num.stiffness_scaling == pytest.approx(num.core_stiffness_N_per_m / paper, rel=1e-12)


def test_auto_core_stiffness_scales_with_the_stop_load():
    _, _, low = _numerics(changes={"protocol": {"compaction": {"stop_load_kN": 5.0}}})
    _, _, high = _numerics(changes={"protocol": {"compaction": {"stop_load_kN": 20.0}}})
    assert high.core_stiffness_N_per_m == pytest.approx(4.0 * low.core_stiffness_N_per_m,
                                                        rel=1e-12)


def test_auto_core_stiffness_never_exceeds_the_papers():
    # an overlap of 1e-9 of the diameter would need a far stiffer core than 5.5e10 N/m
    changes = {"numerics": {"core_stiffness": {"max_core_overlap_fraction": 1e-9}}}
    cfg, pop, num = _numerics(changes=changes)
    force = 2.0 * _stop_stress(cfg) * _mean_outer_diameter(pop) ** 2
    assert force / (1e-9 * _mean_outer_diameter(pop)) > cfg.contact.core.stiffness_N_per_m
    assert num.core_stiffness_N_per_m == cfg.contact.core.stiffness_N_per_m
    assert num.stiffness_scaling == 1.0


def test_core_stiffness_policy_none_keeps_the_papers_and_fixed_the_given_value():
    cfg, _, none = _numerics(changes={"numerics": {"core_stiffness": {"policy": "none"}}})
    assert none.core_stiffness_N_per_m == cfg.contact.core.stiffness_N_per_m == 5.5e10
    assert none.stiffness_scaling == 1.0
    fixed = {"numerics": {"core_stiffness": {"policy": "fixed", "stiffness_N_per_m": 3.0e7}}}
    _, _, num = _numerics(changes=fixed)
    assert num.core_stiffness_N_per_m == 3.0e7
    assert num.stiffness_scaling == pytest.approx(3.0e7 / 5.5e10, rel=1e-12)
    # a core stiffness the user chose holds in every stage
    assert none.core_stiffness_settling_N_per_m == none.core_stiffness_N_per_m
    assert num.core_stiffness_settling_N_per_m == 3.0e7


@pytest.mark.parametrize("mix", ["G022", "Ca029"])
def test_settling_core_stiffness_is_at_most_the_compaction_one(mix):
    _, _, num = _numerics(mix)
    assert 0.0 < num.core_stiffness_settling_N_per_m <= num.core_stiffness_N_per_m


def test_settling_core_stiffness_holds_at_least_the_poured_column():
    """F = 2·σ_col·d̄² with σ_col = ρ·φ·g·h_fill must leave the core overlap ≤ fraction·d̄."""
    cfg, pop, num = _numerics()
    dep = cfg.protocol.deposition
    fill = 1e-3 * (cfg.geometry.mould.height_mm + dep.fill_height_above_mould_mm)
    column = pop.coated_density * dep.loose_packing_fraction * G * fill
    d_mean = _mean_outer_diameter(pop)
    k_static = 2.0 * column * d_mean**2 / (
        cfg.numerics.core_stiffness.max_core_overlap_fraction * d_mean)
    assert num.core_stiffness_settling_N_per_m >= min(k_static, num.core_stiffness_N_per_m) * (
        1.0 - 1e-12)


def test_stiffer_cores_in_the_press_alone_leave_the_settling_stages_as_they_were():
    """settling_overlap_fraction keeps the pour's cores while the compaction's stiffen."""
    _, _, shipped = _numerics("Ca029")
    stiff = {"numerics": {"core_stiffness": {"max_core_overlap_fraction": 0.003}}}
    _, _, both = _numerics("Ca029", changes=stiff)
    stiff["numerics"]["core_stiffness"]["settling_overlap_fraction"] = 0.01
    _, _, press = _numerics("Ca029", changes=stiff)
    assert press.core_stiffness_N_per_m == pytest.approx(shipped.core_stiffness_N_per_m / 0.3,
                                                         rel=1e-12)
    assert press.core_stiffness_settling_N_per_m == shipped.core_stiffness_settling_N_per_m
    assert both.core_stiffness_settling_N_per_m > shipped.core_stiffness_settling_N_per_m


def test_auto_mass_scaling_puts_the_inertial_number_at_its_limit():
    cfg, pop, num = _numerics()
    limit = cfg.numerics.mass_scaling.max_inertial_number
    f = num.compaction.mass_scaling
    assert f > 1.0
    assert num.inertial_number_at_preload == pytest.approx(limit, rel=1e-9)
    # I = γ̇·d̄·sqrt(ρ·f/P), recomputed from the factor chosen
    assert _unscaled_inertial_number(cfg, pop) * math.sqrt(f) == pytest.approx(limit, rel=1e-9)
    assert num.settling.mass_scaling == 1.0  # the falling stages keep the true masses


def test_auto_mass_scaling_never_lightens_the_particles():
    fast = {"protocol": {"compaction": {"press_speed_mm_per_min": 20000.0}}}
    cfg, pop, num = _numerics(changes=fast)
    assert _unscaled_inertial_number(cfg, pop) > cfg.numerics.mass_scaling.max_inertial_number
    assert num.compaction.mass_scaling == 1.0
    assert num.inertial_number_at_preload == pytest.approx(
        _unscaled_inertial_number(cfg, pop), rel=1e-9)


def test_mass_scaling_none_keeps_true_masses_and_fixed_the_given_factor():
    cfg, pop, none = _numerics(changes={"numerics": {"mass_scaling": {"policy": "none"}}})
    assert none.compaction.mass_scaling == 1.0
    assert none.inertial_number_at_preload == pytest.approx(
        _unscaled_inertial_number(cfg, pop), rel=1e-9)
    _, _, fixed = _numerics(
        changes={"numerics": {"mass_scaling": {"policy": "fixed", "factor": 50.0}}})
    assert fixed.compaction.mass_scaling == 50.0
    assert fixed.inertial_number_at_preload == pytest.approx(
        _unscaled_inertial_number(cfg, pop) * math.sqrt(50.0), rel=1e-9)


@pytest.mark.parametrize("core", [{"policy": "none"},
                                  {"policy": "fixed", "stiffness_N_per_m": 2.0e7}])
@pytest.mark.parametrize("mass", [{"policy": "auto"}, {"policy": "fixed", "factor": 50.0}])
def test_compaction_step_is_the_settling_step_times_sqrt_f_when_the_core_is_stiffest(core, mass):
    cfg, pop, num = _numerics(changes={"numerics": {"core_stiffness": core,
                                                     "mass_scaling": mass}})
    k = num.core_stiffness_N_per_m
    # the core spring sets both steps: the leapfrog bound of k on the lightest particle
    assert num.settling.dt_s == pytest.approx(_spring_step(cfg, pop, k, 1.0), rel=1e-12)
    f = num.compaction.mass_scaling
    assert num.compaction.dt_s == pytest.approx(num.settling.dt_s * math.sqrt(f), rel=1e-12)
    assert num.settling.viscous_limit_s == math.inf  # the Burgers step adds no explicit dashpot


def test_auto_compaction_step_comes_from_the_auto_core_stiffness():
    cfg, pop, num = _numerics()
    expected = _spring_step(cfg, pop, num.core_stiffness_N_per_m, num.compaction.mass_scaling)
    assert num.compaction.dt_s == pytest.approx(expected, rel=1e-12)
    assert num.compaction.dt_s == pytest.approx(
        cfg.numerics.time_step.safety_factor * num.compaction.spring_limit_s, rel=1e-12)


def test_the_quasi_static_stages_take_the_step_of_the_contacts_that_exist():
    """Every stage carries the fraction of the contacts' stable step it takes (the pour and
    the strike-off too, ``settling_from_contacts``); ``from_contacts: false`` keeps the
    worst-case step throughout, ``settling_from_contacts: false`` in the pour and the
    strike-off only. The yield cap's frequency is that of the worst-case step's stiffest
    spring on its lightest pair, whichever is used."""
    cfg, pop, num = _numerics()
    safety = cfg.numerics.time_step.contacts_safety_factor
    for stage in (num.settling, num.strike_off, num.compaction):
        assert stage.contact_safety == safety
        assert stage.worst_case_floor  # never shorter than the worst case, by default
    _, _, worst = _numerics(changes={"numerics": {"time_step": {"from_contacts": False}}})
    assert worst.compaction.contact_safety is None
    assert worst.settling.contact_safety is None and worst.strike_off.contact_safety is None
    assert worst.compaction.dt_s == num.compaction.dt_s
    _, _, settle = _numerics(changes={"numerics": {"time_step": {"settling_from_contacts":
                                                                 False}}})
    assert settle.settling.contact_safety is None and settle.strike_off.contact_safety is None
    assert settle.compaction.contact_safety == safety
    assert settle.settling.dt_s == num.settling.dt_s
    c = num.compaction
    m_eff = 0.5 * min(k.particle_mass_kg for k in pop.classes) * c.mass_scaling  # one size
    k_stiff = m_eff * c.frequency_rad_per_s**2
    # undamped Burger law: the worst-case step is the safety factor of 2/ω
    assert c.dt_s == pytest.approx(cfg.numerics.time_step.safety_factor * 2.0
                                   / c.frequency_rad_per_s, rel=1e-12)
    assert k_stiff >= num.core_stiffness_N_per_m


def test_inertia_scaled_by_size_puts_every_size_at_the_same_inertial_number():
    """Ca0.29's four sizes: each its own factor f·(d̄/d)², so γ̇·d·sqrt(ρ·f_d/P) is the bound for
    every size; the step comes from the lightest scaled particle; ``by_size: false`` is one f."""
    cfg, pop, num = _numerics("Ca029")
    c = num.compaction
    d_mean = _mean_outer_diameter(pop)
    assert c.scaling_diameter_m == pytest.approx(d_mean, rel=1e-12)
    diameters = np.array([2.0 * k.outer_radius_m for k in pop.classes])
    factors = inertia_factors(c.mass_scaling, c.scaling_diameter_m, diameters)
    rate_times_root = _unscaled_inertial_number(cfg, pop) / d_mean  # γ̇·sqrt(ρ/P)
    np.testing.assert_allclose(rate_times_root * diameters * np.sqrt(factors),
                               cfg.numerics.mass_scaling.max_inertial_number, rtol=1e-9)
    masses = np.array([k.particle_mass_kg for k in pop.classes])
    lightest = (masses * factors).min()
    assert c.dt_s == pytest.approx(_spring_step(cfg, pop, num.core_stiffness_N_per_m,
                                                lightest / masses.min()), rel=1e-9)
    _, _, uniform = _numerics("Ca029", {"numerics": {"mass_scaling": {"by_size": False}}})
    assert uniform.compaction.scaling_diameter_m is None
    assert uniform.compaction.mass_scaling == c.mass_scaling
    assert uniform.compaction.dt_s == pytest.approx(
        _spring_step(cfg, pop, num.core_stiffness_N_per_m, c.mass_scaling), rel=1e-9)
    assert c.dt_s / uniform.compaction.dt_s == pytest.approx(
        d_mean / diameters.min(), rel=1e-9)  # the smallest size is the lightest scaled one


def test_inertia_factors_never_lighten_a_particle():
    np.testing.assert_array_equal(inertia_factors(4.0, 1.0, np.array([0.5, 1.0, 4.0])),
                                  [16.0, 4.0, 1.0])
    np.testing.assert_array_equal(inertia_factors(4.0, None, np.array([0.5, 4.0])), [4.0, 4.0])


def test_fixed_time_step_is_used_in_every_stage():
    changes = {"numerics": {"time_step": {"policy": "fixed", "fixed_s": 2.5e-6}}}
    _, _, num = _numerics(changes=changes)
    _, _, auto = _numerics()
    assert num.settling.dt_s == num.compaction.dt_s == 2.5e-6
    assert num.compaction.contact_safety is None  # one step throughout
    # the stable bounds are still reported, and are those of the automatic choice
    assert num.compaction.spring_limit_s == pytest.approx(auto.compaction.spring_limit_s)


def test_kelvin_voigt_step_respects_its_explicit_dashpot():
    cfg, _, num = _numerics(changes={"contact": {"law": "kelvin_voigt"}})
    safety = cfg.numerics.time_step.safety_factor
    for stage in (num.settling, num.compaction):
        assert math.isfinite(stage.viscous_limit_s)
        assert stage.dt_s == pytest.approx(
            safety * min(stage.spring_limit_s, stage.viscous_limit_s), rel=1e-12)
    # a dashpot's bound 2·m/c grows with the inertial mass
    assert num.compaction.viscous_limit_s == pytest.approx(
        num.settling.viscous_limit_s * num.compaction.mass_scaling, rel=1e-9)


def test_numerics_record_is_json():
    _, _, num = _numerics()
    record = json.loads(json.dumps(num.as_dict()))
    assert record["compaction"]["dt_s"] == num.compaction.dt_s
    assert record["core_stiffness_N_per_m"] == num.core_stiffness_N_per_m


def test_convergence_variants_halve_the_step_and_the_inertia_scaling():
    _, _, num = _numerics()
    v = variants(num)
    assert list(v) == ["default", "half time step", "half inertia scaling"]
    c = num.compaction
    assert v["half time step"].compaction.dt_s == 0.5 * c.dt_s
    assert v["half time step"].compaction.mass_scaling == c.mass_scaling
    half_f = v["half inertia scaling"].compaction
    assert half_f.mass_scaling == 0.5 * c.mass_scaling
    assert half_f.dt_s == pytest.approx(c.dt_s / math.sqrt(2.0), rel=1e-12)
    assert v["half time step"].compaction.contact_safety == 0.5 * c.contact_safety
    assert half_f.contact_safety == c.contact_safety  # the contacts' step follows the masses
    for variant in v.values():  # only the compaction changes
        assert variant.settling == num.settling
        assert dataclasses.replace(variant, compaction=c) == num


def _full_paste_overlap_volume(pop) -> float:
    c = max(pop.classes, key=lambda k: k.outer_radius_m)
    r, t = c.core_radius_m, c.paste_thickness_m
    return max(paste_overlap_volume(2.0 * t, r, t, r, t, False),
               paste_overlap_volume(t, r, t, 0.0, 0.0, True))


def _stiffness_of(limit_s, mass_kg) -> float:
    """The spring k whose leapfrog bound on a pair of lightest particles is limit_s."""
    return 0.5 * mass_kg * (2.0 / limit_s) ** 2


def test_an_effects_spring_adds_to_the_stiffest_contact_of_every_stage():
    y, delta = 3e9, 1e-5
    changes = {"contact": {"effects": {"wall_adhesion": {"shear_base_N_per_m3": y,
                                                         "yield_displacement_m": delta}}}}
    _, pop, with_effect = _numerics(changes=changes)
    _, _, without = _numerics()
    m_min = min(c.particle_mass_kg for c in pop.classes)
    k_effect = y * _full_paste_overlap_volume(pop) / delta
    for stage in ("settling", "compaction"):
        a, b = getattr(without, stage), getattr(with_effect, stage)
        k0 = _stiffness_of(a.spring_limit_s, m_min * a.mass_scaling)
        k1 = _stiffness_of(b.spring_limit_s, m_min * b.mass_scaling)
        assert k1 == pytest.approx(k0 + k_effect, rel=1e-9), stage
        assert b.dt_s < a.dt_s


def test_an_effects_dashpot_sets_the_viscous_limit():
    c = 1.0e3  # N·s/m: at the default step this dashpot made the bed blow up
    cfg, pop, num = _numerics(changes={"contact": {"effects": {
        "normal_dashpot": {"coefficient_N_s_per_m": c}}}})
    m_min = min(k.particle_mass_kg for k in pop.classes)
    safety = cfg.numerics.time_step.safety_factor
    for stage in (num.settling, num.compaction):
        assert stage.viscous_limit_s == pytest.approx(m_min * stage.mass_scaling / c, rel=1e-12)
        assert stage.dt_s == pytest.approx(
            safety * min(stage.spring_limit_s, stage.viscous_limit_s), rel=1e-12)


def test_a_blow_up_names_the_field_that_sets_the_step():
    fixed = {"numerics": {"time_step": {"policy": "fixed", "fixed_s": 2.5e-6}}}
    cfg, _, _ = _numerics(changes=fixed)
    assert step_field(cfg) == "numerics.time_step.fixed_s"
    cfg, _, _ = _numerics()
    assert step_field(cfg) == "numerics.time_step.safety_factor"
