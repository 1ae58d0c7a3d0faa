"""Measured-like two-sphere data from pcdem's own contact model, with chosen effects switched on.

Unlike the squeeze-flow reference (an independent physical model), this data set is the Burger
law itself — Table 2 as printed (K = 1: the Carbopol of the test) unless other values are given
— plus the effects of ``laws/effects`` asked for, driven through the reference's separation
histories (same speeds, same samples) and with Gaussian noise of ``noise_fraction`` × each
curve's largest |F|. It is what the diagnosis is tested on: data in which an effect is hidden.
"""

from dataclasses import dataclass, field

import numpy as np
from pydantic import ValidationError

from ..calibrate.burger_fit import model_force
from ..calibrate.shyshko import TABLE2
from ..calibrate.two_sphere_setup import TwoSphereSetup
from ..config.contact import ContactConfig
from ..errors import UserError
from ..io.two_sphere_csv import TwoSphereCurve, TwoSphereData
from ..laws import burger
from ..laws.effects import registry as effect_registry


@dataclass(frozen=True)
class ModelRecipe:
    effects: dict = field(default_factory=dict)  # effect name -> its Params fields
    burger: dict = field(default_factory=lambda: dict(TABLE2))
    noise_fraction: float = 0.01
    seed: int = 0

    def describe(self) -> dict:
        return {"model": "pcdem burger law + effects", "effects": self.effects,
                "burger": self.burger, "noise_fraction": self.noise_fraction,
                "seed": self.seed}


def packed_effects(effects: dict) -> np.ndarray:
    """The effects row of ``{name: fields}``; unknown names or fields are user errors."""
    try:
        contact = ContactConfig(effects=effects)
    except ValidationError as err:
        raise UserError([f"--effect: {e['msg'].removeprefix('Value error, ')}"
                         for e in err.errors()]) from None
    return effect_registry.pack_effects(contact.effects)


def make_model_data(recipe: ModelRecipe, histories: TwoSphereData,
                    setup: TwoSphereSetup = TwoSphereSetup()) -> TwoSphereData:
    template = burger.pack(ContactConfig(scaling_K=1.0))
    row = packed_effects(setup.with_held(recipe.effects))
    rng = np.random.default_rng(recipe.seed)
    curves = {}
    for speed in histories.speeds():
        h = histories.curves[speed]
        force = model_force(recipe.burger, h, setup, template, row)
        noise = recipe.noise_fraction * float(np.abs(force).max())
        curves[speed] = TwoSphereCurve(speed, h.time_s, h.separation_m,
                                       force + rng.normal(0.0, noise, force.size))
    return TwoSphereData(curves, "pcdem model")


def parse_effects(items: list[str]) -> dict:
    """``NAME=VALUE`` (the effect's first parameter) or ``NAME.FIELD=VALUE`` → {name: fields}."""
    out: dict[str, dict] = {}
    for item in items:
        key, sep, value = item.partition("=")
        name, _, fld = key.partition(".")
        try:
            number = float(value)
        except ValueError:
            number = None
        if not sep or number is None:
            raise UserError(f"--effect {item!r}: expected NAME=VALUE or NAME.FIELD=VALUE with a "
                            f"number; effects: {', '.join(effect_registry.effect_names())}")
        if name not in effect_registry.effect_names():
            raise UserError(f"--effect {item!r}: unknown effect {name!r}; known: "
                            f"{', '.join(effect_registry.effect_names())}")
        fields = effect_registry.get_effect(name).Params.model_fields
        out.setdefault(name, {})[fld or next(iter(fields))] = number
    return out
