"""The contact-level diagnosis on data in which an effect is hidden (pcdem's own law with the
effect on, 1 % noise), on data with none (null control), and on the independent squeeze-flow
reference (a Bingham bridge: the yield stress should be named)."""

import pytest

from pcdem_cli.diagnose.candidates import TWO_SPHERE, two_sphere_candidates
from pcdem_cli.diagnose.shyshko import diagnose_shyshko
from pcdem_cli.laws.effects import registry as effect_registry
from pcdem_cli.synth.shyshko_reference import ReferenceRecipe, make_reference
from pcdem_cli.synth.two_sphere_model import ModelRecipe, make_model_data

STARTS = 6  # multi-starts of the law alone (the command's default is 12)
#: each effect at a size that matters at some speed without swamping the law
HIDDEN = {
    "paste_yield": {"yield_base_N_per_m3": 1.0e3},
    "shear_thinning": {"coefficient_N_per_m3": 2.0e3, "exponent": 0.3},
    "capillary": {"surface_tension_N_per_m": 1.0e-3},
    "normal_dashpot": {"coefficient_N_s_per_m": 0.02},
}


@pytest.fixture(scope="module")
def reference():
    return make_reference(ReferenceRecipe())


def test_every_effect_for_the_two_sphere_test_is_a_candidate_and_is_tested():
    applying = {e.NAME for e in effect_registry.EFFECTS if "two_sphere" in e.APPLIES_TO}
    assert {c.effect for c in two_sphere_candidates()} == applying
    assert set(HIDDEN) == applying <= set(TWO_SPHERE)


@pytest.mark.parametrize("effect", sorted(HIDDEN))
def test_a_hidden_effect_is_named_and_the_heldout_gap_shrinks_by_half(reference, effect):
    data = make_model_data(ModelRecipe(effects={effect: HIDDEN[effect]}, seed=3), reference)
    d = diagnose_shyshko(data, starts=STARTS)
    assert d.named_effect == effect, d.candidates
    assert d.gap_after <= 0.5 * d.gap_before
    fitted = d.fits[effect].effect_fields
    for name, value in HIDDEN[effect].items():
        assert fitted[name] == pytest.approx(value, rel=0.1), name
    assert d.disagreements  # the law alone misses somewhere, and says where


@pytest.mark.parametrize("seed", [1, 2])
def test_null_control_names_nothing(reference, seed):
    d = diagnose_shyshko(make_model_data(ModelRecipe(seed=seed), reference), starts=STARTS)
    assert d.named_effect is None, d.candidates
    assert d.gap_before < 1.5 * d.noise
    assert all(r["decision"].startswith("rejected") for r in d.candidates)


@pytest.mark.xfail(strict=False, reason=(
    "known false today (the open issue on the complete diagnosis): on the shipped independent "
    "reference the single-effect diagnosis names shear_thinning (fit gap 0.114 -> 0.111 "
    "with numpy 2.4, scipy 1.17), not the yield stress; fails the same before and after the "
    "law-table change"))
def test_independent_bingham_data_name_the_yield_stress_and_slow_speeds_improve(reference):
    d = diagnose_shyshko(reference, starts=STARTS)
    assert d.named_effect == "paste_yield", d.candidates
    assert d.gap_after < d.gap_before
    for speed in (50.0, 20.0, 10.0):
        assert d.r2["paste_yield"][speed] > d.r2["no effect"][speed] + 0.05, speed
