"""The effects library, each against its closed form: yield (rate independent, opposite to
the motion), shear thinning (force ∝ rate^n), capillary adhesion (4πR*γ, Derjaguin), the paste
on the mould (walls only), and what every effect declares about itself."""

import math

import numpy as np
import pytest

from pcdem_cli.laws.effects import capillary, chain, paste_yield, shear_thinning, wall_adhesion
from pcdem_cli.laws.geometry import paste_overlap_volume

R, T = 5e-3, 1e-3  # core radius, paste thickness (m)
U = 1.5e-3  # layer overlap (m)


def added(effect, params, u=U, u_dot=1e-3, wall=False):
    """Normal force the effect adds to a law force of zero."""
    fn, *_ = effect.apply(u, u_dot, 1e-4, R, T, R, T, wall, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0,
                          0.0, 0.0, 0.0, 0.0, np.array(params, dtype=float), np.zeros(0))
    return fn


def test_paste_yield_is_the_yield_base_times_the_overlapped_volume_at_any_speed():
    v_u = paste_overlap_volume(U, R, T, R, T, False)
    for speed in (1e-4, 1e-3, 1e-2):
        assert added(paste_yield, [2e5, 1e-6], u_dot=speed) == pytest.approx(2e5 * v_u, rel=1e-9)
        assert added(paste_yield, [2e5, 1e-6], u_dot=-speed) == pytest.approx(-2e5 * v_u,
                                                                             rel=1e-9)
    assert added(paste_yield, [2e5, 1e-6], u_dot=0.0) == 0.0
    assert added(paste_yield, [2e5, 1e-6], u=-1e-4) == 0.0  # layers apart: no bridge


def test_shear_thinning_grows_as_the_rate_to_the_power_n():
    v_u = paste_overlap_volume(U, R, T, R, T, False)
    ref = shear_thinning.REFERENCE_SPEED_M_PER_S
    assert added(shear_thinning, [3e5, 0.4], u_dot=ref) == pytest.approx(3e5 * v_u, rel=1e-12)
    slow, fast = (added(shear_thinning, [3e5, 0.4], u_dot=v) for v in (1e-4, 1e-2))
    assert fast / slow == pytest.approx(100.0**0.4, rel=1e-12)
    assert added(shear_thinning, [3e5, 0.4], u_dot=-1e-2) == pytest.approx(-fast)
    # n = 1 is a Newtonian dashpot of coefficient B V_u / v_ref
    assert added(shear_thinning, [3e5, 1.0], u_dot=2e-3) == pytest.approx(
        3e5 * v_u * 2e-3 / ref, rel=1e-12)


def test_capillary_adhesion_is_the_derjaguin_value_whatever_the_motion():
    gamma = 0.072
    outer = R + T
    # two equal spheres: R* = R/2, F = 2πRγ; a sphere on a wall: R* = R, F = 4πRγ
    for u_dot in (-1e-2, 0.0, 1e-2):
        assert added(capillary, [gamma], u_dot=u_dot) == pytest.approx(
            -2.0 * math.pi * outer * gamma, rel=1e-12)
    assert added(capillary, [gamma], wall=True) == pytest.approx(-4.0 * math.pi * outer * gamma,
                                                                 rel=1e-12)
    assert added(capillary, [gamma], u=-1e-5) == 0.0


def test_every_effect_declares_its_signature_and_where_it_applies():
    for effect in chain.EFFECTS:
        assert set(effect.SIGNATURE) == {"rate", "phase", "range", "mix"}, effect.NAME
        assert set(effect.APPLIES_TO) <= {"two_sphere", "specimen"} and effect.APPLIES_TO
        assert len(effect.pack(effect.Params.model_validate(
            _example(effect)))) == len(effect.PARAMS)


def _example(effect) -> dict:
    required = [n for n, f in effect.Params.model_fields.items() if f.is_required()]
    return {n: 1.0 for n in required}


def test_wall_adhesion_acts_at_walls_only_against_the_sliding():
    params = np.array([4e5, 1e5, 1e-6])
    v_u = paste_overlap_volume(U, R, T, 0.0, 0.0, True)
    ds = np.array([3e-7, -4e-7, 0.0])  # 5e-7 m in dt = 1e-4 s: 5 mm/s, far above v_reg
    out = wall_adhesion.apply(U, 0.0, 1e-4, R, T, 0.0, 0.0, True, 1.0, *ds, 0.0, 0.0, 1.0,
                              0.0, 0.0, 0.0, 0.0, params, np.zeros(0))
    assert out[0] == pytest.approx(-1e5 * v_u, rel=1e-12)  # adhesion pulls onto the wall
    shear = np.array(out[1:])
    assert np.linalg.norm(shear) == pytest.approx(4e5 * v_u, rel=1e-9)  # rate independent
    assert shear @ ds == pytest.approx(-np.linalg.norm(shear) * np.linalg.norm(ds))  # opposes
    pair = wall_adhesion.apply(U, 0.0, 1e-4, R, T, R, T, False, 1.0, *ds, 0.0, 0.0, 1.0,
                               0.0, 0.0, 0.0, 0.0, params, np.zeros(0))
    assert pair == (0.0, 0.0, 0.0, 0.0)
