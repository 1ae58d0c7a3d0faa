"""Which of a quasi-static stage's two steps applies now (``numerics``: "Two steps").

The core spring may act before the next sample when some pair's paste travel left before its
cores touch, or some particle's before its core touches a wall, is within what the two can
close in one sampling interval at their present speeds (``engine.core_gap``).
``CLOSING_MARGIN`` covers particles that speed up within the interval, ``FLOOR_FRACTION`` of
the thinnest paste layer a bed at rest (speeds near zero). Checked before every sampling
interval, so a stage goes back to the paste step when the cores part again.
"""

import dataclasses

import numpy as np

from ...engine.core_gap import core_clearance
from .numerics import StageNumerics

#: the closing travel allowed for: this many times what the present speeds close in an interval
CLOSING_MARGIN = 3.0
#: and at least this fraction of the thinnest paste layer
FLOOR_FRACTION = 0.1


def core_may_touch(sim, interval_s: float) -> bool:
    """Whether any core may touch another or a wall within the next ``interval_s``.

    Only listed pairs and near walls are looked at; a pair that is not listed is more than the
    Verlet skin apart, so it counts only if the fastest particle could cover the skin over the
    horizon, which is then answered "may touch"."""
    p = sim.particles
    if p.n == 0:
        return False
    horizon = CLOSING_MARGIN * interval_s
    fastest = float(np.sqrt((p.velocity**2).sum(axis=1).max()))
    if 2.0 * fastest * horizon >= sim.skin:
        return True
    floor = FLOOR_FRACTION * float(p.layer_thickness.min())
    return core_clearance(sim, horizon) <= floor


def stepping(stage: StageNumerics, paste_step: bool) -> StageNumerics:
    """The numerics a stage steps with: ``stage`` if it may take the paste step, else the same
    with one step throughout (the stages' ``PASTE_STEP``)."""
    return stage if paste_step else dataclasses.replace(stage, dt_paste_s=None)


def quasi_static_step(sim, stage: StageNumerics, interval_s: float) -> float:
    """The step for the next ``interval_s``: ``stage.dt_paste_s`` while no core may touch,
    else ``stage.dt_s``."""
    if stage.dt_paste_s is None or core_may_touch(sim, interval_s):
        return stage.dt_s
    return stage.dt_paste_s
