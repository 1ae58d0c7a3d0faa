"""Overlapped paste volume (Eqs. 3-4, cores discounted) against direct numerical integration."""

import math
from fractions import Fraction

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import quad

from pcdem_cli.laws.geometry import (
    cap_volume,
    core_contact_overlap,
    lens_volume,
    paste_overlap_volume,
)


def _disk_radius2(radius, centre, z):
    return max(0.0, radius * radius - (z - centre) ** 2)


def _integrated_pair_volume(u, r_i, t_i, r_j, t_j):
    """∫ over the axis of the cross-section of (A_i ∩ A_j) minus (C_i ∪ C_j).

    Every body is a sphere centred on the axis, so each cross-section is a disk and the paste
    section is π·max(0, min(outer radii)² - max(core radii)²): no cap formula involved.
    """
    big_i, big_j = r_i + t_i, r_j + t_j
    d = big_i + big_j - u

    def area(z):
        outer = min(_disk_radius2(big_i, 0.0, z), _disk_radius2(big_j, d, z))
        core = max(_disk_radius2(r_i, 0.0, z), _disk_radius2(r_j, d, z))
        return math.pi * max(0.0, outer - core)

    breaks = sorted({d - big_j, big_i, d - r_j, r_i})
    value, _ = quad(area, d - big_j, big_i, points=breaks, limit=200, epsabs=0, epsrel=1e-11)
    return value


def _integrated_wall_volume(u, r, t):
    big = r + t

    def area(z):  # plane at z = big - u, outside is z > big - u
        return math.pi * max(0.0, _disk_radius2(big, 0.0, z) - _disk_radius2(r, 0.0, z))

    value, _ = quad(area, big - u, big, points=[r], limit=200, epsabs=0, epsrel=1e-11)
    return value


@pytest.mark.parametrize(
    ("r_i", "t_i", "r_j", "t_j"),
    [(4e-3, 0.3e-3, 4e-3, 0.3e-3), (4e-3, 0.3e-3, 1e-3, 0.08e-3), (9e-3, 0.9e-3, 2.5e-3, 0.2e-3)],
)
@pytest.mark.parametrize("fraction", [0.05, 0.3, 0.55, 0.9, 1.0, 1.2])
def test_pair_volume_matches_integration(r_i, t_i, r_j, t_j, fraction):
    u = fraction * (t_i + t_j)
    expected = _integrated_pair_volume(u, r_i, t_i, r_j, t_j)
    assert paste_overlap_volume(u, r_i, t_i, r_j, t_j, False) == pytest.approx(expected, rel=1e-7)


@pytest.mark.parametrize("fraction", [0.1, 0.5, 1.0, 1.5])
def test_wall_volume_matches_integration(fraction):
    r, t = 4e-3, 0.3e-3
    u = fraction * t
    expected = _integrated_wall_volume(u, r, t)
    assert paste_overlap_volume(u, r, t, 0.0, 0.0, True) == pytest.approx(expected, rel=1e-7)


def test_lens_is_the_two_caps_of_eq3():
    """Eq. 3 as printed, with d_i, d_j from the radical plane, equals the lens volume."""
    a, b, d = 4.3e-3, 2.2e-3, 6.0e-3
    d_i = (d * d + a * a - b * b) / (2 * d)
    d_j = d - d_i
    eq3 = (
        math.pi / 3 * ((2 * a**3 - 3 * a**2 * d_i + d_i**3) + (2 * b**3 - 3 * b**2 * d_j + d_j**3))
    )
    assert lens_volume(a, b, d) == pytest.approx(eq3, rel=1e-12)
    assert cap_volume(a, a - d_i) == pytest.approx(
        math.pi / 3 * (2 * a**3 - 3 * a**2 * d_i + d_i**3)
    )


def test_zone_boundary_and_gap():
    assert core_contact_overlap(3e-4, 1e-4, False) == pytest.approx(4e-4)
    assert core_contact_overlap(3e-4, 1e-4, True) == pytest.approx(3e-4)
    assert paste_overlap_volume(-1e-6, 4e-3, 3e-4, 4e-3, 3e-4, False) == 0.0
    assert paste_overlap_volume(0.0, 4e-3, 3e-4, 4e-3, 3e-4, True) == 0.0



def _caps_lens_over_pi(a, b, d):
    """The lens over π as the two caps of the radical plane (Eq. 3), in exact rational
    arithmetic (Fraction arguments), with the tangency and inclusion cases."""
    if d >= a + b:
        return Fraction(0)
    if d <= abs(a - b):
        return Fraction(4, 3) * min(a, b) ** 3
    d_a = (d * d + a * a - b * b) / (2 * d)
    h_a, h_b = a - d_a, b - (d - d_a)
    return h_a * h_a * (3 * a - h_a) / 3 + h_b * h_b * (3 * b - h_b) / 3


@settings(max_examples=300, deadline=None)
@given(r_i=st.floats(1e-3, 1e-2), r_j=st.floats(1e-3, 1e-2), t_i=st.floats(1e-5, 1e-3),
       t_j=st.floats(1e-5, 1e-3), fraction=st.floats(0.0, 1.6))
def test_closed_form_volume_equals_the_exact_cap_form(r_i, r_j, t_i, t_j, fraction):
    """V_u from the closed-form lenses (one division) equals the four-lens cap form of Eq. 3
    evaluated exactly, in the paste, at the cores' touching and past it (fraction > 1)."""
    u = fraction * (t_i + t_j)
    big_i, big_j = r_i + t_i, r_j + t_j
    d = big_i + big_j - u
    R = [Fraction(x) for x in (r_i, big_i, r_j, big_j, d)]
    core_i, outer_i, core_j, outer_j, dist = R
    exact = (_caps_lens_over_pi(outer_i, outer_j, dist) - _caps_lens_over_pi(core_i, outer_j, dist)
             - _caps_lens_over_pi(outer_i, core_j, dist) + _caps_lens_over_pi(core_i, core_j, dist))
    expected = math.pi * float(exact)
    # the kernel's overlap h = R_i + R_j - d is rounded in float (a few ulp of d): dV/dh is the
    # lens's cross-section, at most π·2·R·u, which bounds what that rounding may change
    rounding = 16.0 * math.ulp(d) * math.pi * 2.0 * max(big_i, big_j) * u
    assert paste_overlap_volume(u, r_i, t_i, r_j, t_j, False) == pytest.approx(
        expected, rel=1e-9, abs=rounding + 1e-30)
    assert lens_volume(big_i, big_j, d) == pytest.approx(
        math.pi * float(_caps_lens_over_pi(outer_i, outer_j, dist)), rel=1e-9,
        abs=rounding + 1e-30)
