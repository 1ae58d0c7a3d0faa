"""The candidate effects of a diagnosis: which parameters are fitted, in which bounds.

Every effect of ``laws.effects.registry`` that applies to the experiment is a candidate; this file
only says how to fit it (the physics is in the effect's module). Magnitudes are fitted as
log10 over wide bounds (they span decades); shape parameters as they are.
"""

import math
from dataclasses import dataclass, field

import numpy as np

from ..laws.effects import registry as effect_registry


@dataclass(frozen=True)
class FittedField:
    name: str  # the Params field
    lower: float  # bounds of the fitted coordinate (log10 of the value if log)
    upper: float
    log: bool = True
    #: starting coordinate when the field is secondary (None: spread over the range)
    start: float | None = None

    def value(self, x: float) -> float:
        return float(10.0**x) if self.log else float(x)

    def coordinate(self, value: float) -> float:
        return float(np.log10(value)) if self.log else float(value)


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


#: how each effect is fitted at the contact level (forces of the two-sphere test: µN to mN)
TWO_SPHERE = {
    # the yield's travel δ too: the separation starts from the preparation's compression, and
    # how soon the yield force turns to tension shows in the first samples (0.1 µm to 0.3 mm,
    # from the default 10 µm)
    "paste_yield": Candidate("paste_yield", (
        FittedField("yield_base_N_per_m3", -1.0, 7.0),
        FittedField("yield_displacement_m", -7.0, -3.5, start=-5.0))),
    "shear_thinning": Candidate("shear_thinning", (
        FittedField("coefficient_N_per_m3", -1.0, 7.0),
        FittedField("exponent", 0.1, 0.9, log=False))),
    # γ cos θ up to 1 N/m (water's is 0.072) and down to where the meniscus is nothing (a
    # fraction of a nN at contact), so the fit can switch it off; the bridge's volume is the
    # test's (the paste layers are sized to it)
    "capillary": Candidate("capillary", (FittedField("surface_tension_N_per_m", -8.0, 0.0),)),
    "normal_dashpot": Candidate("normal_dashpot", (
        FittedField("coefficient_N_s_per_m", -6.0, 2.0),)),
    # μ from a thousandth to a thousand Pa·s (Carbopol's plastic viscosity is 4.9), the cut-off
    # from 1 µm to 0.5 mm (surface roughness of glass to crushed aggregate), from 50 µm
    "lubrication": Candidate("lubrication", (
        FittedField("viscosity_Pa_s", -3.0, 3.0),
        FittedField("min_gap_m", -6.0, -3.3, start=math.log10(5e-5)))),
    # τ_y from 1 mPa to 10 kPa (Carbopol's Bingham yield stress is 42 Pa), δ as paste_yield's
    "film_yield": Candidate("film_yield", (
        FittedField("yield_stress_Pa", -3.0, 4.0),
        FittedField("yield_displacement_m", -7.0, -3.5, start=-5.0))),
    # the two films as one paste: k over lubrication's μ range, n from strongly thinning to
    # mildly thickening (started at the Newtonian 1, where the film is lubrication's), τ_y
    # over film_yield's range, started at 1 Pa (each of its starts costs as much as a whole
    # other candidate's fit: a thinning film's force is a quadrature); the cut-off and δ as
    # theirs
    "herschel_bulkley": Candidate("herschel_bulkley", (
        FittedField("consistency_Pa_s_n", -3.0, 3.0),
        FittedField("flow_index", 0.2, 1.5, log=False, start=1.0),
        FittedField("yield_stress_Pa", -3.0, 4.0, start=0.0),
        FittedField("min_gap_m", -6.0, -3.3, start=math.log10(5e-5)),
        FittedField("yield_displacement_m", -7.0, -3.5, start=-5.0))),
}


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


def redundant(effect: str, named: list[str]) -> bool:
    """Whether ``effect`` would repeat a named one: a special case of a named effect (its
    richer form is named), or the richer form of one (the same film twice: the patch guard
    tries it in the named one's place instead)."""
    special_case = effect in RICHER and RICHER[effect][0] in named
    richer_form = any(RICHER[n][0] == effect for n in named if n in RICHER)
    return special_case or richer_form


def two_sphere_candidates(names: list[str] | None = None) -> list[Candidate]:
    """Every registered effect that applies to the two-sphere test (a contract test checks
    that each has a fitting spec here), or those of ``names``."""
    known = [TWO_SPHERE[e.NAME] for e in effect_registry.EFFECTS
             if "two_sphere" in e.APPLIES_TO]
    return known if names is None else [c for c in known if c.effect in names]


#: how each effect is fitted at the specimen level: one magnitude each, the shape parameters
#: kept at their defaults, because every trial costs whole specimens. A compacted bed's paste
#: contacts carry about 1e9-1e10 N per m³ of overlapped paste (K = 1e5 times Table 2's
#: coefficients at the press's rates), so the per-volume magnitudes span 1e8-3e11. The paste
#: yield's value is a base coefficient that K multiplies (like Table 2): 1e3-3e6 before K.
SPECIMEN = {
    "paste_yield": Candidate("paste_yield", (FittedField("yield_base_N_per_m3", 3.0, 6.5),)),
    "shear_thinning": Candidate("shear_thinning", (
        FittedField("coefficient_N_per_m3", 8.0, 11.5),)),
    "capillary": Candidate("capillary", (FittedField("surface_tension_N_per_m", -2.0, 1.0),)),
    "normal_dashpot": Candidate("normal_dashpot", (
        FittedField("coefficient_N_s_per_m", -1.0, 2.5),)),
    "wall_adhesion": Candidate("wall_adhesion", (FittedField("shear_base_N_per_m3", 8.0, 11.5),)),
    "rolling_resistance": Candidate("rolling_resistance", (
        FittedField("coefficient", -2.0, 0.0),)),
    # the paste films in the paste's own units, over the published range of fresh cement
    # pastes and a decade beyond it each way (docs/run.md, "The paste in its own units"):
    # τ_y from 10 Pa to 30 kPa, μ from 0.01 to 100 Pa·s
    "film_yield": Candidate("film_yield", (FittedField("yield_stress_Pa", 1.0, 4.5),)),
    "lubrication": Candidate("lubrication", (FittedField("viscosity_Pa_s", -2.0, 2.0),)),
    "layer_bearing": Candidate("layer_bearing", (FittedField("yield_stress_Pa", 1.0, 4.5),)),
    # one magnitude, as every specimen candidate: the consistency over lubrication's range,
    # the flow index fixed at a thinning 0.5 and no yield stress (film_yield is a candidate)
    "herschel_bulkley": Candidate("herschel_bulkley", (
        FittedField("consistency_Pa_s_n", -2.0, 2.0),), {"flow_index": 0.5}),
}


def specimen_candidates(names: list[str] | None = None) -> list[Candidate]:
    """Every registered effect that applies to a specimen, or those of ``names``."""
    known = [SPECIMEN[e.NAME] for e in effect_registry.EFFECTS if "specimen" in e.APPLIES_TO]
    if names is None:
        return known
    return [c for c in known if c.effect in names]
