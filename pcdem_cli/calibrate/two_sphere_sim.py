"""Drive one Burger contact through an imposed overlap history, fast (one Numba loop).

The law is called exactly as the engine calls it (``laws.burger.force``, then the enabled
effects of ``laws.effects.chain``), with substeps so that
each step is short against the element's time constants and the paste layer: the update is
second-order accurate (laws/burgers_step.py), so this bounds the time-discretisation error.
"""

import math

import numpy as np
from numba import njit

from ..laws import burger
from ..laws.effects import chain

N_EFFECT_HISTORY = len(chain.history_names())
NO_EFFECTS = chain.pack_effects({})

SUBSTEP_TIME_FRACTION = 0.05  # Δt ≤ this × the shortest of η_kn/k_kn and η_mn/k_mn
SUBSTEP_OVERLAP_FRACTION = 0.02  # |Δu| ≤ this × the paste thickness
# The trapezoidal update is A-stable, so a step longer than a time constant is still stable
# (only less accurate); capping the substeps keeps extreme trial parameters affordable.
MAX_SUBSTEPS = 64


def burger_response(time, overlap, r, t, params, effects=None):
    """Normal force (N) at each sample of ``overlap`` (m) at ``time`` (s); zero at the first.

    Two equal particles of core radius r and paste thickness t (m); ``params`` the packed
    Burger row (laws.burger.PARAMS); ``effects`` the packed effect row (chain.pack_effects),
    none by default.
    """
    return _response(time, overlap, r, t, params, NO_EFFECTS if effects is None else effects)


@njit(cache=True)
def _response(time, overlap, r, t, params, effects):
    hist = np.zeros(len(burger.HISTORY))
    effect_hist = np.zeros(N_EFFECT_HISTORY)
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
            fn, _, _, _ = burger.force(
                u, du / dt, h, r, t, r, t, False, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, params, hist
            )
            fn, _, _, _ = chain.apply_effects(
                u, du / dt, h, r, t, r, t, False, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0,
                fn, 0.0, 0.0, 0.0, effects, effect_hist,
            )  # fmt: skip
        force[k] = fn
    return force
