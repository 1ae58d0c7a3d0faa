"""The two-sphere calibration with named effects: the Burger law and the effects a diagnosis
named, fitted together on the calibration's fit speed (``pcdem calibrate shyshko --effects``).

The fit starts from the effects file's values, once with its Burger values (the diagnosis's
refit, when the file has them) and once from the law-alone calibration's optimum; the effects'
fitted fields and bounds are those of the diagnosis (``candidates.TWO_SPHERE``).
"""

import dataclasses

from ..calibrate.burger_fit import r_squared
from ..calibrate.shyshko import Calibration, EffectsFit
from .candidates import TWO_SPHERE, holding
from .two_sphere_fit import fit_effects


def calibrate_with_effects(cal: Calibration, effects: dict[str, dict], burger: dict | None,
                           source: str) -> Calibration:
    """``cal`` with ``with_effects``: the law and ``effects`` fitted on ``cal.fit_speed``."""
    cands = tuple(holding(TWO_SPHERE[name], cal.setup) for name in effects)
    starts = [cal.fit.params] + ([{**cal.fit.params, **burger}] if burger else [])
    fit = fit_effects(cands, effects, starts, [cal.data.curves[cal.fit_speed]], cal.setup)
    model = {s: fit.force(cal.data.curves[s], cal.setup) for s in cal.data.speeds()}
    r2 = {s: r_squared(model[s], cal.data.curves[s].force_N) for s in cal.data.speeds()}
    return dataclasses.replace(cal, with_effects=EffectsFit(fit.effects, fit.burger, model, r2,
                                                            source))
