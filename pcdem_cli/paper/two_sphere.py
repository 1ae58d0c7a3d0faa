"""The paper's §5 as one task: the two-sphere calibration at 200 mm/min, the diagnosis of what
the law misses and the calibration with the named effects, each into its own folder.

The three steps are the commands ``pcdem calibrate shyshko``, ``pcdem diagnose shyshko`` and
``pcdem calibrate shyshko --effects`` on the same data, written as those commands write them;
each step's JSON marks it done, so a rerun after an interruption starts at the first step not
done. The task runs in a worker process of ``pcdem paper`` like a specimen (one Numba thread,
a failure recorded in the folder's ``error.json``, never raised).
"""

from dataclasses import dataclass
from pathlib import Path

import numba

from ..io.json_files import read_json

CALIBRATION, DIAGNOSIS, WITH_EFFECTS = "calibration", "diagnosis", "calibration_with_effects"
DONE_FILE = {CALIBRATION: "calibration.json", DIAGNOSIS: "diagnosis.json",
             WITH_EFFECTS: "calibration.json"}
FIT_SPEED = 200.0  # mm/min: the paper fits Table 2 on Shyshko's 200 mm/min curve (§5)
REFERENCE_LABEL = "the shipped reference (squeeze flow)"


@dataclass(frozen=True)
class TwoSphereStarts:
    """Multi-start counts: the commands' defaults, or fewer for ``pcdem paper --quick`` (the
    diagnosis's: the calibration's 16 take seconds, and with 4 the law alone lands in a poorer
    optimum, R² 0.01 instead of 0.53 at 200 mm/min, which the calibration with the named
    effects starts from)."""
    calibration: int = 16
    diagnosis: int = 12

    @classmethod
    def quick(cls) -> "TwoSphereStarts":
        return cls(calibration=16, diagnosis=4)


def step_done(folder: Path, step: str) -> bool:
    return (folder / step / DONE_FILE[step]).is_file()


def run_two_sphere(folder: str, data: str | None, starts: TwoSphereStarts) -> str:
    """Worker side: the steps not done yet, into ``folder``/<step>. DONE or FAILED."""
    from ..sweep.execute import recorded_run

    numba.set_num_threads(1)
    return recorded_run(Path(folder), lambda: _steps(Path(folder), data, starts))


def _steps(root: Path, data: str | None, starts: TwoSphereStarts) -> None:
    from ..calibrate.outputs import write_calibration
    from ..calibrate.shyshko import calibrate_shyshko
    from ..calibrate.two_sphere_setup import TwoSphereSetup
    from ..data import shyshko_reference_csv
    from ..diagnose.effects_calibration import calibrate_with_effects
    from ..diagnose.effects_file import read_effects
    from ..diagnose.outputs import write_diagnosis
    from ..diagnose.shyshko import diagnose_shyshko
    from ..io.two_sphere_csv import read_two_sphere

    label = REFERENCE_LABEL if data is None else data
    measured = read_two_sphere(shyshko_reference_csv() if data is None else Path(data))
    setup = TwoSphereSetup()
    if not (step_done(root, CALIBRATION) and step_done(root, WITH_EFFECTS)):
        cal = calibrate_shyshko(measured, FIT_SPEED, setup, starts.calibration)
        write_calibration(cal, root / CALIBRATION, label)
    if not step_done(root, DIAGNOSIS):
        # one process: the task holds one slot of the paper's pool
        d = diagnose_shyshko(measured, None, starts.diagnosis, 0, setup, workers=1)
        write_diagnosis(d, root / DIAGNOSIS, label)
    if not step_done(root, WITH_EFFECTS):
        diagnosis = read_json(root / DIAGNOSIS / "diagnosis.json")
        if diagnosis["named_effects"]:  # none named: the law alone is all there is to fit
            effects = root / DIAGNOSIS / "diagnosed_contact.yaml"
            named, burger_start = read_effects(effects)
            # named relative to the paper's folder, as its other outputs are
            source = effects.relative_to(root.parent).as_posix()
            cal = calibrate_with_effects(cal, named, burger_start, source)
        write_calibration(cal, root / WITH_EFFECTS, label)
