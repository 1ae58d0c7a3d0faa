"""Measured compaction curves: one CSV per specimen, one folder per mix.

Three layouts are recognised from the header:

- a raw press log, columns ``time_s, displacement_mm, load_kN``: processed exactly as the
  paper's test method (``measure.press_curve``: pre-load, strain on 200 mm, stop criteria,
  stress-increment filter);
- an already processed curve, columns ``strain, stress_MPa``;
- a WebPlotDigitizer export: two numeric columns and no header, read as strain (a fraction)
  and stress (MPa) — digitise with those axes. Points are sorted by strain.

Strain is a fraction: a curve whose strain exceeds 1 is refused with a hint, since a digitised
axis in percent is the usual cause.
"""

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import UserError
from ..measure.press_curve import PressTest, StressStrain, process_press_log
from ..units import KN, MM, MPA
from .csv_rows import csv_files, is_number, number, read_csv_rows

RAW = ("time_s", "displacement_mm", "load_kN")
PROCESSED = ("strain", "stress_MPa")


@dataclass(frozen=True)
class MeasuredSpecimen:
    name: str  # file stem
    layout: str  # "raw", "processed" or "digitised"
    curve: StressStrain


def read_measured(path: str | Path, test: PressTest = PressTest()) -> list[MeasuredSpecimen]:
    """Every ``*.csv`` of a folder (or one file), each a specimen; UserError on a bad file."""
    files = csv_files(path)
    return [_read_specimen(f, test) for f in files]


def _read_specimen(file: Path, test: PressTest) -> MeasuredSpecimen:
    header, rows = read_csv_rows(file)
    if all(c in header for c in RAW):
        return MeasuredSpecimen(file.stem, "raw", _raw(file, header, rows, test))
    if all(c in header for c in PROCESSED):
        columns = [header.index(c) for c in PROCESSED]
        return MeasuredSpecimen(file.stem, "processed", _processed(file, columns, rows))
    if len(header) >= 2 and is_number(header[0]) and is_number(header[1]):
        rows = [(1, header), *rows]  # no header: the first line is data
        return MeasuredSpecimen(file.stem, "digitised", _processed(file, [0, 1], rows))
    raise UserError(
        f"{file}: row 1: header {', '.join(header) or '(empty)'} is none of the known layouts; "
        f"allowed: {', '.join(RAW)} (raw press log), {', '.join(PROCESSED)} (processed curve), "
        "or two numeric columns strain, stress_MPa without header (WebPlotDigitizer)"
    )


def _columns(file, rows, index, names) -> list[np.ndarray]:
    values = [[number(file, n, cells, k, c) for k, c in zip(index, names, strict=True)]
              for n, cells in rows]  # fmt: skip
    if len(values) < 2:
        raise UserError(f"{file}: {len(values)} data row(s); a curve needs at least 2")
    return list(np.array(values).T)


def _raw(file, header, rows, test: PressTest) -> StressStrain:
    t, d, f = _columns(file, rows, [header.index(c) for c in RAW], RAW)
    back = np.flatnonzero(np.diff(t) <= 0.0)
    if back.size:
        k = back[0] + 1
        raise UserError(f"{file}: row {rows[k][0]}: time_s = {t[k]:g} after {t[k - 1]:g}: "
                        "time must increase")  # fmt: skip
    curve = process_press_log(d * MM, f * KN, test)
    if curve.strain.size < 2:
        raise UserError(
            f"{file}: the load never reaches the pre-load of {test.preload_Pa / MPA:g} MPa "
            f"({test.preload_Pa * test.area_m2 / KN:.4f} kN on the Ø{test.mould_diameter_m / MM:g} "
            "mm section): nothing to compare"
        )
    return curve


def _processed(file, index, rows) -> StressStrain:
    strain, stress = _columns(file, rows, index, PROCESSED)
    if strain.max() > 1.0:
        k = int(np.argmax(strain))
        raise UserError(
            f"{file}: row {rows[k][0]}: strain = {strain[k]:g}: strain is a fraction (0-1); "
            "if your axis is in %, divide by 100"
        )
    order = np.argsort(strain, kind="stable")
    return StressStrain(strain[order], stress[order] * MPA, "as given")
