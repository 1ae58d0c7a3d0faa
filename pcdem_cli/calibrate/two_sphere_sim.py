"""Drive one Burger contact through an imposed overlap history, fast (one Numba loop).

The contact goes through ``laws.contact_force.contact_force``, the function the engine and
the single-contact driver call (the law, then the enabled effects), with substeps so that
each step is short against the element's time constants and the paste layer: the update is
second-order accurate (laws/burgers_step.py), so this bounds the time-discretisation error.
"""

import math

import numpy as np
from numba import njit

from .. import interrupt, jit
from ..laws import burger, contact_force
from ..laws.contract import Contact

SUBSTEP_TIME_FRACTION = 0.05  # Δt ≤ this × the shortest of η_kn/k_kn and η_mn/k_mn
SUBSTEP_OVERLAP_FRACTION = 0.02  # |Δu| ≤ this × the paste thickness
# The trapezoidal update is A-stable, so a step longer than a time constant is still stable
# (only less accurate); capping the substeps keeps extreme trial parameters affordable.
MAX_SUBSTEPS = 64


def burger_response(time, overlap, r, t, params, effects=None):
    """Normal force (N) at each sample of ``overlap`` (m) at ``time`` (s); zero at the first.

    Two equal particles of core radius r and paste thickness t (m); ``params`` the packed
    Burger row (laws.burger.PARAMS); ``effects`` the packed effect row
    (``laws.effects.registry.pack_effects``), none by default.
    """
    jit.prepare()
    interrupt.check()  # the fits call this thousands of times: a safe point to stop
    row = params if effects is None else np.concatenate([params, [1.0], effects])
    width = contact_force.history_width(burger.NAME, row)
    return _response(contact_force.law_id(burger.NAME), time, overlap, r, t, row, width)


@njit(cache=True)
def _response(law, time, overlap, r, t, params, history_width):
    hist = np.zeros(history_width)
    force = np.zeros(time.size)
    tau = min(params[burger.B_EK] / params[burger.B_KK], params[burger.B_EM] / params[burger.B_KM])
    for k in range(1, time.size):
        dt = time[k] - time[k - 1]
        du = overlap[k] - overlap[k - 1]
        by_time = math.ceil(dt / (SUBSTEP_TIME_FRACTION * tau))
        by_overlap = math.ceil(abs(du) / (SUBSTEP_OVERLAP_FRACTION * t))
        n = min(MAX_SUBSTEPS, max(1, int(by_time), int(by_overlap)))
        h = dt / n
        fn = 0.0
        for j in range(1, n + 1):
            u = overlap[k - 1] + du * j / n
            c = Contact(u, du / dt, h, r, t, r, t, False, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0,
                        0.0, 0.0, 0.0)
            fn = contact_force.contact_force(law, c, params, hist)[0]
        force[k] = fn
    return force
