"""Pair contact forces, evaluated once per listed pair into per-pair arrays.

For pair p = (i, j) (i the owner): n is the unit normal from i to j, u = R_T,i + R_T,j - |x_j -
x_i| the overlap of the outer layers, and the contact point lies on the radical plane of the
two outer spheres, at lever arms a_i, a_j from the centres (a_i = a_j = |x_j - x_i|/2 for
equal spheres). The relative velocity of i with respect to j at that point is

    v_rel = v_i - v_j + a_i w_i x n + a_j w_j x n,

its normal part gives u_dot = v_rel . n (positive approaching) and its tangential part, times
dt, the tangential displacement increment passed to the law. The force on i is
F_i = -fn n + ft, on j it is -F_i; the torques are a_i n x ft on i and a_j n x ft on j.

The law and its effects are one call, ``laws.contact_force.contact_force``, inlined here.
Effects (``pcdem_cli.laws.effects``) see the relative angular velocity w_i - w_j and may add
a couple M (rolling resistance): M on i, -M on j. ``moment`` then has six columns
(``contact_force.moment_width``), n x ft and M; without effects it has three, and the only
cost is one predictable branch per contact.

Nothing is accumulated here: each pair writes only its own row of ``force``, ``moment`` (n x
ft, then M) and ``arm``, so the loop is free of races; ``integrate.advance_particles`` gathers
them per particle in a fixed order.

A listed pair that is not in contact (u <= 0 and state 0) costs only the distance test and
writes nothing: a pair without a contact state has zero rows of ``force`` and ``moment``
(they start at zero at every rebuild, a contact that ends writes its zero force or clears them,
and nothing else writes them), and skipping the ~10 000 such pairs' writes of a struck-off
Ca0.29 specimen saves memory traffic every step. A new contact forms only at u > 0; an existing
one is kept down to u = -reach (cohesive laws) and forgotten beyond, or when the law sets its
state to 0.
"""

import numpy as np
from numba import njit, prange

from ..jit import PARALLEL_JIT
from ..laws.contact_force import contact_force, contact_reach
from ..laws.contract import Contact


@njit(**PARALLEL_JIT)
def pair_forces(particles, pairs, law, params, dt):
    """Fill force (m, 3), moment (m, 3 or 6) and arm (m, 2) of every listed pair
    (``particles``: ``state.ParticleArrays``, ``pairs``: ``state.PairArrays``)."""
    x, v, w = particles.x, particles.v, particles.w
    core_radius, layer = particles.core_radius, particles.layer
    mass_inertial = particles.mass_inertial
    owner, partner, history = pairs.owner, pairs.partner, pairs.history
    force, moment, arm = pairs.force, pairs.moment, pairs.arm
    couple = moment.shape[1] > 3
    for p in prange(owner.shape[0]):
        i = owner[p]
        j = partner[p]
        dx = x[j, 0] - x[i, 0]
        dy = x[j, 1] - x[i, 1]
        dz = x[j, 2] - x[i, 2]
        dist2 = dx * dx + dy * dy + dz * dz
        r_ti = core_radius[i] + layer[i]
        r_tj = core_radius[j] + layer[j]
        touching = r_ti + r_tj
        live = history[p, 0] != 0.0
        if not live and dist2 >= touching * touching:
            continue  # apart, no contact to keep: its rows are zero already (docstring)
        dist = np.sqrt(dist2)
        u = touching - dist
        if u <= 0.0 and u <= -contact_reach(law, layer[i], layer[j], params):
            # a contact stretched beyond the law's reach: forgotten, its rows cleared
            history[p, :] = 0.0
            force[p, 0] = force[p, 1] = force[p, 2] = 0.0
            moment[p, 0] = moment[p, 1] = moment[p, 2] = 0.0
            if couple:
                moment[p, 3] = moment[p, 4] = moment[p, 5] = 0.0
            continue
        hist = history[p]  # the view is made only for contacts (views cost refcounting)
        inv_dist = 1.0 / dist  # one division instead of four
        nx, ny, nz = dx * inv_dist, dy * inv_dist, dz * inv_dist
        a_i = 0.5 * (dist + (r_ti * r_ti - r_tj * r_tj) * inv_dist)  # radical plane
        a_j = dist - a_i
        wx = a_i * w[i, 0] + a_j * w[j, 0]
        wy = a_i * w[i, 1] + a_j * w[j, 1]
        wz = a_i * w[i, 2] + a_j * w[j, 2]
        vx = v[i, 0] - v[j, 0] + (wy * nz - wz * ny)
        vy = v[i, 1] - v[j, 1] + (wz * nx - wx * nz)
        vz = v[i, 2] - v[j, 2] + (wx * ny - wy * nx)
        u_dot = vx * nx + vy * ny + vz * nz
        dsx = (vx - u_dot * nx) * dt
        dsy = (vy - u_dot * ny) * dt
        dsz = (vz - u_dot * nz) * dt
        m_i, m_j = mass_inertial[i], mass_inertial[j]
        m_eff = m_i * m_j / (m_i + m_j)
        c = Contact(u, u_dot, dt, core_radius[i], layer[i], core_radius[j], layer[j], False,
                    m_eff, dsx, dsy, dsz, nx, ny, nz, w[i, 0] - w[j, 0], w[i, 1] - w[j, 1],
                    w[i, 2] - w[j, 2])
        fn, ftx, fty, ftz, mx, my, mz = contact_force(law, c, params, hist)
        force[p, 0] = ftx - fn * nx
        force[p, 1] = fty - fn * ny
        force[p, 2] = ftz - fn * nz
        moment[p, 0] = ny * ftz - nz * fty
        moment[p, 1] = nz * ftx - nx * ftz
        moment[p, 2] = nx * fty - ny * ftx
        if couple:
            moment[p, 3] = mx
            moment[p, 4] = my
            moment[p, 5] = mz
        arm[p, 0] = a_i
        arm[p, 1] = a_j


@njit(**PARALLEL_JIT)
def largest_overlap_fraction(owner, partner, x, outer_radius):
    """max over listed pairs of u / min(R_T,i, R_T,j) (0 when nothing overlaps)."""
    worst = np.zeros(owner.shape[0])
    for p in prange(owner.shape[0]):
        i = owner[p]
        j = partner[p]
        d = np.sqrt((x[j, 0] - x[i, 0]) ** 2 + (x[j, 1] - x[i, 1]) ** 2
                    + (x[j, 2] - x[i, 2]) ** 2)
        worst[p] = (outer_radius[i] + outer_radius[j] - d) / min(outer_radius[i], outer_radius[j])
    return max(worst.max(), 0.0) if owner.shape[0] else 0.0
