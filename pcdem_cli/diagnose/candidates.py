"""The candidate effects of a diagnosis: which parameters are fitted, in which bounds.

Every effect of ``laws.effects.registry`` that applies to the experiment is a candidate, fitted
as the effect's module declares (``FITTING``, ``laws/effects/fitting.py``): the physics and its
fitting ranges live together, so a new effect is its module and one registry line. This file
turns those declarations into candidates, and says which effect has a richer form.
"""

from collections.abc import Iterator, Mapping
from dataclasses import dataclass, field, replace

import numpy as np

from ..laws.effects import registry as effect_registry
from ..laws.effects.fitting import FittedField

__all__ = ["Candidate", "FittedField", "SPECIMEN", "TWO_SPHERE"]


@dataclass(frozen=True)
class Candidate:
    effect: str
    fitted: tuple[FittedField, ...]
    fixed: dict = field(default_factory=dict)

    def fields(self, x) -> dict:
        """The effect's Params fields for the fitted coordinates ``x``."""
        return {**self.fixed, **{f.name: f.value(v) for f, v in zip(self.fitted, x, strict=True)}}

    def coordinates(self, fields: dict) -> np.ndarray:
        """The fitted coordinates of an effect's Params fields (a missing field: its
        default)."""
        params = effect_registry.get_effect(self.effect).Params.model_validate(
            {**self.fixed, **fields})
        return np.array([f.coordinate(getattr(params, f.name)) for f in self.fitted])

    @property
    def lower(self) -> np.ndarray:
        return np.array([f.lower for f in self.fitted])

    @property
    def upper(self) -> np.ndarray:
        return np.array([f.upper for f in self.fitted])

    def starts(self) -> list[np.ndarray]:
        """Starting coordinates: each magnitude (log) field at a quarter, half and three
        quarters of its range, crossed with each shape field at a quarter and three quarters
        (the fit from the previous optimum must not hinge on one guess); a secondary field
        (one with a ``start``) starts there only, so it does not multiply the fits."""
        levels = [[f.start] if f.start is not None else
                  [f.lower + q * (f.upper - f.lower) for q in
                   ((0.25, 0.5, 0.75) if f.log else (0.25, 0.75))] for f in self.fitted]
        grid = np.array(np.meshgrid(*levels, indexing="ij")).reshape(len(self.fitted), -1).T
        return list(grid)


class _Declared(Mapping):
    """{effect name: Candidate} of every registered effect that applies to ``experiment``,
    read from the registry at each use (an effect registered later is in it)."""

    def __init__(self, experiment: str):
        self.experiment = experiment

    def _effects(self):
        return [e for e in effect_registry.EFFECTS if self.experiment in e.APPLIES_TO]

    def __getitem__(self, name: str) -> Candidate:
        for e in self._effects():
            if e.NAME == name:
                fitting = e.FITTING[self.experiment]
                return Candidate(name, fitting.fitted, dict(fitting.fixed))
        raise KeyError(name)

    def __iter__(self) -> Iterator[str]:
        return iter([e.NAME for e in self._effects()])

    def __len__(self) -> int:
        return len(self._effects())


#: how each effect is fitted at the contact level (forces of the two-sphere test: µN to mN)
TWO_SPHERE = _Declared("two_sphere")
#: how each effect is fitted at the specimen level: one magnitude each, the shape parameters
#: kept at their defaults, because every trial costs whole specimens
SPECIMEN = _Declared("specimen")


#: the richer form of an effect at the contact level, and the effect's values as that form's
#: fields (None: no exact embedding, the form's own starts only). The squeeze film is the
#: Herschel-Bulkley film at n = 1 without yield, the plastic film the same without consistency
#: (the bounds' ends stand for 0); the volume term of shear_thinning is a power law of the rate
#: too, whose per-area form is the film's. The patch guard (``shyshko``) tries it before a
#: second effect is named; once it is named these are not offered again, nor it beside them.
RICHER = {
    "lubrication": ("herschel_bulkley", lambda f: {
        "consistency_Pa_s_n": f["viscosity_Pa_s"], "flow_index": 1.0, "yield_stress_Pa": 1e-3,
        "min_gap_m": f["min_gap_m"]}),
    "film_yield": ("herschel_bulkley", lambda f: {
        "consistency_Pa_s_n": 1e-3, "flow_index": 1.0, "yield_stress_Pa": f["yield_stress_Pa"],
        "yield_displacement_m": f["yield_displacement_m"]}),
    "shear_thinning": ("herschel_bulkley", None),
}


#: the effects that are some effect's richer form
RICHER_FORMS = frozenset(form for form, _ in RICHER.values())

#: pairs of special cases that together are their richer form at its default shape: the
#: pair's values ({effect: fields}) as that form's fields, and back (the form's values at
#: n = 1 as the pair's). A yield film and a squeeze film named together are the Bingham film,
#: the Herschel-Bulkley film at n = 1. The patch guard (``shyshko``) starts the form from the
#: pair's values and keeps the pair unless the form, its shape free, also passes the naming
#: rule against it (measured: put in its place at once, the film took n = 1.12 and with it
#: part of a 0.03 N/m meniscus, then not named), the pair refitted from the form's optimum
#: too (so the form cannot win by an optimum of the pair's own that the pair's fit missed).
PARTS = {
    frozenset(("film_yield", "lubrication")): (
        lambda v: {
            "consistency_Pa_s_n": v["lubrication"]["viscosity_Pa_s"], "flow_index": 1.0,
            "yield_stress_Pa": v["film_yield"]["yield_stress_Pa"],
            "min_gap_m": v["lubrication"]["min_gap_m"],
            "yield_displacement_m": v["film_yield"]["yield_displacement_m"]},
        lambda f: {
            "lubrication": {"viscosity_Pa_s": f["consistency_Pa_s_n"],
                            "min_gap_m": f["min_gap_m"]},
            "film_yield": {"yield_stress_Pa": f["yield_stress_Pa"],
                           "yield_displacement_m": f["yield_displacement_m"]}}),
}


def redundant(effect: str, named: list[str]) -> bool:
    """Whether ``effect`` would repeat a named one: a special case of a named effect (its
    richer form is named), or the richer form of one (the same film twice: the patch guard
    tries it in the named one's place instead)."""
    special_case = effect in RICHER and RICHER[effect][0] in named
    richer_form = any(RICHER[n][0] == effect for n in named if n in RICHER)
    return special_case or richer_form


def two_sphere_candidates(names: list[str] | None = None, setup=None) -> list[Candidate]:
    """Every registered effect that applies to the two-sphere test, or those of ``names``,
    each holding what ``setup`` (a ``TwoSphereSetup``) fixes of it (``holding``)."""
    known = [holding(TWO_SPHERE[name], setup) for name in TWO_SPHERE]
    return known if names is None else [c for c in known if c.effect in names]


def holding(candidate: Candidate, setup=None) -> Candidate:
    """``candidate`` with the fields ``setup`` fixes of its effect held at those values (the
    two-sphere test's bridge volume: ``TwoSphereSetup.held_for``); none without a setup."""
    own = {} if setup is None else setup.held_for(candidate.effect)
    return replace(candidate, fixed={**candidate.fixed, **own}) if own else candidate


def specimen_candidates(names: list[str] | None = None) -> list[Candidate]:
    """Every registered effect that applies to a specimen, or those of ``names``."""
    known = [SPECIMEN[name] for name in SPECIMEN]
    return known if names is None else [c for c in known if c.effect in names]
