"""The two-sphere calibration with named effects: the Burger law refitted on the calibration's
fit speed with the effects a diagnosis named (``pcdem calibrate shyshko --effects``).

By default the effects are held at the file's values (the diagnosis fitted them on two speeds
or more) and the law is refitted with them on the fit speed, as the paper calibrates the law
on one speed. The law starts from the file's Burger values (the diagnosis's refit, when the
file has them) and from the law-alone calibration's optimum; the lower cost is kept.

With ``refit_effects`` the effects are fitted too, from the file's values, their fitted
fields and bounds those of the diagnosis (``candidates.TWO_SPHERE``). One speed does not pin
the split between a film's yield and its viscosity, so that fit lands in whichever valley its
start leads to (measured on the shipped reference: from the law-alone optimum, or from the
diagnosis's values to three figures, it predicts 10 mm/min at R² 0.71; from the same values
to full precision at 0.986; held, every speed at 0.977-0.989 from each of five starts;
docs/calibration.md).
"""

import dataclasses

from ..calibrate.burger_fit import r_squared
from ..calibrate.shyshko import Calibration, EffectsFit
from .candidates import TWO_SPHERE, holding
from .two_sphere_fit import fit_effects


def calibrate_with_effects(cal: Calibration, effects: dict[str, dict], burger: dict | None,
                           source: str, refit_effects: bool = False) -> Calibration:
    """``cal`` with ``with_effects``: the law refitted on ``cal.fit_speed`` with ``effects``
    held (or fitted too: ``refit_effects``)."""
    cands = tuple(holding(TWO_SPHERE[name], cal.setup) for name in effects)
    if not refit_effects:  # the file's values; what the setup holds (a bridge volume) wins
        cands = tuple(dataclasses.replace(c, fitted=(), fixed={
            **{k: v for k, v in effects[c.effect].items() if v is not None}, **c.fixed})
            for c in cands)
    starts = [cal.fit.params] + ([{**cal.fit.params, **burger}] if burger else [])
    fit = fit_effects(cands, effects, starts, [cal.data.curves[cal.fit_speed]], cal.setup)
    model = {s: fit.force(cal.data.curves[s], cal.setup) for s in cal.data.speeds()}
    r2 = {s: r_squared(model[s], cal.data.curves[s].force_N) for s in cal.data.speeds()}
    return dataclasses.replace(cal, with_effects=EffectsFit(fit.effects, fit.burger, model, r2,
                                                            source, refit_effects))
