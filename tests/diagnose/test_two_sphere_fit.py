"""The fit's evaluation budget: a fit cut at ``MAX_EVALUATIONS`` returns the best point it
evaluated, and its cost is that point's."""

import numpy as np
import pytest

from pcdem_cli.calibrate import burger_fit as bf
from pcdem_cli.calibrate.shyshko import TABLE2
from pcdem_cli.calibrate.two_sphere_setup import TwoSphereSetup
from pcdem_cli.diagnose import two_sphere_fit as tsf
from pcdem_cli.diagnose.candidates import PARTS
from pcdem_cli.synth.shyshko_reference import ReferenceRecipe, make_reference


@pytest.fixture(scope="module")
def curves():
    data = make_reference(ReferenceRecipe())
    return [data.curves[200.0], data.curves[10.0]]


def _cost(x, curves):
    r = tsf.scaled_residuals(x, curves, TwoSphereSetup(), ())
    return 0.5 * float(r @ r)


def test_a_fit_cut_at_its_budget_keeps_the_best_point_it_evaluated(monkeypatch, curves):
    x0 = bf.to_vector(TABLE2)
    full = tsf._solve(x0, bf.LOWER, bf.UPPER, curves, TwoSphereSetup(), ())
    monkeypatch.setattr(tsf, "MAX_EVALUATIONS", 30)
    cut = tsf._solve(x0, bf.LOWER, bf.UPPER, curves, TwoSphereSetup(), ())
    assert cut.cost == pytest.approx(_cost(cut.x, curves), rel=1e-12)
    assert cut.cost < _cost(x0, curves)  # it moved, downhill
    assert cut.cost > full.cost  # and stopped short of the optimum
    assert not np.array_equal(cut.x, full.x)


def test_a_pair_and_its_richer_form_map_onto_each_other():
    """``candidates.PARTS``: the pair's values as the form's at n = 1, and back."""
    to_form, to_pair = PARTS[frozenset(("film_yield", "lubrication"))]
    pair = {"lubrication": {"viscosity_Pa_s": 4.9, "min_gap_m": 5e-5},
            "film_yield": {"yield_stress_Pa": 42.0, "yield_displacement_m": 2e-6}}
    form = to_form(pair)
    assert form["flow_index"] == 1.0
    assert to_pair(form) == pair
