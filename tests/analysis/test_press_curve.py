"""The paper's press processing (§2.4, §3.1), envelopes, and the measured-data reader."""

import numpy as np
import pytest

from pcdem_cli.analysis.compaction_plot import plot_compaction
from pcdem_cli.analysis.envelope import ensemble
from pcdem_cli.errors import UserError
from pcdem_cli.io.compaction_csv import read_measured
from pcdem_cli.measure.press_curve import (
    PressTest,
    StressStrain,
    process_press_log,
    stress_at_strain,
    stress_increments,
)

TEST = PressTest()
AREA = np.pi * 0.1**2 / 4  # the mould's section, not the Ø95 mm plate


def test_preload_sets_the_origin_of_strain_and_stress_uses_the_mould_section():
    d = np.linspace(0.0, 0.03, 301)  # m
    load = 2.0e3 * d / 0.03  # N, linear to 2 kN
    curve = process_press_log(d, load, TEST)
    preload_load = 0.0127e6 * AREA  # 99.7 N
    d0 = d[np.flatnonzero(load >= preload_load)[0]]
    assert curve.strain[0] == 0.0
    assert curve.stress_Pa[0] >= 0.0127e6
    np.testing.assert_allclose(curve.strain, (d[d >= d0] - d0) / 0.2)
    np.testing.assert_allclose(curve.stress_Pa, load[d >= d0] / AREA)
    assert curve.stop_reason == "end of record"


def test_stops_at_10_kN_or_40_mm_whichever_first():
    d = np.linspace(0.0, 0.05, 501)
    by_load = process_press_log(d, 12e3 * d / 0.03, TEST)  # 10 kN at 25 mm
    assert by_load.stop_reason == "load"
    assert by_load.stress_Pa[-1] * AREA >= 10e3 > by_load.stress_Pa[-2] * AREA
    by_disp = process_press_log(d, 5e3 * d / 0.05, TEST)  # never 10 kN
    assert by_disp.stop_reason == "displacement"
    assert by_disp.strain[-1] * 0.2 <= 0.04 + 1e-12


def test_only_points_with_a_stress_increment_are_kept():
    stress = np.array([1.0, 2.0, 1.5, 1.9, 2.5, 2.5, 3.0, 0.5, 3.1])
    assert stress_increments(stress).tolist() == [1, 1, 0, 0, 1, 0, 1, 0, 1]
    d = np.linspace(0, 0.01, stress.size)
    curve = process_press_log(d, stress * 1e3, TEST)
    assert np.all(np.diff(curve.stress_Pa) > 0)
    raw = process_press_log(d, stress * 1e3, TEST, keep_increments=False)
    assert raw.stress_Pa.size == stress.size


def test_preload_never_reached():
    curve = process_press_log(np.linspace(0, 0.01, 5), np.full(5, 10.0), TEST)
    assert curve.stop_reason == "pre-load not reached" and curve.strain.size == 0


def test_stress_at_strain_interpolates_inside_the_range_only():
    c = StressStrain(np.array([0.0, 0.1]), np.array([0.0, 1e6]), "x")
    assert stress_at_strain(c, 0.05) == pytest.approx(5e5)
    assert stress_at_strain(c, 0.15) is None


def test_ensemble_statistics_by_hand():
    a = StressStrain(np.array([0.0, 0.2]), np.array([0.0, 2.0]), "x")
    b = StressStrain(np.array([0.0, 0.1]), np.array([0.0, 4.0]), "x")
    e = ensemble([a, b], n_grid=3)  # strains 0, 0.1, 0.2
    np.testing.assert_allclose(e.strain, [0.0, 0.1, 0.2])
    np.testing.assert_allclose(e.count, [2, 2, 1])
    np.testing.assert_allclose(e.mean_Pa, [0.0, 2.5, 2.0])
    np.testing.assert_allclose(e.min_Pa, [0.0, 1.0, 2.0])
    np.testing.assert_allclose(e.max_Pa, [0.0, 4.0, 2.0])
    np.testing.assert_allclose(e.std_Pa, [0.0, np.std([1.0, 4.0], ddof=1), 0.0])


def _write(path, text):
    path.write_text(text)
    return path


def test_reader_recognises_raw_processed_and_digitised(tmp_path):
    t = np.arange(0, 60, 0.2)
    d = t * 20 / 60  # 20 mm/min, in mm
    load = 0.25 * d  # kN
    raw = "time_s,displacement_mm,load_kN\n" + "".join(
        f"{a:.1f},{b:.4f},{c:.5f}\n" for a, b, c in zip(t, d, load, strict=True)
    )
    _write(tmp_path / "s1.csv", raw)
    _write(tmp_path / "s2.csv", "strain,stress_MPa\n0,0\n0.1,0.5\n0.05,0.2\n")
    _write(tmp_path / "s3.csv", "0.0,0.0\n0.12,0.9\n")  # WebPlotDigitizer: no header
    specimens = read_measured(tmp_path)
    assert [s.layout for s in specimens] == ["raw", "processed", "digitised"]
    assert specimens[0].curve.stress_Pa[0] >= 0.0127e6
    assert specimens[1].curve.strain.tolist() == [0.0, 0.05, 0.1]  # sorted by strain
    assert specimens[2].curve.stress_Pa[-1] == pytest.approx(0.9e6)
    e = ensemble([s.curve for s in specimens])
    plot_compaction(tmp_path / "c.png", "test", measured=e, simulated={"model": e})
    assert (tmp_path / "c.png").stat().st_size > 10_000


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("strain,stress_MPa\n0,0\n12,0.5\n", "row 3: strain = 12: strain is a fraction (0-1)"),
        ("strain,stress_MPa\n0,0\n0.1,x\n", "row 3: stress_MPa = 'x': not a number"),
        ("strain,stress\n0,0\n0.1,1\n", "header strain, stress is none of the known layouts"),
        ("time_s,displacement_mm,load_kN\n0,0,0\n1,1,0.001\n", "never reaches the pre-load"),
        ("time_s,displacement_mm,load_kN\n0,0,0\n0,1,1\n", "row 3: time_s = 0 after 0"),
        ("strain,stress_MPa\n0.1,1\n", "1 data row(s); a curve needs at least 2"),
    ],
)
def test_reader_errors_name_file_row_and_value(tmp_path, text, message):
    path = _write(tmp_path / "bad.csv", text)
    with pytest.raises(UserError) as info:
        read_measured(path)
    (line,) = info.value.lines
    assert line.startswith(str(path)) and message in line
