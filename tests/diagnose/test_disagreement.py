"""The pieces of the disagreement map against independent answers: the noise estimate, the runs
test, the regions, and the sentence a researcher reads."""

import math

import numpy as np
import pytest

from pcdem_cli.diagnose import disagreement as dis
from pcdem_cli.io.two_sphere_csv import TwoSphereCurve


def test_noise_estimate_recovers_the_noise_on_a_smooth_curve():
    rng = np.random.default_rng(0)
    x = np.linspace(0.0, 1.0, 2000)
    smooth = np.sin(3.0 * x) * 5.0
    assert dis.noise_sigma(smooth + rng.normal(0.0, 0.1, x.size)) == pytest.approx(0.1, rel=0.1)
    assert dis.noise_sigma(smooth) < 1e-4


def test_runs_test_tells_blocks_from_noise():
    rng = np.random.default_rng(1)
    assert abs(dis.runs_z(rng.normal(size=400))) < 3.0
    blocks = np.repeat([1.0, -1.0] * 5, 40)  # ten long runs in 400 samples
    assert dis.runs_z(blocks) < -15.0
    # the closed form for n1 = n2 = 2 and runs = 2 (++--): mean 3, variance 2/3
    assert dis.runs_z(np.array([1.0, 1.0, -1.0, -1.0])) == pytest.approx(-1.0 / math.sqrt(2 / 3))


def curve(speed, offset):
    """A separation branch and an approach branch with a constant model offset."""
    s = np.concatenate([np.linspace(1e-5, 3e-3, 150), np.linspace(3e-3, 1e-5, 150)])
    force = np.concatenate([-np.exp(-s[:150] / 1e-3), np.exp(-s[150:] / 1e-3)]) * 1e-3
    return TwoSphereCurve(speed, np.linspace(0.0, 1.0, 300), s, force), force - offset


def test_a_constant_offset_at_every_speed_is_called_rate_independent():
    curves, model = {}, {}
    for speed in (200.0, 20.0):
        curves[speed], model[speed] = curve(speed, -2e-5)  # measured below the model
    rows = dis.disagreement_map(curves, model)
    assert all(r["systematic"] for r in rows)
    words = [x["description"] for x in dis.describe(rows)]
    assert any(w.startswith("separation phase, open gap, 200, 20 mm/min: measured force "
                            "exceeds the model") and "rate-independent offset" in w
               for w in words), words


def test_noise_alone_is_not_systematic():
    rng = np.random.default_rng(2)
    c, exact = curve(50.0, 0.0)
    noisy = TwoSphereCurve(50.0, c.time_s, c.separation_m, c.force_N + rng.normal(0, 1e-6, 300))
    rows = dis.disagreement_map({50.0: noisy}, {50.0: exact})
    assert not any(r["systematic"] for r in rows)
    assert dis.describe(rows) == []
