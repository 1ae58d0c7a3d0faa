"""The two-sphere calibration of paper §5: fit the Burger law at one speed, predict the others.

Table 2 was fitted on Shyshko et al.'s 200 mm/min curve and validated on 100, 50, 20 and
10 mm/min (R² 0.975, 0.97, 0.936, 0.947, 0.935). This module does the same on any data set in
the two-sphere CSV format, and also runs Table 2's own parameters through the same protocol so
the distance between the published and the fitted parameters is visible.
"""

from dataclasses import dataclass

import numpy as np

from ..config.contact import ContactConfig
from ..errors import UserError
from ..io.two_sphere_csv import TwoSphereData
from ..laws import burger
from .burger_fit import FitResult, fit_curve, model_force, r_squared
from .two_sphere_setup import TwoSphereSetup

PAPER_R2 = {200.0: 0.975, 100.0: 0.97, 50.0: 0.936, 20.0: 0.947, 10.0: 0.935}  # §5
TABLE2 = burger.Params().model_dump()  # the schema's defaults are Table 2


@dataclass(frozen=True)
class EffectsFit:
    """The law refitted with named effects (``pcdem calibrate shyshko --effects``)."""
    effects: dict[str, dict]  # effect -> its Params fields (held, or fitted: ``refitted``)
    burger: dict[str, float]
    model: dict[float, np.ndarray]  # force at every measured sample
    r2: dict[float, float]
    source: str  # the effects file
    refitted: bool = False  # the effects fitted with the law (else held at the file's values)


@dataclass(frozen=True)
class Calibration:
    data: TwoSphereData
    setup: TwoSphereSetup
    fit_speed: float
    fit: FitResult
    model: dict[float, np.ndarray]  # fitted law, force at every measured sample
    model_table2: dict[float, np.ndarray]
    r2: dict[float, float]
    r2_table2: dict[float, float]
    with_effects: EffectsFit | None = None


def calibrate_shyshko(
    data: TwoSphereData,
    fit_speed: float = 200.0,
    setup: TwoSphereSetup = TwoSphereSetup(),
    starts: int = 16,
    seed: int = 0,
) -> Calibration:
    if fit_speed not in data.curves:
        speeds = ", ".join(f"{s:g}" for s in data.speeds())
        raise UserError(
            f"{data.source}: --fit-speed {fit_speed:g} mm/min is not in the data; "
            f"speeds present: {speeds}"
        )
    # Table 2 holds absolute values for the Carbopol of the test: K = 1 here
    template = burger.pack(ContactConfig(scaling_K=1.0))
    result = fit_curve(data.curves[fit_speed], setup, template, TABLE2, starts, seed)
    model, model_t2, r2, r2_t2 = {}, {}, {}, {}
    for speed in data.speeds():
        curve = data.curves[speed]
        model[speed] = model_force(result.params, curve, setup, template)
        model_t2[speed] = model_force(TABLE2, curve, setup, template)
        r2[speed] = r_squared(model[speed], curve.force_N)
        r2_t2[speed] = r_squared(model_t2[speed], curve.force_N)
    return Calibration(data, setup, fit_speed, result, model, model_t2, r2, r2_t2)


NEAR_CONTACT = 0.1  # "near contact": separation below this fraction of the largest one


def branch_gaps(cal: Calibration) -> list[dict]:
    """Where the model misses: residual (measured − model) by branch and by region.

    A pre-diagnosis in a researcher's words. Each speed's record is split into its separation
    branch (before the largest gap) and approach branch, and each of those into the region
    near contact and the open gap; per region the mean and rms residual relative to the
    measured peak, and whether the measured force is stronger or weaker than the model's.
    """
    rows = []
    for speed in cal.data.speeds():
        curve = cal.data.curves[speed]
        turn = int(np.argmax(curve.separation_m))
        residual = curve.force_N - cal.model[speed]
        peak = float(np.abs(curve.force_N).max())
        near = curve.separation_m < NEAR_CONTACT * curve.separation_m[turn]
        index = np.arange(curve.force_N.size)
        for branch, in_branch in (("separation", index <= turn), ("approach", index > turn)):
            for region, in_region in (("near contact", near), ("open gap", ~near)):
                part = in_branch & in_region
                if not part.any():
                    continue
                r, f = residual[part], curve.force_N[part]
                stronger = np.mean(r * np.sign(f)) > 0  # measured |F| above the model's
                rows.append({
                    "speed_mm_per_min": speed,
                    "branch": branch,
                    "region": region,
                    "measured_vs_model": "stronger" if stronger else "weaker",
                    "mean_gap_of_peak": float(r.mean()) / peak,
                    "rms_gap_of_peak": float(np.sqrt(np.mean(r**2))) / peak,
                })  # fmt: skip
    return rows
