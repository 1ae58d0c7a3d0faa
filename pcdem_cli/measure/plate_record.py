"""A simulated specimen's plate record read as the press log of the test method."""

import numpy as np

from ..units import KN, MM, MPA
from .press_curve import PressTest, StressStrain, process_press_log

#: strains at which the summaries report the stress
REPORTED_STRAINS = (0.05, 0.10, 0.15)


def press_test(cfg) -> PressTest:
    """The test method's constants of a ``MixConfig``."""
    return press_test_from_dict(cfg.model_dump(mode="json"))


def press_test_from_dict(config: dict) -> PressTest:
    """The same test from a resolved config as a plain dict (as a run file stores it)."""
    g, comp = config["geometry"], config["protocol"]["compaction"]
    return PressTest(mould_diameter_m=g["mould"]["diameter_mm"] * MM,
                     specimen_height_m=g["mould"]["height_mm"] * MM,
                     preload_Pa=comp["preload_MPa"] * MPA, stop_load_N=comp["stop_load_kN"] * KN,
                     stop_displacement_m=comp["stop_displacement_mm"] * MM)


def simulated_curve(series: dict[str, np.ndarray], test: PressTest) -> StressStrain:
    """The plate record processed as the press log of the test method (``press_curve``).

    The record is cut at the pre-load first, so the displacement stop counts from there, as the
    run's own stop criterion does."""
    stress = series["load_N"] / test.area_m2
    start = int(np.argmax(stress >= test.preload_Pa)) if np.any(stress >= test.preload_Pa) else 0
    return process_press_log(series["displacement_m"][start:], series["load_N"][start:], test)
