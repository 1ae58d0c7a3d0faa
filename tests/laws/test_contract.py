"""Every registered law and effect keeps the contract of pcdem_cli/laws/contract.py, checked
generically; an incomplete law or effect is refused when it is registered, and the config, the
compiled contact force and the time step read the one registry."""

import types

import numpy as np
import pytest

from pcdem_cli.config.contact import ContactConfig
from pcdem_cli.laws import contact_force, registry
from pcdem_cli.laws.contract import ContractError, check_effect, check_law, contact
from pcdem_cli.laws.effects import registry as effect_registry
from pcdem_cli.laws.effects.fitting import FittedField, Fitting
from pcdem_cli.laws.geometry import paste_overlap_volume
from tests.laws.toys import toy_pull, toy_spring

R, T = 4e-3, 3e-4  # core radius, paste thickness (m)
LAWS = registry.LAWS


def _config(law, k=1.0e3):
    return ContactConfig(law=law.NAME, scaling_K=k)


@pytest.mark.parametrize("law", LAWS, ids=lambda law: law.NAME)
def test_pack_gives_one_value_per_param_and_k_scales_exactly_the_declared_ones(law):
    base = np.asarray(law.pack(_config(law)), dtype=float)
    doubled = np.asarray(law.pack(_config(law, 2.0e3)), dtype=float)
    assert base.shape == (len(law.PARAMS),)
    for k, name in enumerate(law.PARAMS):
        expected = 2.0 * base[k] if name in law.SCALED_BY_K else base[k]
        assert doubled[k] == pytest.approx(expected, rel=1e-12), name


@pytest.mark.parametrize("law", LAWS, ids=lambda law: law.NAME)
def test_a_fresh_contact_in_a_gap_carries_nothing_and_keeps_no_state(law):
    params = np.asarray(law.pack(_config(law)), dtype=float)
    hist = np.zeros(len(law.HISTORY))
    assert law.force(contact(-1e-5, 1e-3, 1e-4, R, T, R, T), params, hist) == (0.0,) * 4
    assert not hist.any()
    assert law.reach(T, T, params) >= 0.0


@pytest.mark.parametrize("law", LAWS, ids=lambda law: law.NAME)
def test_compiled_force_equals_its_python_source_on_a_loading_cycle(law):
    params = np.asarray(law.pack(_config(law)), dtype=float)
    h_compiled, h_python = np.zeros(len(law.HISTORY)), np.zeros(len(law.HISTORY))
    path = np.concatenate([np.linspace(0.0, 1.8 * T, 40), np.linspace(1.8 * T, -0.5 * T, 40)])
    for u, u_next in zip(path[:-1], path[1:], strict=True):
        c = contact(u_next, (u_next - u) / 1e-3, 1e-3, R, T, R, T, ds=(1e-7, 0.0, 0.0))
        a = law.force(c, params, h_compiled)
        b = law.force.py_func(c, params, h_python)
        assert a == pytest.approx(b, rel=1e-12, abs=1e-300)


@pytest.mark.parametrize("law", LAWS, ids=lambda law: law.NAME)
def test_step_limits_of_a_paste_law_grow_with_the_paste_volume(law):
    params = np.asarray(law.pack(_config(law)), dtype=float)
    small, large = (paste_overlap_volume(u, R, T, R, T, False) for u in (0.2 * T, 1.5 * T))
    k_small, c_small = law.step_limits(params, small)
    k_large, c_large = law.step_limits(params, large)
    assert min(k_small, c_small, k_large, c_large) >= 0.0 and k_large > 0.0
    if law.PASTE_LAYER:
        assert k_large / k_small == pytest.approx(large / small, rel=1e-12)


def test_the_compiled_force_and_the_config_follow_the_registry():
    assert contact_force.COMPILED == registry.LAWS
    assert [contact_force.law_id(n) for n in registry.names()] == list(range(len(LAWS)))
    schema = ContactConfig.model_json_schema()
    assert schema["properties"]["law"]["enum"] == list(registry.names())
    for law in LAWS:
        assert isinstance(getattr(ContactConfig(), law.NAME), law.Params)
    with pytest.raises(ValueError, match="toy_spring"):
        ContactConfig(law="toy_spring")


def _module(template, **changes):
    attrs = {k: getattr(template, k) for k in dir(template) if not k.startswith("__")}
    attrs.update(changes)
    module = types.ModuleType(f"incomplete_{template.NAME}")
    for k, v in attrs.items():
        if v is not None:
            setattr(module, k, v)
    return module


@pytest.mark.parametrize("changes, message", [
    ({"force": None}, "must declare force"),
    ({"HISTORY": ("slot", "state")}, 'start with the slot "state"'),
    ({"SCALED_BY_K": ("stiffness",)}, "stiffness named but not in PARAMS"),
    ({"force": toy_spring.force.py_func}, "force must be a numba.njit function"),
    ({"NAME": "burger"}, "registered twice: burger"),
])
def test_an_incomplete_law_is_refused_at_registration(monkeypatch, changes, message):
    monkeypatch.setattr(registry, "LAWS", registry.LAWS)  # restored after the test
    with pytest.raises(ContractError, match=message):
        registry.register(_module(toy_spring, **changes))
    assert registry.LAWS == LAWS


def test_an_incomplete_effect_is_refused_at_registration(monkeypatch):
    monkeypatch.setattr(effect_registry, "EFFECTS", effect_registry.EFFECTS)
    with pytest.raises(ContractError, match="must declare apply"):
        effect_registry.register(_module(toy_pull, apply=None))
    with pytest.raises(ContractError, match="registered twice: capillary"):
        effect_registry.register(_module(toy_pull, NAME="capillary"))
    check_effect(toy_pull)  # the toy itself is complete


@pytest.mark.parametrize("fitting, message", [
    (None, "must declare FITTING"),
    ({"two_sphere": Fitting((FittedField("pull_N", -4.0, -1.0),))},
     r"FITTING must map each experiment of APPLIES_TO \(specimen\)"),
    ({"specimen": Fitting((FittedField("push_N", -4.0, -1.0),))},
     r"FITTING\['specimen'\] names push_N, not fields of Params"),
    ({"specimen": Fitting((FittedField("pull_N", -1.0, -4.0),))}, "pull_N has lower >= upper"),
    ({"specimen": Fitting(())}, "fits no field"),
])
def test_an_effect_declares_its_fitting_ranges_for_each_experiment(monkeypatch, fitting,
                                                                    message):
    """The fitting ranges travel with the effect (docs/laws.md, "Adding an effect"): without
    them, or with a field the effect does not have, registration refuses it."""
    monkeypatch.setattr(effect_registry, "EFFECTS", effect_registry.EFFECTS)
    with pytest.raises(ContractError, match=message):
        effect_registry.register(_module(toy_pull, FITTING=fitting))


def test_a_registered_effect_is_a_candidate_with_its_declared_ranges(monkeypatch,
                                                                   registration_cache):
    from pcdem_cli.diagnose.candidates import SPECIMEN, TWO_SPHERE, specimen_candidates

    monkeypatch.setattr(effect_registry, "EFFECTS", effect_registry.EFFECTS)
    assert "toy_pull" not in SPECIMEN
    effect_registry.register(toy_pull)
    (toy,) = specimen_candidates(["toy_pull"])
    assert toy.fitted == toy_pull.FITTING["specimen"].fitted and "toy_pull" not in TWO_SPHERE
    assert toy.fields([-2.0]) == {"pull_N": pytest.approx(0.01)}
    # every registered effect is a candidate of each experiment it applies to, no more
    for experiment, candidates in (("two_sphere", TWO_SPHERE), ("specimen", SPECIMEN)):
        assert list(candidates) == [e.NAME for e in effect_registry.EFFECTS
                                    if experiment in e.APPLIES_TO]


def test_a_law_registered_after_the_kernels_were_built_is_refused_by_them(monkeypatch,
                                                                         registration_cache):
    check_law(toy_spring)
    monkeypatch.setattr(registry, "LAWS", registry.LAWS)
    registry.register(toy_spring)
    with pytest.raises(KeyError, match="registered after the contact force was compiled"):
        contact_force.law_id("toy_spring")
