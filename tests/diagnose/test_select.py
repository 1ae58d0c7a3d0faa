"""The decision rule on candidate rows: the three checks, the tie, and each level's floor of
the third rule (the contact level's against the spread of a true model's gap over the noise)."""

import numpy as np

from pcdem_cli.diagnose import disagreement as dis
from pcdem_cli.diagnose.select import (
    MIN_GAP_OVER_NOISE,
    MIN_GAP_OVER_NOISE_CONTACT,
    TIE,
    decide,
    gap,
)
from pcdem_cli.synth.shyshko_reference import ReferenceRecipe, make_reference


def _rows(**gaps):
    """Candidate rows that pass the BIC check, with the held-out gaps given."""
    params = {"lubrication": {"mu": 1, "h": 1}, "herschel_bulkley": {"k": 1, "n": 1, "t": 1},
              "capillary": {"g": 1}}
    return [{"effect": e, "params": params[e], "bic": -100.0, "gap_heldout_after": g}
            for e, g in gaps.items()]


def test_a_candidate_must_pass_all_three_checks():
    rows = _rows(lubrication=0.05, capillary=0.095)
    assert decide(rows, 0.0, 0.1, 0.01) == "lubrication"
    assert rows[1]["decision"].startswith("rejected: does not shrink the held-out gap")
    assert decide(_rows(lubrication=0.05), -95.0, 0.1, 0.01) is None  # ΔBIC −5 only
    assert decide(_rows(lubrication=0.001), 0.0, 0.012, 0.01) is None  # gap within noise


def test_within_the_tie_the_candidate_with_fewer_parameters_is_named():
    rows = _rows(lubrication=0.0100, herschel_bulkley=0.0100 / (1 + TIE) * 1.001)
    assert decide(rows, 0.0, 0.1, 0.001) == "lubrication"
    rows = _rows(lubrication=0.0100, herschel_bulkley=0.0100 / (1 + TIE) * 0.99)
    assert decide(rows, 0.0, 0.1, 0.001) == "herschel_bulkley"


def test_each_level_judges_the_gap_to_explain_against_its_own_floor():
    gap_over_noise = 0.5 * (MIN_GAP_OVER_NOISE_CONTACT + MIN_GAP_OVER_NOISE)
    assert decide(_rows(lubrication=0.001), 0.0, gap_over_noise * 0.01, 0.01) is None
    assert decide(_rows(lubrication=0.001), 0.0, gap_over_noise * 0.01, 0.01,
                  MIN_GAP_OVER_NOISE_CONTACT) == "lubrication"


#: the speeds the default split holds out (mm/min)
HELD_OUT = (100.0, 50.0, 20.0)


def true_model_ratios(seeds: int, meniscus: float = 0.0) -> np.ndarray:
    """The reference (with ``meniscus``, γ cos θ in N/m) scored against itself without noise
    on the held-out speeds, over the noise the diagnosis estimates, for noise seeds 0 to
    ``seeds`` - 1 (also benchmarks/noise_floor.py's)."""
    clean = make_reference(ReferenceRecipe(surface_tension_N_per_m=meniscus, noise_fraction=0.0,
                                           noise_floor_N=0.0))
    out = []
    for seed in range(seeds):
        data = make_reference(ReferenceRecipe(surface_tension_N_per_m=meniscus, seed=seed))
        noise = np.mean([dis.noise_sigma(c.force_N) / np.abs(c.force_N).max()
                         for c in data.curves.values()])
        out.append(gap([data.curves[s] for s in HELD_OUT],
                       [clean.curves[s].force_N for s in HELD_OUT]) / noise)
    return np.array(out)


def test_the_contact_floor_is_above_what_the_noise_alone_gives_the_true_model():
    """The true model's held-out gap over the estimated noise: within the noise's spread of 1
    (0.98 ± 0.04 over 400 seeds, benchmarks/noise_floor.py), never at the floor."""
    ratios = true_model_ratios(20)
    assert 0.85 < np.mean(ratios) < 1.1
    assert max(ratios) < MIN_GAP_OVER_NOISE_CONTACT - 0.05
