"""From a press log to the stress-strain curve, exactly as the paper's test method (§2.4, §3.1).

- stress = load / theoretical cross-section of the specimen (the Ø100 mm mould, not the plate);
- the measurement starts at the pre-load (0.0127 MPa): strain = displacement after that point /
  original specimen height (200 mm);
- the test stops at 10 kN or 40 mm of displacement, whichever comes first;
- Phase I curves are filtered so that only points with a stress increment are kept (§3.1): a
  point survives if its stress exceeds every stress kept before it.

The same function processes measured logs and simulated plate records, so the two are compared
on equal terms.
"""

import math
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class PressTest:
    """The constants of the test method, SI (defaults: paper §2.3-2.4)."""

    mould_diameter_m: float = 0.100
    specimen_height_m: float = 0.200
    preload_Pa: float = 0.0127e6
    stop_load_N: float = 10.0e3
    stop_displacement_m: float = 0.040

    @property
    def area_m2(self) -> float:
        return math.pi * self.mould_diameter_m**2 / 4.0


@dataclass(frozen=True)
class StressStrain:
    strain: np.ndarray
    stress_Pa: np.ndarray
    stop_reason: str  # "load", "displacement", "end of record" or "pre-load not reached"


def process_press_log(
    displacement_m: np.ndarray, load_N: np.ndarray, test: PressTest, keep_increments: bool = True
) -> StressStrain:
    """Stress-strain curve of one press record (samples in time order)."""
    displacement_m = np.asarray(displacement_m, float)
    load_N = np.asarray(load_N, float)
    end, reason = _stop_index(displacement_m, load_N, test)
    stress = load_N[:end] / test.area_m2
    reached = np.flatnonzero(stress >= test.preload_Pa)
    if reached.size == 0:
        return StressStrain(np.empty(0), np.empty(0), "pre-load not reached")
    start = reached[0]
    strain = (displacement_m[start:end] - displacement_m[start]) / test.specimen_height_m
    stress = stress[start:]
    if keep_increments:
        keep = stress_increments(stress)
        strain, stress = strain[keep], stress[keep]
    return StressStrain(strain, stress, reason)


def _stop_index(displacement_m, load_N, test: PressTest) -> tuple[int, str]:
    """One past the first sample at which a stop criterion holds (that sample is kept)."""
    by_load = np.flatnonzero(load_N >= test.stop_load_N)
    by_disp = np.flatnonzero(displacement_m - displacement_m[0] >= test.stop_displacement_m)
    first_load = by_load[0] if by_load.size else math.inf
    first_disp = by_disp[0] if by_disp.size else math.inf
    if first_load == first_disp == math.inf:
        return displacement_m.size, "end of record"
    if first_load <= first_disp:
        return int(first_load) + 1, "load"
    return int(first_disp) + 1, "displacement"


def stress_increments(stress: np.ndarray) -> np.ndarray:
    """Mask of the points whose stress exceeds all earlier kept points (§3.1 filter)."""
    keep = np.zeros(stress.size, dtype=bool)
    best = -math.inf
    for k, s in enumerate(stress):
        if s > best:
            keep[k] = True
            best = s
    return keep


def stress_at_strain(curve: StressStrain, strain: float) -> float | None:
    """Stress (Pa) at ``strain`` by linear interpolation; None outside the recorded range."""
    if curve.strain.size < 2 or not curve.strain[0] <= strain <= curve.strain[-1]:
        return None
    return float(np.interp(strain, curve.strain, curve.stress_Pa))


def strain_at_stress(curve: StressStrain, stress_Pa: float) -> float | None:
    """First strain at which the curve reaches ``stress_Pa`` (linear between samples); None if
    it never does. In the abrupt rise this is the well-conditioned reading: there a strain
    shift of a few thousandths changes the stress at a fixed strain by a factor of two."""
    above = np.flatnonzero(curve.stress_Pa >= stress_Pa)
    if above.size == 0:
        return None
    k = int(above[0])
    if k == 0:
        return float(curve.strain[0])
    s0, s1 = curve.stress_Pa[k - 1], curve.stress_Pa[k]
    return float(curve.strain[k - 1] + (stress_Pa - s0) / (s1 - s0)
                 * (curve.strain[k] - curve.strain[k - 1]))
