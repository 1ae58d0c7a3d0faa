"""The stages of the specimen protocol on the small specimen: deposition, strike-off, rest,
compaction (the rest's own tests: test_rest.py).

Most tests read the session's ``staged`` run (tests/protocols/conftest.py); the displacement and
load stops compact copies of its struck-off specimen.
"""

import copy
import math
from types import SimpleNamespace

import numpy as np
import pytest

from pcdem_cli.engine import walls
from pcdem_cli.protocols.specimen import compaction, deposition, observe, rest, strike_off
from pcdem_cli.protocols.specimen.observe import GRAVITY
from pcdem_cli.protocols.specimen.run import prepare
from pcdem_cli.protocols.specimen.scene import BOTTOM, FUNNEL, MOULD, PLATE, initial_walls
from pcdem_cli.protocols.specimen.stage import RunContext, StageClock, advance
from tests.protocols.conftest import SEED, Recorder, with_changes

# --- the stage clock -----------------------------------------------------------------------


class _CountingSim:
    def __init__(self, dt):
        self.dt = dt
        self.steps = 0

    def run(self, n):
        self.steps += n


@pytest.mark.parametrize(("interval", "dt", "steps"), [
    (0.01, 0.001, 10),  # 0.01/0.001 is 10.000000000000002 in floating point: still 10 steps
    (0.01, 0.003, 4),  # whole steps covering the interval
    (0.2, 1e-5, 20000),
    (1e-6, 1e-3, 1),  # at least one step
])
def test_advance_runs_whole_steps_covering_the_interval(interval, dt, steps):
    sim = _CountingSim(dt)
    assert advance(sim, interval) == steps
    assert sim.steps == steps


def test_run_clock_adds_the_stage_clocks():
    sim = _CountingSim(0.003)
    ctx = RunContext(sim, cfg=None, numerics=None)
    first, second = StageClock(), StageClock()
    ctx.tick(first, 0.01)
    ctx.tick(first, 0.01)
    sim.dt = 0.002
    ctx.tick(second, 0.01)
    assert (first.steps, second.steps) == (8, 5)
    assert first.time_s == pytest.approx(8 * 0.003, rel=1e-12)
    assert second.time_s == pytest.approx(5 * 0.002, rel=1e-12)
    assert ctx.time_s == pytest.approx(8 * 0.003 + 5 * 0.002, rel=1e-12)


# --- what is observed ----------------------------------------------------------------------


def test_sphere_volume_below_a_plane():
    r = np.array([1.0, 1.0, 1.0, 2.0])
    zc = np.array([0.0, 0.0, 5.0, 0.0])
    top = np.array([5.0, 0.0, 0.0, 1.0])
    volume = observe.sphere_volume_below(zc, r, top)
    full = 4.0 / 3.0 * math.pi
    cap = math.pi * 1.0**2 * (3 * 2.0 - 1.0) / 3.0  # cap of height 1 above the plane, R = 2
    np.testing.assert_allclose(volume, [full, 0.5 * full, 0.0, 8.0 * full - cap], rtol=1e-12)


def test_porosity_of_spheres_cut_at_the_height():
    p = SimpleNamespace(position=np.array([[0.0, 0.0, 0.5], [0.3, 0.0, 1.0]]),
                        outer_radius=np.array([0.25, 0.25]), n=2)
    sim = SimpleNamespace(particles=p)
    sphere = 4.0 / 3.0 * math.pi * 0.25**3
    # below h = 1: the first sphere whole and the lower half of the second
    expected = 1.0 - 1.5 * sphere / (math.pi * 1.0**2 * 1.0)
    assert observe.porosity_below(sim, 1.0, 1.0) == pytest.approx(expected, rel=1e-12)
    assert observe.bed_height(sim) == 1.25


# --- deposition ----------------------------------------------------------------------------


def _segment_distance(points, a, b):
    """Distance of 2-D points (rho, z) to the segment a-b of a wall's meridian."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    ab = b - a
    t = np.clip(((points - a) @ ab) / (ab @ ab), 0.0, 1.0)
    return np.linalg.norm(points - (a + t[:, None] * ab), axis=1)


def _container(cfg):
    g = cfg.geometry
    r, h = 0.5e-3 * g.mould.diameter_mm, 1e-3 * g.mould.height_mm
    r_top, h_f = 0.5e-3 * g.funnel.top_diameter_mm, 1e-3 * g.funnel.height_mm
    return r, h, r_top, h_f


def test_the_poured_specimen_has_a_few_dozen_particles(staged):
    n = staged.pop.particles_to_generate
    assert 10 <= n <= 80
    poured = staged.placement.positions_m.shape[0]
    assert poured == round(n * staged.cfg.protocol.deposition.overfill_factor)
    assert staged.deposited["ids"].size == poured  # nothing is lost while it settles


def test_after_the_deposition_every_particle_lies_in_mould_or_funnel(staged):
    r, h, r_top, h_f = _container(staged.cfg)
    s = staged.deposited
    x = s["position"]
    rho, z = np.hypot(x[:, 0], x[:, 1]), x[:, 2]
    # every centre inside: above the bottom, within the wall radius at its height; a full
    # funnel may heap above its rim, by less than a particle
    d_mean = 2.0 * s["outer_radius"].mean()
    wall_radius = np.where(z <= h, r, r + (r_top - r) * np.minimum(z - h, h_f) / h_f)
    assert np.all(z > 0.0) and np.all(z <= h + h_f + d_mean)
    assert np.all(rho < wall_radius)
    # no core crosses a wall by more than twice the core overlap the numerics aim at
    points = np.c_[rho, z]
    distance = np.minimum.reduce([
        _segment_distance(points, (0.0, 0.0), (2.0 * r_top, 0.0)),  # bottom
        _segment_distance(points, (r, 0.0), (r, h)),  # mould
        _segment_distance(points, (r, h), (r_top, h + h_f)),  # funnel
    ])
    tolerance = 2.0 * staged.cfg.numerics.core_stiffness.max_core_overlap_fraction * d_mean
    assert np.all(distance >= s["core_radius"] - tolerance)
    assert np.all(z - s["core_radius"] >= -tolerance)


def test_the_small_pour_settles_at_the_first_sample_that_meets_the_criterion(staged):
    result = staged.results[deposition.NAME]
    dep = staged.cfg.protocol.deposition
    series = staged.record.arrays(deposition.NAME)
    assert series["kinetic_ratio"][-1] == pytest.approx(result["kinetic_ratio"])
    assert result["settled"] is True  # the small specimen's pour settles well before 0.6 s
    assert result["kinetic_ratio"] < dep.settled_kinetic_ratio
    assert dep.min_time_s <= result["time_s"] < dep.max_time_s
    # it stopped at the first sample that met the criterion, not later
    checked = series["stage_time_s"] >= dep.min_time_s
    met = checked & (series["kinetic_ratio"] < dep.settled_kinetic_ratio)
    assert np.flatnonzero(met)[0] == series["kinetic_ratio"].size - 1
    assert result["time_s"] == pytest.approx(series["stage_time_s"][-1], rel=1e-12)


def test_a_pour_stopped_before_it_settles_says_it_did_not(small_cfg):
    """The same pour with its time limit at the settling check's start: the spheres are still
    falling, so the stage ends on its limit and reports "not settled"."""
    cfg = with_changes(small_cfg, {"protocol": {"deposition": {"max_time_s": 0.2,
                                                               "min_time_s": 0.15}}})
    _, numerics, placement, sim = prepare(cfg, SEED)
    record = Recorder()
    result = deposition.run(RunContext(sim, cfg, numerics, record), placement.lift)
    series = record.arrays(deposition.NAME)
    assert result["settled"] is False
    assert result["time_s"] >= 0.2 and result["kinetic_ratio"] >= \
        cfg.protocol.deposition.settled_kinetic_ratio
    assert series["stage_time_s"][-1] == pytest.approx(result["time_s"], rel=1e-12)


# --- strike-off ----------------------------------------------------------------------------


def test_strike_off_removes_exactly_the_particles_above_the_mould_top(staged):
    top = staged.cfg.geometry.mould.height_m
    before, after = staged.deposited, staged.struck
    above = before["position"][:, 2] > top
    result = staged.results[strike_off.NAME]
    assert 0 < np.count_nonzero(above) < above.size  # the pour overfilled the mould
    assert result["removed"] == np.count_nonzero(above)
    assert result["n_particles"] == after["ids"].size == np.count_nonzero(~above)
    np.testing.assert_array_equal(after["ids"], before["ids"][~above])
    assert result["bed_height_before_m"] > top and not result["underfilled"]


def test_strike_off_retires_the_funnel_and_keeps_the_mould(staged):
    sim = staged.struck_sim
    assert sim.wall_kinds[FUNNEL] == walls.PLANE
    assert sim.walls[FUNNEL, walls.ORIGIN + 2] > 1e3  # a kilometre away: nothing reaches it
    assert np.all(sim.wall_history[:, FUNNEL, :] == 0.0)
    initial = initial_walls(staged.cfg)
    for slot in (BOTTOM, MOULD):
        kind, row = initial[slot]
        assert sim.wall_kinds[slot] == kind
        np.testing.assert_array_equal(sim.walls[slot], row)
    assert sim.walls[PLATE, walls.ORIGIN + 2] > 1e3  # the plate has not come in yet


def test_specimen_mass_is_the_mass_of_the_particles_left(staged):
    cfg, s = staged.cfg, staged.struck
    core = 4.0 / 3.0 * math.pi * s["core_radius"] ** 3
    coated = 4.0 / 3.0 * math.pi * s["outer_radius"] ** 3
    mass = cfg.aggregate.density_kg_per_m3 * core + staged.pop.paste_density * (coated - core)
    result = staged.results[strike_off.NAME]
    assert result["specimen_mass_kg"] == pytest.approx(mass.sum(), rel=1e-12)
    assert result["specimen_mass_kg"] == pytest.approx(s["mass_gravity"].sum(), rel=1e-12)


def test_initial_porosity_is_that_of_the_mould_volume(staged):
    r, h, _, _ = _container(staged.cfg)
    s = staged.struck
    zc, radius = s["position"][:, 2], s["outer_radius"]
    # each sphere whole, less the cap above the mould top
    cap = np.clip(zc + radius - h, 0.0, 2.0 * radius)
    solid = 4.0 / 3.0 * math.pi * radius**3 - math.pi * cap**2 * (3.0 * radius - cap) / 3.0
    expected = 1.0 - solid.sum() / (math.pi * r**2 * h)
    assert staged.results[strike_off.NAME]["initial_porosity"] == pytest.approx(expected,
                                                                               rel=1e-12)
    assert 0.2 < expected < 0.8


def test_run_clock_runs_on_through_the_stages(staged):
    times = [staged.record.arrays(stage.NAME)["time_s"]
             for stage in (deposition, strike_off, rest, compaction)]
    joined = np.concatenate(times)
    assert np.all(np.diff(joined) > 0.0)
    total = sum(staged.results[stage.NAME]["time_s"]
                for stage in (deposition, strike_off, rest, compaction))
    assert joined[-1] == pytest.approx(total, rel=1e-12)
    assert staged.run_time_s == pytest.approx(total, rel=1e-12)


# --- compaction ----------------------------------------------------------------------------


def _preload_index(cfg, series) -> int:
    area = math.pi * (0.5e-3 * cfg.geometry.mould.diameter_mm) ** 2
    stress = series["load_N"] / area
    reached = np.flatnonzero(stress >= cfg.protocol.compaction.preload_MPa * 1e6)
    assert reached.size, "the pre-load was never reached"
    return int(reached[0])


def _check_stop(cfg, result, series):
    comp = cfg.protocol.compaction
    height = cfg.geometry.mould.height_m
    reason = result["stop_reason"]
    load, travel = series["load_N"], series["strain"] * height
    assert reason in ("load", "displacement")
    if reason == "load":
        assert load[-1] >= comp.stop_load_N
    else:
        assert travel[-1] >= comp.stop_displacement_m - 1e-12
        assert load[-1] < comp.stop_load_N
    # neither criterion held at any earlier sample
    assert np.all(load[:-1] < comp.stop_load_N)
    assert np.all(travel[:-1] < comp.stop_displacement_m)


def test_compaction_stops_by_the_criterion_it_reports(staged):
    _check_stop(staged.cfg, staged.results[compaction.NAME],
                staged.record.arrays(compaction.NAME))


def _compact_copy(staged, changes):
    cfg = with_changes(staged.cfg, {"protocol": {"compaction": changes}})
    record = Recorder()
    ctx = RunContext(copy.deepcopy(staged.struck_sim), cfg, staged.numerics, record)
    return cfg, compaction.run(ctx, staged.pop), record.arrays(compaction.NAME)


def test_compaction_stops_at_the_displacement_after_the_preload(staged):
    cfg, result, series = _compact_copy(staged, {"stop_displacement_mm": 0.5,
                                                 "stop_load_kN": 1000.0})
    assert result["stop_reason"] == "displacement"
    _check_stop(cfg, result, series)
    start = _preload_index(cfg, series)
    assert series["load_N"].size - start >= 3  # counted from the pre-load, not the start
    travel = series["displacement_m"] - series["displacement_m"][start]
    assert travel[-1] >= 0.5e-3 > travel[-2]


def test_compaction_stops_at_the_load(staged):
    area = math.pi * (0.5e-3 * staged.cfg.geometry.mould.diameter_mm) ** 2
    preload_N = staged.cfg.protocol.compaction.preload_MPa * 1e6 * area
    cfg, result, series = _compact_copy(staged, {"stop_load_kN": 1e-3 * 2.0 * preload_N,
                                                 "stop_displacement_mm": 50.0})
    assert result["stop_reason"] == "load"
    _check_stop(cfg, result, series)


def test_strain_is_zero_until_the_preload_and_grows_after(staged):
    cfg, series = staged.cfg, staged.record.arrays(compaction.NAME)
    start = _preload_index(cfg, series)
    height = cfg.geometry.mould.height_m
    result = staged.results[compaction.NAME]
    assert result["preload_displacement_m"] == series["displacement_m"][start]
    assert np.all(series["strain"][:start + 1] == 0.0)
    assert series["strain"].size - start >= 5
    assert np.all(np.diff(series["strain"][start:]) > 0.0)
    after = np.arange(series["strain"].size) >= start
    travel = series["displacement_m"] - series["displacement_m"][start]
    np.testing.assert_allclose(series["strain"], np.where(after, travel / height, 0.0),
                               rtol=1e-12, atol=1e-15)


def test_plate_descends_at_the_press_speed(staged):
    cfg, series = staged.cfg, staged.record.arrays(compaction.NAME)
    comp = cfg.protocol.compaction
    speed = comp.press_speed_mm_per_min * 1e-3 / 60.0
    dt = series["dt_s"]  # per sample: the step of the contacts (numerics), whole per interval
    steps = comp.sampling_interval_s / dt
    np.testing.assert_allclose(steps, np.round(steps), rtol=1e-9)
    z = series["plate_z_m"]
    result = staged.results[compaction.NAME]
    steps = np.ceil(comp.sampling_interval_s / dt - 1e-9)
    # every sample is whole steps later: the plate moves speed·interval within one step's travel
    drop = -np.diff(np.r_[result["plate_start_z_m"], z])
    assert np.all(np.abs(drop - speed * comp.sampling_interval_s) <= speed * dt * (1 + 1e-9))
    np.testing.assert_allclose(drop, speed * steps * dt, rtol=1e-9)
    assert result["steps"] == steps.sum()
    np.testing.assert_allclose(series["displacement_m"], cfg.geometry.mould.height_m - z,
                               rtol=0, atol=1e-15)


def test_plate_starts_on_the_bed_and_stress_is_load_over_the_mould_section(staged):
    series = staged.record.arrays(compaction.NAME)
    top = staged.record.arrays(rest.NAME)["bed_height_m"][-1]  # the bed as the rest left it
    assert staged.results[compaction.NAME]["plate_start_z_m"] == pytest.approx(top, rel=1e-12)
    area = math.pi * (0.5e-3 * staged.cfg.geometry.mould.diameter_mm) ** 2
    np.testing.assert_allclose(series["stress_Pa"], series["load_N"] / area, rtol=1e-12)
    assert series["porosity"][-1] < series["porosity"][0]  # the plate compacts the bed


def test_the_plate_s_load_and_the_weight_are_carried_by_the_base_and_the_mould_wall(staged):
    """Quasi-static: plate load + weight = base load + the wall's vertical drag, sample by
    sample after the pre-load (the forces are summed contact by contact in the engine)."""
    series = staged.record.arrays(compaction.NAME)
    weight = float(staged.struck["mass_gravity"].sum()) * GRAVITY
    start = _preload_index(staged.cfg, series)
    pressed = series["load_N"][start:] + weight
    carried = series["base_load_N"][start:] + series["wall_drag_N"][start:]
    # each sample is an instant of a few dozen particles (their accelerations are not zero):
    # within a fifth sample by sample, within 2 % over the press
    np.testing.assert_allclose(carried, pressed, rtol=0.2)
    assert carried.sum() == pytest.approx(pressed.sum(), rel=0.02)
    drag = series["wall_drag_N"][start:]
    assert drag.sum() > 0.0  # the wall holds part of the bed up (here about 1 %)
    assert np.all(series["base_load_N"][start:] > 0.0)


# --- the automatic core stiffness between strike-off and compaction ------------------------


class _Enough(Exception):
    pass


@pytest.fixture(scope="module")
def struck_auto(small_cfg):
    """The small specimen struck off with the automatic core stiffness (soft while settling)."""
    cfg = with_changes(small_cfg, {"numerics": {"core_stiffness": {"policy": "auto"}}})
    pop, numerics, placement, sim = prepare(cfg, SEED)
    ctx = RunContext(sim, cfg, numerics, Recorder())
    deposition.run(ctx, placement.lift)
    strike_off.run(ctx)
    return cfg, pop, numerics, sim, ctx.run_file.arrays(strike_off.NAME)


def test_the_settled_bed_stays_at_rest_when_the_compaction_begins(struck_auto):
    """The cores stiffen to the compaction value during the strike-off: the bed the plate
    meets must be at rest (a sudden switch once kicked it apart with hundreds of newtons)."""
    cfg, pop, numerics, sim, settled = struck_auto
    assert numerics.core_stiffness_settling_N_per_m < 0.01 * numerics.core_stiffness_N_per_m
    assert settled["kinetic_ratio"][-1] < cfg.protocol.deposition.settled_kinetic_ratio
    # a plate that barely moves: what the bed does in the first samples is its own doing
    still = with_changes(cfg, {"protocol": {"compaction": {"press_speed_mm_per_min": 1e-6}}})
    record = Recorder()
    ctx = RunContext(copy.deepcopy(sim), still, numerics, record)
    keep = ctx.record

    def record_five(stage, sample):
        keep(stage, sample)
        if len(record.series[stage]["time_s"]) == 5:
            raise _Enough

    ctx.record = record_five
    with pytest.raises(_Enough):
        compaction.run(ctx, pop)
    first = record.arrays(compaction.NAME)
    assert np.all(first["kinetic_ratio"] < 10.0 * cfg.protocol.deposition.settled_kinetic_ratio)
    assert np.all(np.abs(first["load_N"]) < 1.0)
