"""Trapezoidal time step of the Burgers rheological element (paper §4.3.1, Eqs. 5-10 corrected).

The element: a Maxwell spring k_m and dashpot η_m in series with a Kelvin-Voigt unit (spring
k_k parallel to dashpot η_k). All four carry the same force F; the overlap is the sum of the
spring, dashpot and Kelvin parts, u = u_s + u_d + u_k. Both springs are written incrementally,

    ΔF = k_m·Δu_s,    u̇_d = F/η_m,    F = F_k + η_k·u̇_k,   ΔF_k = k_k·Δu_k,

F_k being the force in the Kelvin spring. With constant coefficients F_k = k_k·u_k and this is
the textbook Burgers model; when the coefficients follow V_u (Eqs. 11-14) the incremental form
is the one that never creates energy (a total-form spring F_k = k_k(V_u)·u_k gains energy when
V_u grows while it is stretched; tests/laws/test_burger.py checks closed cycles).

The trapezoidal rule over a step Δt (n: start, n+1: end) gives

    Δu_d = Δt/(2η_m)·(F^n + F^{n+1})
    Δu_k = Δt/(η_k·B)·[(F^n + F^{n+1})/2 - F_k^n],    B = 1 + k_k·Δt/(2η_k)      (Eqs. 6, 8)

and summing the three parts, Δu = ΔF/k_m + Δu_d + Δu_k, solved for F^{n+1}:

    F^{n+1} = [Δu + Δt/(η_k·B)·F_k^n - D·F^n] / A                                (Eq. 5)
    A = Δt/(2η_k·B) + 1/k_m + Δt/(2η_m)                                           (Eq. 7)
    D = Δt/(2η_k·B) - 1/k_m + Δt/(2η_m)                                           (Eq. 10)

In the paper's variables (F_k^n = k_k·u_k^n) the Kelvin term is u_k^n·(1 - C/B) with
C = 1 - k_k·Δt/(2η_k), and u_k^{n+1} = [C·u_k^n + Δt/(2η_k)·(F^n + F^{n+1})]/B: the printed
Eq. 9 repeats Eq. 8 (its sign must be minus) and the printed Eq. 6 has A where C belongs. With
those two corrections Eqs. 5, 7 and 10 are exactly the derivation above. The scheme is
second-order accurate and A-stable (tests/laws/test_burgers_step.py).
"""

from numba import njit


@njit(cache=True)
def burgers_step(du, dt, f_prev, f_kelvin, k_m, eta_m, k_k, eta_k):
    """Force and Kelvin-spring force at the end of a step with overlap increment ``du``.

    Returns ``(F^{n+1}, F_k^{n+1})``. All coefficients must be positive (V_u > 0).
    """
    kelvin_flow = dt / (eta_k * (1.0 + k_k * dt / (2.0 * eta_k)))
    flow = 0.5 * kelvin_flow + dt / (2.0 * eta_m)
    a = flow + 1.0 / k_m
    d = flow - 1.0 / k_m
    f_new = (du + kelvin_flow * f_kelvin - d * f_prev) / a
    du_k = kelvin_flow * (0.5 * (f_prev + f_new) - f_kelvin)
    return f_new, f_kelvin + k_k * du_k
