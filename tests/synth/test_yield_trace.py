"""The shipped paste yield is the trace of Carbopol's 42 Pa through the two-sphere test."""

import numpy as np
import pytest

from pcdem_cli.config import load_config
from pcdem_cli.synth.yield_trace import traced_yield_base
from tests.conftest import CONFIGS


def test_the_trace_is_the_least_squares_yield_of_the_bridges_plastic_force():
    y, _, force, v_u = traced_yield_base()

    def residual(value):
        return float(((force - value * v_u) ** 2).sum())

    assert residual(y) < residual(0.99 * y) and residual(y) < residual(1.01 * y)
    assert traced_yield_base(84.0)[0] == pytest.approx(2.0 * y, rel=1e-12)  # linear in τ_y
    assert 1e4 < y < 1e6  # Table 2's magnitudes: a Carbopol bridge carries millinewtons


def test_paper_yaml_ships_the_traced_yield_scaled_by_K():
    """The calibration on G0.22's facts kept the trace (docs/run.md, "Calibration")."""
    cfg = load_config(CONFIGS / "G022.yaml")
    shipped = cfg.contact.effects["paste_yield"].yield_base_N_per_m3
    assert shipped == pytest.approx(traced_yield_base()[0], rel=0.01)
    assert np.isclose(cfg.contact.scaling_K, 1e5)
