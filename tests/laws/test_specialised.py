"""The engine's contact force, specialised to one law and its enabled effects
(``laws.specialised``), against the general ``contact_force`` that compiles them all: the same
seven components and the same history, bit for bit, along a contact history that loads,
slides, rolls, holds and separates, for every law alone and with every effect on; and the
variant names what the packed row switches on.
"""

import numpy as np
import pytest
from numba import literally, njit

from pcdem_cli.config.contact import ContactConfig
from pcdem_cli.laws import contact_force, registry, specialised
from pcdem_cli.laws.contract import contact as make_contact
from pcdem_cli.laws.effects import chain
from pcdem_cli.laws.effects import registry as effect_registry

R, T = 4e-3, 1e-3
DT = 1e-4


def _example(effect):
    """Valid parameters for ``effect``: the middle of each fitted range (its start where it
    has one), in every experiment the effect declares."""
    values = {}
    for fitting in effect.FITTING.values():
        values.update(fitting.fixed)
        for f in fitting.fitted:
            x = f.start if f.start is not None else 0.5 * (f.lower + f.upper)
            values.setdefault(f.name, 10.0**x if f.log else x)
    return effect.Params(**values)


ALL_EFFECTS = {e.NAME: _example(e) for e in effect_registry.EFFECTS}


@njit
def _specialised(variant, law, c, params, hist):
    literally(variant)
    return specialised.variant_force(variant, law, c, params, hist)


def _history():
    """(u, u_dot, ds, w) per step: approach to 0.7 t while sliding and rolling, hold,
    separate to 1.5 t apart."""
    u = np.concatenate([np.linspace(-0.1 * T, 0.7 * T, 60), np.full(20, 0.7 * T),
                        np.linspace(0.7 * T, -1.5 * T, 80)])
    u_dot = np.gradient(u, DT)
    ds = 2e-7 * np.sin(np.arange(u.size) / 7.0)
    w = 3.0 * np.cos(np.arange(u.size) / 11.0)
    return u, u_dot, ds, w


def _compare(law: str, effects: dict, wall: bool) -> int:
    cfg = ContactConfig(law=law, scaling_K=1.0, effects=effects)
    params = contact_force.packed_params(cfg)
    law_id = contact_force.law_id(law)
    variant = specialised.variant(law, params, specialise=True)
    width = contact_force.history_width(law, params)
    hist_general, hist_special = np.zeros(width), np.zeros(width)
    loaded = 0
    for u, u_dot, ds, w in zip(*_history(), strict=True):
        c = make_contact(u, u_dot, DT, R, T, 0.0 if wall else R, 0.0 if wall else T, wall,
                         1e-3, ds=(ds, 0.5 * ds, 0.0), n=(0.0, 0.0, 1.0), w=(w, -w, 0.5 * w))
        general = contact_force.contact_force(law_id, c, params, hist_general)
        special = _specialised(variant, law_id, c, params, hist_special)
        assert special == general
        assert np.array_equal(hist_special, hist_general)
        loaded += general[0] != 0.0
    return loaded


@pytest.mark.parametrize("law", registry.names())
def test_each_law_alone_gives_the_general_contact_force_bit_for_bit(law):
    assert _compare(law, {}, wall=False) > 0


@pytest.mark.slow  # compiles the chain with all ten effects: half a minute
@pytest.mark.parametrize("wall", [False, True])
def test_the_burger_law_with_every_effect_on_gives_the_general_force_bit_for_bit(wall):
    assert _compare("burger", ALL_EFFECTS, wall) > 0


@pytest.mark.parametrize("wall", [False, True])
def test_an_effect_subset_gives_the_general_force_bit_for_bit(wall):
    """The chain's first, a middle and its last slot, with the couple of the last."""
    subset = {name: ALL_EFFECTS[name] for name in ("normal_dashpot", "lubrication",
                                                   "rolling_resistance")}
    assert _compare("kelvin_voigt", subset, wall) > 0


def test_the_variant_names_the_law_and_the_effects_switched_on():
    names = effect_registry.effect_names()
    on = ("paste_yield", "film_yield", "rolling_resistance")
    params = contact_force.packed_params(ContactConfig(
        law="kelvin_voigt", scaling_K=1.0, effects={n: ALL_EFFECTS[n] for n in on}))
    law_id, mask = specialised.split(specialised.variant("kelvin_voigt", params,
                                                         specialise=True))
    assert law_id == contact_force.law_id("kelvin_voigt")
    assert {names[k] for k in range(len(names)) if mask >> k & 1} == set(on)
    assert specialised.variant("kelvin_voigt", params) == specialised.SHARED
    no_effects = contact_force.packed_params(ContactConfig(law="hooke", effects={}))
    for specialise in (False, True):
        assert specialised.variant("hooke", no_effects, specialise) == contact_force.law_id(
            "hooke")


def test_a_mask_beyond_the_compiled_effects_is_refused():
    with pytest.raises(ValueError, match="compiled effects"):
        chain.chain_for(1 << chain.N_EFFECTS)
