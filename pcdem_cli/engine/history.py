"""Contact-history table: one float64 row per listed pair, carried over at every rebuild.

Each pair of the Verlet list owns a row ``history[p, :]`` whose layout is the contact law's
``HISTORY`` names; slot 0 is the contact state, 0.0 meaning "no contact". A pair is oriented
by the stable particle ids (the owner has the smaller id), so an oriented quantity such as the
tangential spring keeps its sign when particles change slots.

At a rebuild only the rows with a non-zero state are carried: each is looked up, by binary
search in the owner's (sorted) row of the new list, through ``new_slot`` (old slot -> new
slot, -1 for a deleted particle, whose contacts are dropped). The cost is proportional to the
number of live contacts, and a step never looks at the history of past contacts, so the cost
per step does not grow with the length of the run.
"""

import numpy as np
from numba import njit, prange

from ..jit import PARALLEL_JIT


@njit(**PARALLEL_JIT)
def carry_over(old_owner, old_partner, old_history, new_slot, row_start, partner, n_hist):
    """History table of the new pair list; returns (history, number of contacts lost)."""
    history = np.zeros((partner.shape[0], n_hist))
    lost = np.zeros(old_owner.shape[0], dtype=np.int64)
    for p in prange(old_owner.shape[0]):
        if old_history[p, 0] == 0.0:
            continue
        i = new_slot[old_owner[p]]
        j = new_slot[old_partner[p]]
        if i < 0 or j < 0:
            continue  # a deleted particle: the contact goes with it
        lo = row_start[i]
        hi = row_start[i + 1]
        while lo < hi:  # first position in row i with partner >= j
            mid = (lo + hi) // 2
            if partner[mid] < j:
                lo = mid + 1
            else:
                hi = mid
        if lo < row_start[i + 1] and partner[lo] == j:
            for s in range(n_hist):
                history[lo, s] = old_history[p, s]
        else:
            lost[p] = 1
    return history, lost.sum()
