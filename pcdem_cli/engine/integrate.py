"""Per-particle pass: gather pair forces, add walls, gravity and damping, then integrate.

One fused loop over particles (parallel, each iteration writes only its own particle):

1. gather: the pairs the particle owns (its CSR row) add +force, the pairs where it is the
   partner (second CSR) add -force, both in increasing pair order, so the sum is the same
   on every run for a given thread count (no atomics); torques likewise: the lever arm times
   n x ft on both sides, and the effects' couple (``moment`` columns 3-5, present only with
   effects) +M on the owner, -M on the partner;
2. walls: for the walls within reach at the last rebuild (``walls.near_walls``), the exact
   closest point (``walls.closest_point``) and the same contact law with ``wall=True``;
   the wall-contact history lives in ``wall_history[i, w, :]``; the effects see ω_i (walls do
   not rotate) and their couple acts on the particle;
3. gravity m_g g with the gravitational (true) mass;
4. local non-viscous damping (Cundall): each force and torque component is reduced by
   ``damping * |F_k|`` against the velocity component, a deposition aid that vanishes at rest;
5. leapfrog (velocity Verlet in kick-drift form): v(t+dt/2) = v(t-dt/2) + dt F(t)/m_in,
   x(t+dt) = x(t) + dt v(t+dt/2), likewise for the angular velocity with the isotropic moment
   of inertia of a sphere (no orientation is tracked: spheres are isotropic).

It returns the largest squared displacement since the last neighbour rebuild (a max
reduction over the threads: exact, so independent of the thread count), which tells the time
loop when to rebuild without a serial pass over the particles.
"""

import numpy as np
from numba import njit, prange

from ..jit import JIT, PARALLEL_JIT
from ..laws.contact_force import contact_force, contact_reach
from ..laws.contract import Contact
from .state import FLAG_FIXED
from .walls import RECORD, VELOCITY, closest_point


@njit(**JIT)
def _damped(f, velocity, damping):
    if velocity > 0.0:
        return f - damping * abs(f)
    if velocity < 0.0:
        return f + damping * abs(f)
    return f


@njit(**PARALLEL_JIT)
def advance_particles(particles, pairs, wall_arrays, law, params, gravity, damping, dt):
    """One step of every particle (module docstring); ``particles``, ``pairs`` and
    ``wall_arrays`` are ``state.ParticleArrays``, ``PairArrays`` and ``WallArrays``."""
    x, v, w, x_ref = particles.x, particles.v, particles.w, particles.x_ref
    core_radius, layer, flags = particles.core_radius, particles.layer, particles.flags
    mass_inertial, mass_gravity = particles.mass_inertial, particles.mass_gravity
    inertia = particles.inertia
    row_start, partner_start = pairs.row_start, pairs.partner_start
    partner_pairs, force, moment, arm = pairs.partner_pairs, pairs.force, pairs.moment, pairs.arm
    wall_kinds, walls, wall_near = wall_arrays.kinds, wall_arrays.rows, wall_arrays.near
    wall_history, wall_force = wall_arrays.history, wall_arrays.force
    couple = moment.shape[1] > 3
    largest = 0.0
    for i in prange(x.shape[0]):
        fx = mass_gravity[i] * gravity[0]
        fy = mass_gravity[i] * gravity[1]
        fz = mass_gravity[i] * gravity[2]
        tx = ty = tz = 0.0
        for p in range(row_start[i], row_start[i + 1]):
            fx += force[p, 0]
            fy += force[p, 1]
            fz += force[p, 2]
            tx += arm[p, 0] * moment[p, 0]
            ty += arm[p, 0] * moment[p, 1]
            tz += arm[p, 0] * moment[p, 2]
            if couple:
                tx += moment[p, 3]
                ty += moment[p, 4]
                tz += moment[p, 5]
        for k in range(partner_start[i], partner_start[i + 1]):
            p = partner_pairs[k]
            fx -= force[p, 0]
            fy -= force[p, 1]
            fz -= force[p, 2]
            tx += arm[p, 1] * moment[p, 0]
            ty += arm[p, 1] * moment[p, 1]
            tz += arm[p, 1] * moment[p, 2]
            if couple:
                tx -= moment[p, 3]
                ty -= moment[p, 4]
                tz -= moment[p, 5]
        r_t = core_radius[i] + layer[i]
        for k in range(wall_kinds.shape[0]):
            if wall_near[i, k] == 0:
                continue  # out of reach until the next rebuild (walls.near_walls)
            qx, qy, qz = closest_point(wall_kinds, walls, k, x[i, 0], x[i, 1], x[i, 2])
            dx, dy, dz = qx - x[i, 0], qy - x[i, 1], qz - x[i, 2]
            dist2 = dx * dx + dy * dy + dz * dz
            live = wall_history[i, k, 0] != 0.0
            if dist2 >= r_t * r_t and not live:
                continue  # the common case: far from this wall, no contact to keep
            dist = np.sqrt(dist2)
            u = r_t - dist
            if u <= 0.0 and (not live or u <= -contact_reach(law, layer[i], 0.0, params)):
                wall_history[i, k, :] = 0.0
                continue
            hist = wall_history[i, k]
            nx, ny, nz = dx / dist, dy / dist, dz / dist
            vx = v[i, 0] - walls[k, VELOCITY] + dist * (w[i, 1] * nz - w[i, 2] * ny)
            vy = v[i, 1] - walls[k, VELOCITY + 1] + dist * (w[i, 2] * nx - w[i, 0] * nz)
            vz = v[i, 2] - walls[k, VELOCITY + 2] + dist * (w[i, 0] * ny - w[i, 1] * nx)
            u_dot = vx * nx + vy * ny + vz * nz
            c = Contact(u, u_dot, dt, core_radius[i], layer[i], 0.0, 0.0, True, mass_inertial[i],
                        (vx - u_dot * nx) * dt, (vy - u_dot * ny) * dt, (vz - u_dot * nz) * dt,
                        nx, ny, nz, w[i, 0], w[i, 1], w[i, 2])
            fn, ftx, fty, ftz, mx, my, mz = contact_force(law, c, params, hist)
            cx, cy, cz = ftx - fn * nx, fty - fn * ny, ftz - fn * nz
            fx += cx
            fy += cy
            fz += cz
            tx += dist * (ny * ftz - nz * fty)
            ty += dist * (nz * ftx - nx * ftz)
            tz += dist * (nx * fty - ny * ftx)
            if couple:
                tx += mx
                ty += my
                tz += mz
            if walls[k, RECORD] != 0.0:
                wall_force[i, k, 0] = cx
                wall_force[i, k, 1] = cy
                wall_force[i, k, 2] = cz
        if flags[i] & FLAG_FIXED:
            continue
        if damping > 0.0:
            fx = _damped(fx, v[i, 0], damping)
            fy = _damped(fy, v[i, 1], damping)
            fz = _damped(fz, v[i, 2], damping)
            tx = _damped(tx, w[i, 0], damping)
            ty = _damped(ty, w[i, 1], damping)
            tz = _damped(tz, w[i, 2], damping)
        kick = dt / mass_inertial[i]
        v[i, 0] += kick * fx
        v[i, 1] += kick * fy
        v[i, 2] += kick * fz
        spin = dt / inertia[i]
        w[i, 0] += spin * tx
        w[i, 1] += spin * ty
        w[i, 2] += spin * tz
        x[i, 0] += dt * v[i, 0]
        x[i, 1] += dt * v[i, 1]
        x[i, 2] += dt * v[i, 2]
        ex = x[i, 0] - x_ref[i, 0]
        ey = x[i, 1] - x_ref[i, 1]
        ez = x[i, 2] - x_ref[i, 2]
        largest = max(largest, ex * ex + ey * ey + ez * ez)
    return largest
