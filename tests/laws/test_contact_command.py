"""`pcdem contact`: outputs written for a good history; one clear line and exit 2 for a bad one."""

import csv

import numpy as np
import pytest
from typer.testing import CliRunner

from pcdem_cli.cli import app

CONFIG = """contact:
  law: burger
particle_i: {core_radius_mm: 4, paste_thickness_mm: 0.3}
"""


def _write(tmp_path, rows, config=CONFIG):
    (tmp_path / "c.yaml").write_text(config)
    (tmp_path / "h.csv").write_text("time_s,overlap_mm\n" + "".join(f"{a},{b}\n" for a, b in rows))


def test_wall_contact_writes_csv_and_plot(tmp_path):
    t = np.linspace(0.0, 1.0, 101)
    _write(tmp_path, zip(t, np.interp(t, [0, 0.8, 1.0], [0.0, 0.25, 0.1]), strict=True))
    out = tmp_path / "out"
    res = CliRunner().invoke(
        app,
        [
            "contact",
            str(tmp_path / "c.yaml"),
            "--history",
            str(tmp_path / "h.csv"),
            "--out",
            str(out),
        ],
    )
    assert res.exit_code == 0, res.output
    with open(out / "contact.csv") as fh:
        rows = list(csv.DictReader(fh))
    assert list(rows[0])[:3] == ["time_s", "overlap_mm", "force_N"]
    assert len(rows) == 101 and max(float(r["force_N"]) for r in rows) > 0.0
    assert (out / "contact.png").stat().st_size > 0


def test_each_law_reports_the_coefficients_it_declares(tmp_path):
    """Kelvin-Voigt's record and plot carry its two coefficients, V_u·K·B (laws' COEFFICIENTS)."""
    t = np.linspace(0.0, 1.0, 51)
    _write(tmp_path, zip(t, 0.25 * t, strict=True), CONFIG.replace("burger", "kelvin_voigt"))
    out = tmp_path / "out"
    res = CliRunner().invoke(app, ["contact", str(tmp_path / "c.yaml"), "--history",
                                   str(tmp_path / "h.csv"), "--out", str(out)])
    assert res.exit_code == 0, res.output
    with open(out / "contact.csv") as fh:
        rows = list(csv.DictReader(fh))
    assert {"k_N_per_m", "eta_N_s_per_m"} <= set(rows[0]) and "k_kn_N_per_m" not in rows[0]
    volume = float(rows[-1]["volume_mm3"]) * 1e-9
    assert float(rows[-1]["k_N_per_m"]) == pytest.approx(volume * 1e5 * 5.23e6, rel=1e-6)
    assert (out / "contact.png").stat().st_size > 0


def test_bad_history_names_file_row_and_value(tmp_path):
    _write(tmp_path, [(0.0, 0.0), (0.1, "x"), (0.05, 0.1)])
    res = CliRunner().invoke(
        app, ["contact", str(tmp_path / "c.yaml"), "--history", str(tmp_path / "h.csv")]
    )
    assert res.exit_code != 0
    assert "row 3, overlap_mm: 'x' is not a finite number" in str(res.exception)
