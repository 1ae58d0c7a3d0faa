"""The fit's evaluation budget: a fit cut at ``MAX_EVALUATIONS`` returns the best point it
evaluated, and its cost is that point's."""

import numpy as np
import pytest

from pcdem_cli.calibrate import burger_fit as bf
from pcdem_cli.calibrate.shyshko import TABLE2
from pcdem_cli.calibrate.two_sphere_setup import TwoSphereSetup
from pcdem_cli.diagnose import two_sphere_fit as tsf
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
