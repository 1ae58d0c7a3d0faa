"""Cell-list neighbour search producing a Verlet half pair list in CSR form.

At a rebuild:

1. ``cell_order``: particles are binned in cubic cells of side >= the pair cutoff and
   counting-sorted by linear cell index (z slowest). The caller reorders every particle
   array in this order, so particles close in space are close in memory.
2. ``build_pairs``: in that order, the particles of a cell are contiguous, so the candidates of
   particle i are the 27 cells around its cell. A pair (i, j) is kept once (half list), owned
   by the particle with the smaller stable id, if the gap between the outer surfaces is below
   ``reach + skin``. Rows come out sorted by the owner slot and, within a row, by j (cells are
   visited in increasing index, and slots increase with the cell index), which the history
   carry-over uses for a binary search. Two passes (count, then fill) keep it parallel and
   deterministic.
3. ``build_partner_index``: a second CSR lists, for each particle, the pairs in which it is
   the partner j, in increasing pair order, so the force gather visits a fixed order.

The list stays valid until some particle has moved more than skin/2 since the rebuild.
"""

import numpy as np
from numba import njit, prange

from ..jit import JIT, PARALLEL_JIT

#: the grid never has more cells than this many per particle (sparse, spread-out systems
#: get larger cells instead of a huge empty grid)
_MAX_CELLS_PER_PARTICLE = 8


@njit(**JIT)
def _grid(x, cutoff):
    n = x.shape[0]
    lo = np.empty(3)
    hi = np.empty(3)
    for d in range(3):
        lo[d] = x[0, d]
        hi[d] = x[0, d]
    for i in range(1, n):
        for d in range(3):
            lo[d] = min(lo[d], x[i, d])
            hi[d] = max(hi[d], x[i, d])
    size = cutoff
    max_cells = max(_MAX_CELLS_PER_PARTICLE * n, 27)
    while True:
        dims = np.empty(3, dtype=np.int64)
        for d in range(3):
            dims[d] = int((hi[d] - lo[d]) / size) + 1
        if dims[0] * dims[1] * dims[2] <= max_cells:
            return lo, size, dims
        size *= 1.5


@njit(**JIT)
def cell_order(x, cutoff):
    """Counting sort of the particles by cell; returns (order, lo, cell size, dims)."""
    n = x.shape[0]
    lo, size, dims = _grid(x, cutoff)
    n_cells = dims[0] * dims[1] * dims[2]
    cell = np.empty(n, dtype=np.int64)
    count = np.zeros(n_cells + 1, dtype=np.int64)
    for i in range(n):
        cx = int((x[i, 0] - lo[0]) / size)
        cy = int((x[i, 1] - lo[1]) / size)
        cz = int((x[i, 2] - lo[2]) / size)
        c = (cz * dims[1] + cy) * dims[0] + cx
        cell[i] = c
        count[c + 1] += 1
    for c in range(n_cells):
        count[c + 1] += count[c]
    order = np.empty(n, dtype=np.int64)
    fill = count[:-1].copy()
    for i in range(n):  # stable: equal cells keep their previous relative order
        order[fill[cell[i]]] = i
        fill[cell[i]] += 1
    return order, lo, size, dims


@njit(**JIT)
def cell_starts(x, lo, size, dims):
    """CSR start of each cell for particles already sorted by cell."""
    n_cells = dims[0] * dims[1] * dims[2]
    start = np.zeros(n_cells + 1, dtype=np.int64)
    for i in range(x.shape[0]):
        cx = int((x[i, 0] - lo[0]) / size)
        cy = int((x[i, 1] - lo[1]) / size)
        cz = int((x[i, 2] - lo[2]) / size)
        start[(cz * dims[1] + cy) * dims[0] + cx + 1] += 1
    for c in range(n_cells):
        start[c + 1] += start[c]
    return start


@njit(**JIT)
def _visit(i, x, radius, ids, lo, size, dims, start, reach_skin, out_j, write):
    """Count (and, if ``write``, store into out_j) the pairs owned by particle i."""
    cx = int((x[i, 0] - lo[0]) / size)
    cy = int((x[i, 1] - lo[1]) / size)
    cz = int((x[i, 2] - lo[2]) / size)
    found = 0
    for nz in range(max(cz - 1, 0), min(cz + 2, dims[2])):
        for ny in range(max(cy - 1, 0), min(cy + 2, dims[1])):
            for nx in range(max(cx - 1, 0), min(cx + 2, dims[0])):
                c = (nz * dims[1] + ny) * dims[0] + nx
                for j in range(start[c], start[c + 1]):
                    if ids[j] <= ids[i]:
                        continue
                    dx = x[j, 0] - x[i, 0]
                    dy = x[j, 1] - x[i, 1]
                    dz = x[j, 2] - x[i, 2]
                    reach = radius[i] + radius[j] + reach_skin
                    if dx * dx + dy * dy + dz * dz < reach * reach:
                        if write:
                            out_j[found] = j
                        found += 1
    return found


@njit(**PARALLEL_JIT)
def build_pairs(x, radius, ids, lo, size, dims, reach_skin):
    """Half pair list (row_start (n+1,), partner (m,)) for cell-sorted particles.

    ``radius`` is the outer radius R_T; pairs whose surface gap is below ``reach_skin``
    (the law's reach plus the Verlet skin) are listed.
    """
    n = x.shape[0]
    start = cell_starts(x, lo, size, dims)
    counts = np.zeros(n, dtype=np.int64)
    dummy = np.empty(0, dtype=np.int64)
    for i in prange(n):
        counts[i] = _visit(i, x, radius, ids, lo, size, dims, start, reach_skin, dummy, False)
    row_start = np.zeros(n + 1, dtype=np.int64)
    for i in range(n):
        row_start[i + 1] = row_start[i] + counts[i]
    partner = np.empty(row_start[n], dtype=np.int64)
    for i in prange(n):
        _visit(i, x, radius, ids, lo, size, dims, start, reach_skin,
               partner[row_start[i]:row_start[i + 1]], True)
    return row_start, partner


@njit(**JIT)
def pair_owners(row_start):
    """Owner slot i of every pair (the CSR row of each pair)."""
    n = row_start.shape[0] - 1
    owner = np.empty(row_start[n], dtype=np.int64)
    for i in range(n):
        for p in range(row_start[i], row_start[i + 1]):
            owner[p] = i
    return owner


@njit(**JIT)
def build_partner_index(partner, n):
    """CSR (partner_start (n+1,), partner_pairs) of the pairs where each particle is j."""
    start = np.zeros(n + 1, dtype=np.int64)
    for p in range(partner.shape[0]):
        start[partner[p] + 1] += 1
    for i in range(n):
        start[i + 1] += start[i]
    pairs = np.empty(partner.shape[0], dtype=np.int64)
    fill = start[:-1].copy()
    for p in range(partner.shape[0]):
        pairs[fill[partner[p]]] = p
        fill[partner[p]] += 1
    return start, pairs
