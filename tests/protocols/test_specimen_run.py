"""One specimen from config to outputs (protocols.specimen.run), and its report.

The curve processing is checked on hand-made records; the outputs on the session's run of the
small specimen (tests/protocols/conftest.py).
"""

import json
import math
import xml.etree.ElementTree as ET

import h5py
import numpy as np
import pytest

from pcdem_cli.engine.numerics import EngineHealthError
from pcdem_cli.io.run_file import read_provenance, read_series
from pcdem_cli.measure.plate_record import press_test, press_test_from_dict, simulated_curve
from pcdem_cli.measure.press_curve import PressTest
from pcdem_cli.protocols.specimen import compaction
from pcdem_cli.protocols.specimen.run import STAGES, run_specimen
from tests.protocols.conftest import SEED, with_changes

STAGE_NAMES = [s.NAME for s in STAGES]
COMMON = ("time_s", "stage_time_s", "kinetic_energy_J", "kinetic_ratio", "bed_height_m",
          "n_particles", "contacts_paste", "contacts_core", "contacts_wall",
          "coordination_number")
PRESS = ("load_N", "stress_Pa", "strain", "porosity", "porosity_discounted", "plate_z_m",
         "displacement_m", "inertial_number", "kinetic_to_work", "base_load_N", "wall_drag_N")

# --- the simulated curve: pre-load, filter, stops ------------------------------------------

TEST = PressTest(mould_diameter_m=0.1, specimen_height_m=0.2, preload_Pa=1.0e4,
                 stop_load_N=1.0e4, stop_displacement_m=0.0095)
PRELOAD_N = TEST.preload_Pa * TEST.area_m2  # 78.5 N


def _record(loads):
    """A press record, 1 mm per sample from 0."""
    loads = np.asarray(loads, float)
    return {"displacement_m": 1e-3 * np.arange(loads.size), "load_N": loads}


def test_curve_starts_at_the_preload_keeps_increments_and_stops_counting_from_it():
    # samples 0-4 below the pre-load; 5 reaches it; 7 dips and 9 repeats 8: both dropped
    loads = [0, 10, 20, 40, 60, 100, 150, 120, 200, 200, 250, 300, 350, 400, 450, 500, 550, 600]
    curve = simulated_curve(_record(loads), TEST)
    kept = [5, 6, 8, 10, 11, 12, 13, 14, 15]  # 15: the first sample 9.5 mm past sample 5
    np.testing.assert_allclose(curve.strain, (np.array(kept) - 5) * 1e-3 / 0.2, rtol=1e-12)
    np.testing.assert_allclose(curve.stress_Pa, np.array(loads)[kept] / TEST.area_m2,
                               rtol=1e-12)
    assert curve.strain[0] == 0.0 and curve.stress_Pa[0] >= TEST.preload_Pa
    assert curve.stop_reason == "displacement"


def test_curve_stops_at_the_stop_load_sample_included():
    loads = [0, 50, 100, 1000, 5000, 9000, 8000, 12000, 15000]
    curve = simulated_curve(_record(loads), TEST)
    assert curve.stop_reason == "load"
    np.testing.assert_allclose(curve.stress_Pa * TEST.area_m2, [100, 1000, 5000, 9000, 12000])
    np.testing.assert_allclose(curve.strain, np.array([0, 1, 2, 3, 5]) * 1e-3 / 0.2)


def test_curve_of_a_record_loaded_from_its_first_sample():
    loads = np.linspace(2.0 * PRELOAD_N, 5.0 * PRELOAD_N, 6)
    curve = simulated_curve(_record(loads), TEST)
    assert curve.stop_reason == "end of record"
    np.testing.assert_allclose(curve.strain, np.arange(6) * 1e-3 / 0.2)


def test_curve_of_a_record_that_never_reaches_the_preload_is_empty():
    curve = simulated_curve(_record(np.full(30, 0.5 * PRELOAD_N)), TEST)
    assert curve.strain.size == 0 and curve.stop_reason == "pre-load not reached"


def test_press_test_of_the_config_and_of_its_record_agree(small_cfg):
    test = press_test(small_cfg)
    assert test == press_test_from_dict(small_cfg.model_dump(mode="json"))
    assert test.area_m2 == pytest.approx(math.pi * 0.03**2, rel=1e-12)
    assert test.specimen_height_m == pytest.approx(0.060)
    assert test.stop_load_N == pytest.approx(2000.0)


# --- run.h5 --------------------------------------------------------------------------------


def _h5(specimen_run):
    return specimen_run.specimen / "run.h5"


def test_run_file_holds_equal_length_series_of_every_stage(specimen_run):
    with h5py.File(_h5(specimen_run), "r") as h5:
        for stage in STAGE_NAMES:
            group = h5[f"{stage}/series"]
            names = set(group)
            assert set(COMMON) <= names
            if stage == compaction.NAME:
                assert set(PRESS) <= names
            lengths = {group[n].shape[0] for n in names}
            assert len(lengths) == 1 and lengths.pop() >= 2, stage


def test_series_count_the_samples_of_each_stage(specimen_run, small_cfg):
    stages = specimen_run.summary["stages"]
    intervals = {"deposition": small_cfg.protocol.deposition.sampling_interval_s,
                 "strike_off": small_cfg.protocol.deposition.sampling_interval_s,
                 "rest": small_cfg.protocol.compaction.sampling_interval_s,
                 "compaction": small_cfg.protocol.compaction.sampling_interval_s}
    previous_end = 0.0
    for stage in STAGE_NAMES:
        series = read_series(_h5(specimen_run), stage)
        n = series["time_s"].size
        if "dt_s" in series:  # a step per sample (numerics: the step of the contacts)
            per = np.ceil(intervals[stage] / series["dt_s"] - 1e-9)
            assert stages[stage]["steps"] == per.sum()  # whole steps covering each interval
        else:
            assert stages[stage]["steps"] % n == 0  # the same whole number of steps per sample
        assert series["stage_time_s"][-1] == pytest.approx(stages[stage]["time_s"], rel=1e-12)
        per_sample = series["stage_time_s"][0]
        assert intervals[stage] <= per_sample < 1.5 * intervals[stage]
        assert series["time_s"][0] > previous_end  # the run clock goes on across the stages
        assert np.all(np.diff(series["time_s"]) > 0.0)
        previous_end = series["time_s"][-1]


def test_compaction_series_is_self_consistent(specimen_run, small_cfg):
    s = read_series(_h5(specimen_run), compaction.NAME)
    area = math.pi * small_cfg.geometry.mould.radius_m**2
    np.testing.assert_allclose(s["stress_Pa"], s["load_N"] / area, rtol=1e-12)
    np.testing.assert_allclose(s["displacement_m"] + s["plate_z_m"],
                               small_cfg.geometry.mould.height_m, rtol=1e-12)
    assert np.all(np.diff(s["plate_z_m"]) < 0.0)
    assert np.all((s["porosity"] > 0.0) & (s["porosity"] < 1.0))
    assert np.all(s["contacts_paste"] + s["contacts_core"] >= 0.5 * s["coordination_number"]
                  * s["n_particles"] - 1e-9)


def test_snapshots_have_positions_radii_and_velocities(specimen_run):
    summary = specimen_run.summary
    with h5py.File(_h5(specimen_run), "r") as h5:
        counts = {}
        for stage in STAGE_NAMES:
            snaps = h5[f"{stage}/snapshots"]
            assert len(snaps) >= 1
            times = [snaps[k].attrs["time_s"] for k in sorted(snaps)]
            assert times == sorted(times)
            for k in snaps:
                snap = snaps[k]
                n = snap["radii_m"].shape[0]
                assert snap["positions_m"].shape == (n, 3)
                assert snap["velocities_m_per_s"].shape == (n, 3)
                assert np.all(snap["radii_m"][()] > 0.0)
            counts[stage] = [snaps[k]["radii_m"].shape[0] for k in sorted(snaps)]
    assert counts["deposition"][0] == summary["n_particles_poured"]
    assert counts["strike_off"][-1] == summary["n_particles"]
    assert set(counts["compaction"]) == {summary["n_particles"]}


def test_xdmf_files_point_into_run_h5(specimen_run):
    with h5py.File(_h5(specimen_run), "r") as h5:
        for stage in STAGE_NAMES:
            root = ET.parse(specimen_run.specimen / f"{stage}.xmf").getroot()
            items = list(root.iter("DataItem"))
            assert items, stage
            for item in items:
                name, dataset = item.text.strip().split(":")
                assert name == "run.h5"
                shape = tuple(int(x) for x in item.get("Dimensions").split())
                assert h5[dataset].shape == shape


def test_run_file_provenance_says_finished_and_records_the_engine(specimen_run, small_cfg):
    prov = read_provenance(_h5(specimen_run))
    assert prov["status"] == "finished" and prov["seed"] == SEED
    assert prov["config"]["name"] == small_cfg.name
    assert prov["config"]["geometry"]["mould"]["diameter_mm"] == 60.0
    summary = specimen_run.summary
    assert prov["numerics"]["engine"]["steps"] == summary["numerics"]["steps"]
    assert prov["numerics"]["compaction"]["dt_s"] == summary["numerics"]["dt_s"]
    # the run folder's run.h5 links the specimen's
    with h5py.File(specimen_run.out_dir / "run.h5", "r") as h5:
        assert list(h5.attrs["seeds"]) == [SEED]
        assert h5[f"seed_{SEED}"].attrs["status"] == "finished"


# --- summary.json --------------------------------------------------------------------------

SUMMARY_KEYS = ("config", "seeds", "n_particles", "specimen_mass_kg", "initial_porosity",
                "settlement_at_rest_mm", "plate_travel_to_preload_mm", "final_porosity",
                "final_porosity_discounted", "max_stress_MPa", "final_strain", "stop_reason",
                "stress_at_strain", "numerics", "wall_time_s")


def _expected_stress_at_strain(cfg, series) -> dict:
    """The test method worked out here: start at the pre-load, stop, running-maximum filter."""
    comp, height = cfg.protocol.compaction, cfg.geometry.mould.height_m
    load, disp = series["load_N"], series["displacement_m"]
    stress = load / (math.pi * cfg.geometry.mould.radius_m**2)
    start = int(np.flatnonzero(stress >= comp.preload_Pa)[0])
    stops = np.flatnonzero((load >= comp.stop_load_N) | (disp - disp[start]
                                                         >= comp.stop_displacement_m))
    stops = stops[stops >= start]
    end = int(stops[0]) + 1 if stops.size else load.size
    strain, kept, best = [], [], -math.inf
    for k in range(start, end):
        if stress[k] > best:
            best = stress[k]
            strain.append((disp[k] - disp[start]) / height)
            kept.append(stress[k])
    out = {}
    for e in (0.05, 0.10, 0.15):
        inside = len(strain) >= 2 and strain[0] <= e <= strain[-1]
        out[f"{e:.2f}"] = float(np.interp(e, strain, kept)) * 1e-6 if inside else None
    return out


def test_specimen_summary_has_the_documented_keys_and_values(specimen_run, small_cfg):
    summary = json.loads((specimen_run.specimen / "summary.json").read_text())
    assert summary == json.loads(json.dumps(specimen_run.summary))
    for key in SUMMARY_KEYS:
        assert key in summary, key
    assert summary["config"] == "small.yaml" and summary["seeds"] == [SEED]
    for key in ("dt_s", "mass_scaling", "stiffness_scaling", "steps"):
        assert key in summary["numerics"], key
    stages = summary["stages"]
    assert summary["numerics"]["steps"] == sum(stages[s]["steps"] for s in STAGE_NAMES)
    assert summary["stop_reason"] == stages["compaction"]["stop_reason"]
    assert summary["n_particles"] == stages["strike_off"]["n_particles"]
    assert summary["specimen_mass_kg"] == stages["strike_off"]["specimen_mass_kg"]
    series = read_series(_h5(specimen_run), compaction.NAME)
    assert summary["final_strain"] == series["strain"][-1]
    assert summary["final_porosity"] == series["porosity"][-1]
    assert summary["final_porosity_discounted"] == series["porosity_discounted"][-1]
    assert summary["final_porosity_discounted"] > summary["final_porosity"]  # overlaps removed
    assert summary["plate_travel_to_preload_mm"] == pytest.approx(
        stages["compaction"]["preload_displacement_m"] * 1e3, rel=1e-12)
    assert summary["settlement_at_rest_mm"] == pytest.approx(
        stages["rest"]["settlement_at_rest_m"] * 1e3, rel=1e-12)
    rest = read_series(_h5(specimen_run), "rest")
    assert rest["settlement_m"][-1] == pytest.approx(stages["rest"]["settlement_at_rest_m"],
                                                     rel=1e-12)
    assert summary["max_stress_MPa"] == pytest.approx(series["stress_Pa"].max() * 1e-6,
                                                      rel=1e-12)
    assert summary["wall_time_s"] > 0.0
    walls = [stages[s]["wall_s"] for s in STAGE_NAMES]
    assert all(w > 0.0 for w in walls) and sum(walls) <= summary["wall_time_s"]
    for s in STAGE_NAMES:  # particles at the stage's end: the excess goes at the strike-off
        n = summary["n_particles_poured"] if s == "deposition" else summary["n_particles"]
        assert stages[s]["particle_steps_per_s"] == pytest.approx(
            stages[s]["steps"] * n / stages[s]["wall_s"], rel=1e-12)


def test_summary_stress_at_strain_follows_the_test_method(specimen_run, small_cfg):
    series = read_series(_h5(specimen_run), compaction.NAME)
    expected = _expected_stress_at_strain(small_cfg, series)
    got = specimen_run.summary["stress_at_strain"]
    assert set(got) == {"0.05", "0.10", "0.15"}
    assert any(v is not None for v in expected.values())  # the run reaches strain 0.05
    for key, value in expected.items():
        if value is None:
            assert got[key] is None, key
        else:
            assert got[key] == pytest.approx(value, rel=1e-9), key


# --- the report of a run folder ------------------------------------------------------------


def test_write_report_writes_every_file(reported_run):
    out, summary = reported_run
    for name in ("summary.json", "curves.csv", "validation.csv", "validation.md", "report.md",
                 "stress_strain.png", "specimen_state.png"):
        assert (out / name).is_file(), name
    for png in ("stress_strain.png", "specimen_state.png"):
        assert (out / png).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert json.loads((out / "summary.json").read_text()) == json.loads(json.dumps(summary))
    report = (out / "report.md").read_text()
    assert report.startswith("# G0.22 small: simulated compaction (burger law)")
    assert "No measured curves given" in report
    assert (out / "validation.md").read_text().count("\n|") >= 4  # header rule + 3 rows


def test_run_summary_of_one_specimen_is_that_specimen(reported_run, specimen_run):
    _, summary = reported_run
    one = specimen_run.summary
    for key in SUMMARY_KEYS:
        assert key in summary, key
    assert summary["seeds"] == [SEED]
    for key in ("n_particles", "specimen_mass_kg", "initial_porosity", "final_porosity",
                "max_stress_MPa", "final_strain"):
        assert summary[key] == pytest.approx(one[key], rel=1e-12), key
    assert summary["stop_reason"] == one["stop_reason"]
    assert summary["specimen_mass_kg_sd"] == 0.0
    for key in ("dt_s", "mass_scaling", "stiffness_scaling", "steps"):
        assert summary["numerics"][key] == one["numerics"][key]
    for key, value in one["stress_at_strain"].items():
        if value is None:
            assert summary["stress_at_strain"][key] is None
        else:  # the mean curve of one specimen, interpolated on the ensemble's strain grid
            assert summary["stress_at_strain"][key] == pytest.approx(value, rel=0.05)


def test_curves_csv_has_the_specimen_and_its_envelope(reported_run):
    out, _ = reported_run
    lines = (out / "curves.csv").read_text().splitlines()
    header = lines[0].split(",")
    assert header == ["strain", "mean_MPa", "std_MPa", "min_MPa", "max_MPa", "specimens",
                      f"seed_{SEED}_MPa"]
    rows = np.array([[float(x) if x not in ("", "nan") else np.nan for x in line.split(",")]
                     for line in lines[1:]])
    assert rows.shape[0] >= 2 and np.all(np.diff(rows[:, 0]) > 0.0)
    ok = rows[:, 5] == 1
    assert ok.any()
    # one specimen: mean, min, max and the specimen's own column coincide
    np.testing.assert_allclose(rows[ok, 1], rows[ok, 6], rtol=1e-9)
    np.testing.assert_allclose(rows[ok, 3], rows[ok, 4], rtol=1e-9)


# --- determinism and interruption ----------------------------------------------------------


def test_same_seed_same_threads_gives_the_same_run(specimen_run, small_cfg, tmp_path):
    again = run_specimen(small_cfg, SEED, tmp_path / "again")
    for stage in STAGE_NAMES:
        first = read_series(_h5(specimen_run), stage)
        second = read_series(tmp_path / "again" / "run.h5", stage)
        assert first.keys() == second.keys()
        for key in first:
            np.testing.assert_array_equal(first[key], second[key], err_msg=f"{stage}/{key}")
    assert again["stress_at_strain"] == specimen_run.summary["stress_at_strain"]
    assert again["numerics"]["steps"] == specimen_run.summary["numerics"]["steps"]


def test_recording_to_memory_or_to_the_run_file_gives_the_same_run(specimen_run, staged):
    """The stages driven one by one (conftest ``staged``) and ``run_specimen``: one run."""
    for stage in STAGE_NAMES:
        on_disk = read_series(_h5(specimen_run), stage)
        in_memory = staged.record.arrays(stage)
        for key in on_disk:
            np.testing.assert_array_equal(on_disk[key], in_memory[key],
                                          err_msg=f"{stage}/{key}")


def test_interrupted_compaction_leaves_a_readable_run_file(specimen_run, small_cfg, tmp_path,
                                                            monkeypatch):
    original = compaction.run

    def interrupted(ctx, pop, *args, **kwargs):
        record, samples = ctx.record, []

        def record_three(stage, sample):  # Ctrl-C just after the third compaction sample
            record(stage, sample)
            samples.append(stage)
            if samples.count(compaction.NAME) == 3:
                raise KeyboardInterrupt

        ctx.record = record_three
        return original(ctx, pop, *args, **kwargs)

    monkeypatch.setattr(compaction, "run", interrupted)
    out = tmp_path / "stopped"
    with pytest.raises(KeyboardInterrupt):
        run_specimen(small_cfg, SEED, out)
    path = out / "run.h5"
    assert read_provenance(path)["status"] == "interrupted"
    for stage in ("deposition", "strike_off"):  # intact: the same as the finished run's
        done = read_series(_h5(specimen_run), stage)
        kept = read_series(path, stage)
        for key in done:
            np.testing.assert_array_equal(kept[key], done[key], err_msg=f"{stage}/{key}")
    kept = read_series(path, compaction.NAME)
    done = read_series(_h5(specimen_run), compaction.NAME)
    assert kept["time_s"].size == 3
    np.testing.assert_array_equal(kept["load_N"], done["load_N"][:3])
    with h5py.File(path, "r") as h5:
        assert len(h5["deposition/snapshots"]) >= 2
    assert not (out / "summary.json").exists()


@pytest.mark.parametrize("dt", [1e-3, 2e-2])
def test_a_pour_that_blows_up_stops_before_the_strike_off_hides_it(small_cfg, tmp_path, dt):
    """A step far above the stable one flings particles out of the mould within a few hundred
    steps, fewer than the engine's check interval: the check before the strike-off removes
    anything stops the run (otherwise a near-empty mould would be 'compacted')."""
    cfg = with_changes(small_cfg, {"numerics": {"time_step": {"policy": "fixed", "fixed_s": dt}}})
    with pytest.raises(EngineHealthError, match="energy blow-up"):
        run_specimen(cfg, SEED, tmp_path / "run")


def test_an_effect_in_the_config_acts_in_the_specimen_run(specimen_run, small_cfg, tmp_path):
    """contact.effects reaches the engine, with its sign: a meniscus strong against the
    particles' weight (γ = 5 N/m, a test value: the pull 4πR*γ ≈ 0.3 N against 0.075 N of an
    18 mm glass sphere, a Bond number near 4) holds the particles where they meet, so the press
    leaves the bed looser (cohesive granular beds compact less). Measured on this specimen,
    seeds 1-3: final porosity +0.033 to +0.035. At 0.5 N/m the change has no sign (seeds 1-4:
    −0.002 to +0.009): the paste's yield dominates. The record says which effects were on."""
    cfg = with_changes(small_cfg, {"contact": {"effects": {
        "capillary": {"surface_tension_N_per_m": 5.0}}}})
    summary = run_specimen(cfg, SEED, tmp_path / "capillary")
    assert summary["config_sha256"] != specimen_run.summary["config_sha256"]
    assert summary["final_porosity"] > specimen_run.summary["final_porosity"] + 0.01
    config = read_provenance(tmp_path / "capillary" / "run.h5")["config"]
    assert config["contact"]["effects"]["capillary"] == {
        "surface_tension_N_per_m": 5.0, "bridge_volume_m3": None, "contact_angle_rad": 0.0}


def test_one_and_two_threads_give_the_same_specimen_bit_for_bit(small_cfg, tmp_path,
                                                                monkeypatch):
    """docs/engine.md: a run is the same bit for bit on any thread count. The small specimen has
    fewer particles than the engine's serial threshold, so the threshold is lifted here: every
    stage's kernels run on two threads (the pour, the strike-off, the rest, the press)."""
    import numba

    from pcdem_cli.engine import simulation

    if numba.config.NUMBA_NUM_THREADS < 2:
        pytest.skip("needs two cores: the claim is about 1 against 2 threads")
    monkeypatch.setattr(simulation, "SERIAL_BELOW", 0)
    before = numba.get_num_threads()
    runs = {}
    try:
        for threads in (1, 2):
            numba.set_num_threads(threads)
            runs[threads] = run_specimen(small_cfg, SEED, tmp_path / f"threads_{threads}")
    finally:
        numba.set_num_threads(before)
    assert runs[2]["numerics"]["threads"] == 2 and runs[1]["numerics"]["threads"] == 1
    for run in runs.values():
        del run["numerics"]["threads"]
    assert _timeless(runs[1]) == _timeless(runs[2])
    one = read_series(tmp_path / "threads_1" / "run.h5", compaction.NAME)
    two = read_series(tmp_path / "threads_2" / "run.h5", compaction.NAME)
    for key in ("load_N", "plate_z_m", "kinetic_energy_J"):
        np.testing.assert_array_equal(one[key], two[key])


def _timeless(value):
    """``value`` without its wall times and throughputs (all a thread count may change)."""
    if isinstance(value, dict):
        return {k: _timeless(v) for k, v in value.items()
                if "wall" not in k and not k.endswith("_per_s")}
    if isinstance(value, list):
        return [_timeless(v) for v in value]
    return value
