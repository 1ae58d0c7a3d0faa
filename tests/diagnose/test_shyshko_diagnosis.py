"""The contact-level diagnosis on data in which an effect is hidden (pcdem's own law with the
effect on, 1 % noise: exactly that one is named), two together (both named), none (null
control: nothing named), and on the independent squeeze-flow reference: a Bingham bridge (the
Bingham film, its values recovered), its meniscus too (the meniscus beside the film), a
power-law or a Newtonian liquid (one film, with its flow index); the patch guard on a mimic;
the parallel fits."""

import numpy as np
import pytest

from pcdem_cli.calibrate.shyshko import TABLE2
from pcdem_cli.calibrate.two_sphere_setup import TwoSphereSetup
from pcdem_cli.diagnose.candidates import TWO_SPHERE, two_sphere_candidates
from pcdem_cli.diagnose.select import TIE
from pcdem_cli.diagnose.shyshko import _backward, _Split, choose_speeds, diagnose_shyshko
from pcdem_cli.diagnose.two_sphere_fit import fit_effects
from pcdem_cli.laws.effects import registry as effect_registry
from pcdem_cli.synth.shyshko_reference import ReferenceRecipe, make_reference
from pcdem_cli.synth.two_sphere_model import ModelRecipe, make_model_data

STARTS = 6  # multi-starts of the law alone (the command's default is 12)
INDEPENDENT_STARTS = 12  # on the independent data (slow tests): the command's default
#: the layers to the bridge's rupture, the films that bridge
RUPTURE = TwoSphereSetup(layers="rupture")
#: each effect at a size that matters at some speed without swamping the law
HIDDEN = {
    "paste_yield": {"yield_base_N_per_m3": 1.0e3},
    "shear_thinning": {"coefficient_N_per_m3": 2.0e3, "exponent": 0.3},
    "capillary": {"surface_tension_N_per_m": 1.0e-3},
    "normal_dashpot": {"coefficient_N_s_per_m": 0.02},
    "lubrication": {"viscosity_Pa_s": 1.0, "min_gap_m": 1.0e-4},
    "film_yield": {"yield_stress_Pa": 0.3},
    "herschel_bulkley": {"consistency_Pa_s_n": 2.0, "flow_index": 0.5},
}


@pytest.fixture(scope="module")
def reference():
    return make_reference(ReferenceRecipe())


def test_every_effect_for_the_two_sphere_test_is_a_candidate_and_is_tested():
    applying = {e.NAME for e in effect_registry.EFFECTS if "two_sphere" in e.APPLIES_TO}
    assert {c.effect for c in two_sphere_candidates()} == applying
    assert set(HIDDEN) == applying <= set(TWO_SPHERE)


#: the default suite runs one case of each kind; the rest of the matrix (30-60 s each, forward
#: selection's second round included) is marked slow
FAST = "shear_thinning"


@pytest.mark.parametrize("effect", [e if e == FAST else pytest.param(e, marks=pytest.mark.slow)
                                    for e in sorted(HIDDEN)])
def test_a_hidden_effect_is_named_and_the_heldout_gap_shrinks_by_half(reference, effect):
    data = make_model_data(ModelRecipe(effects={effect: HIDDEN[effect]}, seed=3), reference)
    d = diagnose_shyshko(data, starts=STARTS)
    assert [s["effect"] for s in d.named_effects] == [effect], d.rounds  # that one, then stop
    assert d.gap_after <= 0.5 * d.gap_before
    fitted = d.final.effects[effect]
    for name, value in HIDDEN[effect].items():
        assert fitted[name] == pytest.approx(value, rel=0.1), name
    assert d.disagreements  # the law alone misses somewhere, and says where
    assert all(r["decision"].startswith("rejected") for r in d.rounds[-1])


def test_two_effects_hidden_together_are_both_named(reference):
    hidden = {e: HIDDEN[e] for e in ("lubrication", "capillary")}
    # with two distractors (the full library: benchmarks/diagnose_hidden.py, 84 s)
    d = diagnose_shyshko(make_model_data(ModelRecipe(effects=hidden, seed=5), reference),
                         starts=STARTS, candidates=[*hidden, "film_yield", "normal_dashpot"])
    assert sorted(s["effect"] for s in d.named_effects) == sorted(hidden), d.rounds
    assert d.gap_after < 1.5 * d.noise
    for effect, values in hidden.items():
        for name, value in values.items():
            assert d.final.effects[effect][name] == pytest.approx(value, rel=0.1), name


@pytest.mark.parametrize("seed", [1, pytest.param(2, marks=pytest.mark.slow)])
def test_null_control_names_nothing(reference, seed):
    d = diagnose_shyshko(make_model_data(ModelRecipe(seed=seed), reference), starts=STARTS)
    assert d.named_effect is None, d.candidates
    assert d.gap_before < 1.5 * d.noise
    assert all(r["decision"].startswith("rejected") for r in d.candidates)


def _bingham_film(d) -> tuple[float, float]:
    """(τ_y, μ) of the Bingham film a diagnosis named: its two parts (``film_yield`` and
    ``lubrication``, the Herschel-Bulkley film at n = 1) or that film with n near 1."""
    named = [s["effect"] for s in d.named_effects]
    if "herschel_bulkley" in named:
        film = d.final.effects["herschel_bulkley"]
        assert film["flow_index"] == pytest.approx(1.0, abs=0.1)
        return film["yield_stress_Pa"], film["consistency_Pa_s_n"]
    assert {"film_yield", "lubrication"} <= set(named), d.rounds
    return (d.final.effects["film_yield"]["yield_stress_Pa"],
            d.final.effects["lubrication"]["viscosity_Pa_s"])


@pytest.mark.slow  # about 3 minutes
def test_independent_bingham_data_name_one_bingham_film(reference):
    """The shipped reference (a Bingham bridge), the layers sized to the bridge's volume (the
    default): the Bingham film, with a yield stress, fits every speed with R² ≥ 0.97; no
    meniscus."""
    d = diagnose_shyshko(reference, starts=INDEPENDENT_STARTS)
    assert "capillary" not in [s["effect"] for s in d.named_effects], d.rounds
    tau, _ = _bingham_film(d)
    assert tau > 10.0  # the yield stress of the Carbopol (42 Pa)
    assert d.gap_after <= 0.25 * d.gap_before
    for speed in d.data.speeds():
        assert d.r2["final"][speed] >= 0.97, speed


@pytest.mark.slow  # about 3 minutes
def test_with_the_layers_to_the_bridges_rupture_the_carbopol_is_recovered(reference):
    """The same data with the layers parting where the bridge ruptures and the films as that
    bridge (``layers = "rupture"``): the Carbopol's 42 Pa and 4.9 Pa·s within 20 %, no
    meniscus, the held-out gap at the noise, R² ≥ 0.99 at every speed."""
    d = diagnose_shyshko(reference, starts=INDEPENDENT_STARTS, setup=RUPTURE)
    assert "capillary" not in [s["effect"] for s in d.named_effects], d.rounds
    tau, mu = _bingham_film(d)
    assert tau == pytest.approx(42.0, rel=0.2) and mu == pytest.approx(4.9, rel=0.2)
    assert d.gap_after <= 1.2 * d.noise
    for speed in d.data.speeds():
        assert d.r2["final"][speed] >= 0.99, speed


#: liquids of the independent reference: a power law of consistency k (Pa·sⁿ), no yield
POWER_LAWS = {0.45: 40.0, 0.7: 18.0}


@pytest.mark.slow  # about 2.5 minutes each
@pytest.mark.parametrize("n", sorted(POWER_LAWS))
def test_a_thinning_film_in_independent_data_is_named_as_one_film_with_its_index(n):
    data = make_reference(ReferenceRecipe(flow_index=n, viscosity_Pa_s=POWER_LAWS[n],
                                          yield_stress_Pa=0.0))
    d = diagnose_shyshko(data, starts=INDEPENDENT_STARTS)
    assert [s["effect"] for s in d.named_effects] == ["herschel_bulkley"], d.rounds
    assert d.final.effects["herschel_bulkley"]["flow_index"] == pytest.approx(n, abs=0.05)
    assert d.gap_after < 2.0 * d.noise


@pytest.mark.slow  # about 2.5 minutes
def test_a_newtonian_film_in_independent_data_is_named_as_one_film_with_n_near_1():
    d = diagnose_shyshko(make_reference(ReferenceRecipe(yield_stress_Pa=0.0)),
                         starts=INDEPENDENT_STARTS)
    (step,) = d.named_effects
    assert step["effect"] in ("lubrication", "herschel_bulkley"), d.rounds
    if step["effect"] == "herschel_bulkley":
        assert step["params"]["flow_index"] == pytest.approx(1.0, abs=0.05)


@pytest.mark.slow  # about 3 minutes
def test_the_guard_stops_a_second_effect_that_patches_the_first_ones_shape():
    """A thinning film, offered only the Newtonian film and the volume's power law: one of
    them first, the other then patches its shape; the guard finds the Herschel-Bulkley film
    explains the same gap alone, and names it instead."""
    n = 0.45
    data = make_reference(ReferenceRecipe(flow_index=n, viscosity_Pa_s=POWER_LAWS[n],
                                          yield_stress_Pa=0.0))
    d = diagnose_shyshko(data, starts=INDEPENDENT_STARTS,
                         candidates=["lubrication", "shear_thinning"])
    (step,) = d.named_effects
    assert step["effect"] == "herschel_bulkley" and "only patched" in step["guard"], d.rounds
    assert step["params"]["flow_index"] == pytest.approx(n, abs=0.05)
    assert any(r["decision"].startswith("not named: ") for r in d.rounds[1]), d.rounds


def _backward_on(data, order: list[str], values: dict) -> tuple[list[dict], dict]:
    """The backward step after ``order[-1]`` was named: the law and ``order``'s effects fitted
    from ``values`` (one start, Table 2), the steps left and the model's effects."""
    setup = TwoSphereSetup()
    fit_s, held_s = choose_speeds(data, None)
    by_name = {c.effect: c for c in two_sphere_candidates(order, setup)}
    fit = fit_effects(tuple(by_name[e] for e in order), values, [TABLE2],
                      [data.curves[s] for s in fit_s], setup)
    steps = [{"effect": e} for e in order]
    return steps, _backward(_Split(data, fit_s, held_s, setup), fit, steps).effects


def test_the_backward_step_drops_an_effect_the_later_one_made_of_nothing(reference):
    """A hidden yield film, with a vestigial paste yield named before it (the rupture
    mapping's row before the step): without it the held-out gap is the same, so it goes, and
    the last step says so."""
    data = make_model_data(ModelRecipe(effects={"film_yield": HIDDEN["film_yield"]}, seed=3),
                           reference)
    steps, effects = _backward_on(data, ["paste_yield", "film_yield"],
                                  {"paste_yield": {"yield_base_N_per_m3": 3.0},
                                   "film_yield": HIDDEN["film_yield"]})
    assert list(effects) == ["film_yield"]
    assert [s["effect"] for s in steps] == ["film_yield"]
    (note,) = steps[0]["dropped"]
    assert note["effect"] == "paste_yield"
    assert note["gap_heldout_without"] <= (1.0 + TIE) * note["gap_heldout_with"]
    assert effects["film_yield"]["yield_stress_Pa"] == pytest.approx(0.3, rel=0.1)


def test_the_backward_step_keeps_two_effects_that_are_both_there(reference):
    hidden = {e: HIDDEN[e] for e in ("lubrication", "capillary")}
    steps, effects = _backward_on(make_model_data(ModelRecipe(effects=hidden, seed=5),
                                                  reference), list(hidden), hidden)
    assert list(effects) == list(hidden)
    assert [s["effect"] for s in steps] == list(hidden) and "dropped" not in steps[-1]


@pytest.mark.slow  # about 25 s
def test_on_the_rupture_mapping_a_hidden_yield_film_is_named_alone(reference):
    """The forward selection names the paste's yield first here, then the yield film, which
    leaves the paste's yield at 3.5 N/m³ (230 alone): the backward step drops it."""
    data = make_model_data(ModelRecipe(effects={"film_yield": HIDDEN["film_yield"]}, seed=3),
                           reference, RUPTURE)
    d = diagnose_shyshko(data, starts=INDEPENDENT_STARTS, setup=RUPTURE)
    assert [s["effect"] for s in d.named_effects] == ["film_yield"], d.rounds
    assert d.named_effects[0]["dropped"][0]["effect"] == "paste_yield"
    assert d.final.effects["film_yield"]["yield_stress_Pa"] == pytest.approx(0.3, rel=0.1)
    assert d.gap_after < 1.2 * d.noise


def test_the_candidates_fitted_in_parallel_give_the_same_result_bit_for_bit(reference):
    data = make_model_data(ModelRecipe(effects={FAST: HIDDEN[FAST]}, seed=3), reference)
    cands = [FAST, "normal_dashpot", "capillary"]
    serial = diagnose_shyshko(data, starts=2, candidates=cands, workers=1)
    parallel = diagnose_shyshko(data, starts=2, candidates=cands[::-1], workers=2)
    assert [s["effect"] for s in parallel.named_effects] == [FAST]
    assert np.array_equal(serial.final.x, parallel.final.x)
    for a, b in zip(serial.rounds, parallel.rounds, strict=True):
        assert [(r["effect"], r["gap_heldout_after"], r["params"]) for r in a] == [
            (r["effect"], r["gap_heldout_after"], r["params"]) for r in b]


@pytest.mark.slow  # 1-3 minutes each: four rounds of the forward selection
@pytest.mark.parametrize("gamma, setup", [(0.03, TwoSphereSetup()), (0.05, TwoSphereSetup()),
                                          (0.05, RUPTURE), (0.065, RUPTURE)],
                         ids=["0.03-volume", "0.05-volume", "0.05-rupture", "0.065-rupture"])
def test_a_meniscus_hidden_in_independent_data_is_named_beside_the_film(gamma, setup):
    """The squeeze-flow reference with its own meniscus (Willett's form, written in the
    reference model, not pcdem's effect): the Bingham film and the meniscus are named, γ
    within 20 %, and every speed is then fitted with R² ≥ 0.95. Where each mapping falls short
    (docs/diagnose.md): with the layers sized to the bridge's volume γ = 0.065 N/m is not
    named (a Herschel-Bulkley film's index takes part of it); with the layers to the rupture
    what 0.03 N/m leaves beside the films (1.19 times the noise) is under the naming rule's
    floor (1.2 times)."""
    data = make_reference(ReferenceRecipe(surface_tension_N_per_m=gamma))
    d = diagnose_shyshko(data, starts=INDEPENDENT_STARTS, setup=setup)
    _bingham_film(d)
    assert "capillary" in [s["effect"] for s in d.named_effects], d.rounds
    fitted = d.final.effects["capillary"]["surface_tension_N_per_m"]
    assert fitted == pytest.approx(gamma, rel=0.2)
    for speed in d.data.speeds():
        assert d.r2["final"][speed] >= 0.95, speed


@pytest.mark.slow  # about 1.5 minutes
def test_the_guard_refits_the_two_films_from_the_richer_forms_optimum():
    """The layers to the rupture, a 0.03 N/m meniscus: the squeeze film added to the yield
    film stops at a poor optimum (held-out 0.0404), which the Herschel-Bulkley film beat with
    n = 1.12 and part of the meniscus. Refitted from the form's optimum the pair does better
    than the form, and is kept (docs/diagnose.md, step 7)."""
    data = make_reference(ReferenceRecipe(surface_tension_N_per_m=0.03))
    d = diagnose_shyshko(data, starts=INDEPENDENT_STARTS, setup=RUPTURE)
    named = [s["effect"] for s in d.named_effects]
    assert named[:2] == ["film_yield", "lubrication"], d.rounds
    row = next(r for r in d.rounds[1] if r["effect"] == "lubrication")
    assert row["decision"].startswith("named (refitted"), d.rounds[1]
    assert d.gap_after < 1.25 * d.noise
