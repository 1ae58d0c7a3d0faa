"""The decision rule on candidate rows: the three checks and the tie."""

from pcdem_cli.diagnose.select import TIE, decide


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
