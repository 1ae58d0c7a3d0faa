"""The strain at which a curve reaches a stress: linear between samples, None if never."""

import numpy as np
import pytest

from pcdem_cli.measure.press_curve import StressStrain, strain_at_stress


def test_interpolates_between_the_samples_around_the_first_crossing():
    curve = StressStrain(np.array([0.0, 0.1, 0.2]), np.array([1.0, 3.0, 7.0]), "load")
    assert strain_at_stress(curve, 2.0) == pytest.approx(0.05)
    assert strain_at_stress(curve, 5.0) == pytest.approx(0.15)
    assert strain_at_stress(curve, 0.5) == 0.0  # already above at the first sample
    assert strain_at_stress(curve, 8.0) is None
