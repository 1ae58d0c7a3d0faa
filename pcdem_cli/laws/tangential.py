"""Tangential kernels shared by every law: frame rotation, Bingham-Hooke update, Coulomb cap.

Paper §4.3.2. The tangential force on particle i is kept in the contact's history as a vector
(N, global frame). Each call

1. rotates it into the current tangent plane (the contact normal turns as particles roll and
   move): the normal component is removed and the magnitude restored, as LIGGGHTS does with its
   shear history, so a pure frame rotation neither creates nor destroys stored force;
2. adds the spring increment -k_t·Δs of the relative tangential displacement Δs of i w.r.t. j;
3. lets the Bingham element flow if the force exceeds the yield F_y,tan (spring k_t in series with
   a slider at F_y,tan parallel to a dashpot η_t; Eq. 18 read through that series model);
4. caps the result at Coulomb friction μ·|F_n|.

All functions take and return plain floats; nothing allocates.
"""

import math

from numba import njit


@njit(cache=True)
def rotate_into_plane(fx, fy, fz, nx, ny, nz):
    """Project a stored tangential vector onto the plane normal to n, keeping its magnitude."""
    mag2 = fx * fx + fy * fy + fz * fz
    if mag2 == 0.0:
        return 0.0, 0.0, 0.0
    dot = fx * nx + fy * ny + fz * nz
    px = fx - dot * nx
    py = fy - dot * ny
    pz = fz - dot * nz
    p2 = px * px + py * py + pz * pz
    if p2 == 0.0:
        # The stored vector is now along the normal: it has no tangential direction left.
        return 0.0, 0.0, 0.0
    scale = math.sqrt(mag2 / p2)
    return px * scale, py * scale, pz * scale


@njit(cache=True)
def cap_magnitude(fx, fy, fz, limit):
    """Scale (fx, fy, fz) down to length ``limit`` if longer (Coulomb: limit = μ·|F_n|)."""
    mag = math.sqrt(fx * fx + fy * fy + fz * fz)
    if mag <= limit:
        return fx, fy, fz
    if limit <= 0.0:
        return 0.0, 0.0, 0.0
    scale = limit / mag
    return fx * scale, fy * scale, fz * scale


@njit(cache=True)
def spring_slider(hist, at, k, dsx, dsy, dsz, limit, nx, ny, nz):
    """One step of a stored tangential spring with a slider, for the effects that keep one
    (steps 1, 2 and 4 above): the vector in ``hist[at:at + 3]`` turned into the plane normal to
    n, loaded by −k·Δs, capped at ``limit``, stored back and returned."""
    sx, sy, sz = rotate_into_plane(hist[at], hist[at + 1], hist[at + 2], nx, ny, nz)
    sx, sy, sz = cap_magnitude(sx - k * dsx, sy - k * dsy, sz - k * dsz, limit)
    hist[at] = sx
    hist[at + 1] = sy
    hist[at + 2] = sz
    return sx, sy, sz


@njit(cache=True)
def bingham_hooke(fx, fy, fz, k_t, eta_t, f_yield, dt, dsx, dsy, dsz):
    """One step of a spring k_t in series with a Bingham element (slider F_y ∥ dashpot η_t).

    (fx, fy, fz) is the previous force on i, already rotated into the current plane; Δs the
    relative displacement increment of i w.r.t. j. Elastic trial F* = F - k_t·Δs. Below yield
    the slider holds (Eq. 18a, F = k_t·u_tan). Above it the dashpot flows at
    (|F| - F_y)/η_t along F; integrating that implicitly along the trial direction gives

        |F| - F_y = (|F*| - F_y) · η_t / (η_t + k_t·Δt),

    whose steady sliding limit at speed v is F = F_y + η_t·v, the Bingham law (Eq. 18b without
    its stray second derivative: F = F_y + η_t·(u̇ - Ḟ/k_t) for the series model).
    """
    tx = fx - k_t * dsx
    ty = fy - k_t * dsy
    tz = fz - k_t * dsz
    mag = math.sqrt(tx * tx + ty * ty + tz * tz)
    if mag <= f_yield:
        return tx, ty, tz
    denom = eta_t + k_t * dt
    excess = 0.0
    if denom > 0.0:
        excess = (mag - f_yield) * eta_t / denom
    scale = (f_yield + excess) / mag
    return tx * scale, ty * scale, tz * scale
