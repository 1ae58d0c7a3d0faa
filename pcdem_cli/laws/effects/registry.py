"""The one list of effects, ``EFFECTS``, and what the Python side needs of it: names, the
packed row, the history slots, the time-step limits. Adding an effect is its module plus one
entry here (its fitting ranges are in the module, ``FITTING``); each module is checked
against the contract (``laws/contract.py``) when this module is imported.

``register`` adds an effect defined outside the package; like a law's, it must come before
the config schema and the compiled chain (``chain``) are imported, which read the list once.

Packed layout (``pack_effects``): a header of two floats per registered effect (offset of its
parameter block in this row, offset of its history block in the effect history), then per effect
a block ``[enabled, *params]``. Offsets live in the data, not in the compiled code, so resizing an
effect never leaves a stale cached kernel behind. A disabled effect costs one branch.
"""

from types import ModuleType

import numpy as np

from ...jit import use_own_cache
from ..contract import check_effect, check_registry
from . import (
    capillary,
    common,
    film_yield,
    herschel_bulkley,
    layer_bearing,
    lubrication,
    normal_dashpot,
    paste_yield,
    rolling_resistance,
    shear_thinning,
    wall_adhesion,
    wall_friction,
)

#: the registry, in order of application. The mould's friction comes after every force it
#: replaces the wall's shear of and reads the normal force of; rolling resistance comes last:
#: its torque limit uses the normal force with every other effect in it.
EFFECTS: tuple[ModuleType, ...] = (normal_dashpot, paste_yield, shear_thinning, capillary,
                                   wall_adhesion, lubrication, film_yield, layer_bearing,
                                   herschel_bulkley, wall_friction, rolling_resistance)
check_registry(EFFECTS, check_effect)
#: the package's own effects: what a process that registers nothing compiles
BUILT_IN = EFFECTS
HEADER = 2  # floats per effect in the header: parameter offset, history offset


def register(module: ModuleType) -> None:
    """Add an effect module to the registry (checked first); see the module docstring."""
    global EFFECTS
    check_registry((*EFFECTS, module), check_effect)
    EFFECTS = (*EFFECTS, module)
    use_own_cache(module)  # its kernels differ from a plain process's: jit/cache_guard.py


def effect_names() -> tuple[str, ...]:
    return tuple(e.NAME for e in EFFECTS)


def get_effect(name: str) -> ModuleType:
    for e in EFFECTS:
        if e.NAME == name:
            return e
    raise KeyError(f"unknown effect {name!r}; known: {', '.join(effect_names())}")


def history_names() -> tuple[str, ...]:
    """Effect history slots, each named ``<effect>.<slot>``, in chain order."""
    return tuple(f"{e.NAME}.{slot}" for e in EFFECTS for slot in e.HISTORY)


def scaled(effect: ModuleType, params, scaling_K: float):
    """``params`` with the fields the effect declares ``SCALED_BY_K`` multiplied by K."""
    if not effect.SCALED_BY_K or scaling_K == 1.0:
        return params
    return params.model_copy(update={f: getattr(params, f) * scaling_K
                                     for f in effect.SCALED_BY_K})


def pack_effects(enabled: dict, scaling_K: float = 1.0) -> np.ndarray:
    """Row for the chain from ``{name: validated Params}`` (absent names are off), with the
    paste's scaling K applied (1: the two-sphere paste of Table 2)."""
    header, blocks = [], []
    p_offset = HEADER * len(EFFECTS)
    h_offset = 0
    for e in EFFECTS:
        on = e.NAME in enabled
        values = (list(e.pack(scaled(e, enabled[e.NAME], scaling_K))) if on
                  else [0.0] * len(e.PARAMS))
        header += [float(p_offset), float(h_offset)]
        blocks += [1.0 if on else 0.0, *values]
        p_offset += 1 + len(e.PARAMS)
        h_offset += len(e.HISTORY)
    return np.array(header + blocks, dtype=np.float64)


def step_limits(enabled: dict, volume_m3: float, radius_m: float,
                scaling_K: float = 1.0, capped: bool = False) -> tuple[float, float]:
    """(stiffness N/m, explicit dashpot N·s/m) the effects of ``{name: validated Params}`` add
    to a contact whose paste overlap is ``volume_m3`` between cores of effective radius
    ``radius_m`` (a wall's: the particle's), for the engine's stable time step. ``capped``:
    the springs of the effects whose spring is capped at m_eff·ω² (``CAPPED``, paste_yield)
    before their cap, alone; else every other effect's (the worst-case step counts the capped
    ones through the stiffest spring they are capped at)."""
    stiffness = dashpot = 0.0
    for name, params in enabled.items():
        effect = get_effect(name)
        if getattr(effect, "CAPPED", False) != capped:
            continue
        k, c = effect.step_limits(scaled(effect, params, scaling_K), volume_m3, radius_m)
        stiffness += k
        dashpot += c
    return stiffness, dashpot


def with_frequency_caps(enabled: dict, omega_rad_per_s: float) -> dict:
    """``enabled`` with the spring of every capped effect whose cap is unset capped at
    m_eff·ω² (paste_yield): a specimen stage's frequency, ``omega_rad_per_s``."""
    field = common.CAP_FIELD
    return {name: (params.model_copy(update={field: omega_rad_per_s})
                   if field in type(params).model_fields and getattr(params, field) is None
                   else params)
            for name, params in enabled.items()}
