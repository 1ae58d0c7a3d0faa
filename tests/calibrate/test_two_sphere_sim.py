"""The fast two-sphere loop against the general single-contact driver, and the mapping."""

import numpy as np
import pytest

from pcdem_cli.calibrate.two_sphere_setup import TwoSphereSetup, imposed_history
from pcdem_cli.calibrate.two_sphere_sim import burger_response
from pcdem_cli.config.contact import ContactConfig
from pcdem_cli.data import shyshko_reference_csv
from pcdem_cli.io.two_sphere_csv import read_two_sphere
from pcdem_cli.laws import burger
from pcdem_cli.laws.driver import Pair, run_overlap_history
from pcdem_cli.laws.geometry import paste_overlap_volume
from pcdem_cli.synth.squeeze_flow import rupture_gap


def test_paste_layer_holds_the_bridge_at_core_contact():
    setup = TwoSphereSetup(core_radius_m=5e-3, bridge_volume_m3=27e-9)  # layers="volume"
    t = setup.paste_thickness_m
    assert paste_overlap_volume(2 * t, 5e-3, t, 5e-3, t, False) == pytest.approx(27e-9, rel=1e-10)
    assert setup.held_fields == {}


def test_the_layers_may_part_where_the_bridge_ruptures_and_the_films_are_the_bridge():
    setup = TwoSphereSetup(core_radius_m=5e-3, bridge_volume_m3=27e-9, layers="rupture")
    assert 2 * setup.paste_thickness_m == pytest.approx(rupture_gap(27e-9), rel=1e-14)
    assert setup.held_fields == {"bridge_volume_m3": 27e-9}


def test_history_reaches_core_contact_when_the_separation_starts():
    setup = TwoSphereSetup()
    curve = read_two_sphere(shyshko_reference_csv()).curves[50.0]
    time, overlap, first = imposed_history(setup, curve)
    assert np.all(np.diff(time) > 0)
    assert overlap[0] == 0.0
    assert overlap.max() == pytest.approx(2 * setup.paste_thickness_m, rel=1e-12)
    np.testing.assert_allclose(overlap[first:], 2 * setup.paste_thickness_m - curve.separation_m)


def test_fast_loop_equals_the_driver_on_a_fine_history():
    # same law, two call paths: the Numba loop with substeps and the Python driver sample by
    # sample; on a history already finer than the substep rule they must agree exactly
    setup = TwoSphereSetup()
    t = setup.paste_thickness_m
    contact = ContactConfig(scaling_K=1.0)
    time = np.linspace(0.0, 3.0, 3001)
    overlap = 2 * t * np.interp(time, [0.0, 1.0, 2.5, 3.0], [0.0, 1.0, -0.2, 0.4])
    fast = burger_response(time, overlap, 5e-3, t, burger.pack(contact))
    record = run_overlap_history(contact, Pair(5e-3, t, 5e-3, t), time, overlap)
    np.testing.assert_allclose(fast, record.force_N, rtol=1e-9, atol=1e-15)
    assert np.abs(fast).max() > 0  # the history loads, pulls and breaks the contact
