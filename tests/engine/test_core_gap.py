"""The paste travel left before cores touch (engine.core_gap) against the geometry by hand, and
the choice of a quasi-static stage's step that rests on it (protocols.specimen.step)."""

import dataclasses

import numpy as np
import pytest

from pcdem_cli.engine.core_gap import core_clearance
from pcdem_cli.engine.simulation import Simulation
from pcdem_cli.engine.state import spheres
from pcdem_cli.engine.walls import cylinder, disk
from pcdem_cli.protocols.specimen import step
from pcdem_cli.protocols.specimen.numerics import StageNumerics

CORE, LAYER = 4.0e-3, 0.4e-3


def _pair(gap_between_outer: float, z: float, speeds=((0.0, 0.0, 0.0), (0.0, 0.0, 0.0))):
    """Two coated spheres side by side at height z above the bottom; their outer layers
    ``gap_between_outer`` apart (negative: overlapping)."""
    outer = CORE + LAYER
    x = np.array([[0.0, 0.0, z], [2.0 * outer + gap_between_outer, 0.0, z]])
    p = spheres(x, CORE, 2600.0, layer_thickness=LAYER, layer_density=2100.0)
    p.velocity[:] = speeds
    walls = [disk((0.0, 0.0, 0.0), (0.0, 0.0, 1.0), 0.1), cylinder((0.0, 0.0, 0.0),
                                                                    (0.0, 0.0, 1.0), 0.05, 0.2)]
    return Simulation(p, walls, law="burger", params=_params(), dt=1e-5, skin=1e-3)


def _params():
    from pcdem_cli.config.contact import ContactConfig
    from pcdem_cli.laws.contact_force import packed_params
    return packed_params(ContactConfig())


def test_the_travel_left_is_the_paste_between_the_cores_or_the_core_and_a_wall():
    # outer layers overlapping by 0.3 mm: the cores are 2·0.4 - 0.3 = 0.5 mm apart
    assert core_clearance(_pair(-0.3e-3, 0.05)) == pytest.approx(0.5e-3, rel=1e-9)
    # the same pair lowered onto the bottom, its outer layer 0.25 mm into it: 0.15 mm left
    assert core_clearance(_pair(-0.3e-3, CORE + LAYER - 0.25e-3)) == pytest.approx(0.15e-3,
                                                                                   rel=1e-9)
    # cores pressed 0.1 mm into each other: negative
    assert core_clearance(_pair(-0.9e-3, 0.05)) == pytest.approx(-0.1e-3, rel=1e-9)


def test_the_horizon_takes_off_what_the_speeds_can_close():
    sim = _pair(-0.3e-3, 0.05, speeds=((1e-3, 0.0, 0.0), (0.0, -2e-3, 0.0)))
    # |v_i| + |v_j| = 3 mm/s over 0.1 s: 0.3 mm of the 0.5 mm (the direction is not used)
    assert core_clearance(sim, 0.1) == pytest.approx(0.2e-3, rel=1e-9)


def test_the_paste_step_applies_only_while_no_core_may_touch():
    stage = StageNumerics(dt_s=1e-4, mass_scaling=10.0, spring_limit_s=5e-4,
                          viscous_limit_s=np.inf, dt_paste_s=5e-4)
    far = _pair(-0.3e-3, 0.05)  # 0.5 mm left, at rest: above the floor of 0.04 mm
    assert step.quasi_static_step(far, stage, 0.2) == 5e-4
    close = _pair(-0.77e-3, 0.05)  # 0.03 mm left: within the floor
    assert step.quasi_static_step(close, stage, 0.2) == 1e-4
    moving = _pair(-0.3e-3, 0.05, speeds=((0.5e-3, 0.0, 0.0), (0.0, 0.0, 0.0)))
    # 3 × 0.2 s × 0.5 mm/s = 0.3 mm, plus the floor: still short of 0.5 mm
    assert step.quasi_static_step(moving, stage, 0.2) == 5e-4
    faster = _pair(-0.3e-3, 0.05, speeds=((1e-3, 0.0, 0.0), (0.0, 0.0, 0.0)))
    assert step.quasi_static_step(faster, stage, 0.2) == 1e-4  # 0.6 mm could close
    one_step = step.stepping(stage, paste_step=False)
    assert one_step == dataclasses.replace(stage, dt_paste_s=None)
    assert step.stepping(stage, paste_step=True) is stage
    assert step.quasi_static_step(far, one_step, 0.2) == 1e-4


def test_the_convergence_variants_scale_both_steps():
    stage = StageNumerics(1e-4, 100.0, 5e-4, np.inf, 4e-4)
    half = stage.with_step(0.5)
    assert (half.dt_s, half.dt_paste_s, half.mass_scaling) == (5e-5, 2e-4, 100.0)
    light = stage.with_inertia(0.5)
    assert light.mass_scaling == 50.0
    assert light.dt_s == pytest.approx(1e-4 / np.sqrt(2.0))
    assert light.dt_paste_s == pytest.approx(4e-4 / np.sqrt(2.0))
