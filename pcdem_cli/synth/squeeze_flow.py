"""Lubrication force of a Bingham liquid bridge between two equal spheres.

An independent physical model of the two-sphere experiment of Shyshko et al. (paper §5): it is
NOT the Burger law, so calibrating the Burger law on data made with it is a real test.

Geometry. Two spheres of radius R, surface gap h on the axis. Near the axis the local gap at
radial distance s is h(s) = h + s²/R (each surface contributes s²/2R). The liquid (volume V)
wets the spheres out to radius a, set by V = ∫₀ᵃ 2πs h(s) ds = π a² h + π a⁴ / (2R) (straight,
cylindrical meniscus, as the paper assumes in §4.2). With H = h(a), this gives

    H = sqrt(h² + 2V / (πR)).

Viscous part (Reynolds lubrication, Newtonian plastic viscosity μ): the squeeze-film pressure
p(s) = 6μ ḣ' ∫ₛᵃ σ / h(σ)³ dσ (ḣ' the approach speed) integrated over the wetted disc gives

    F_v = (3/2) π μ R² (v / h) (1 − h/H)²,

which is the closed form of Pitois, Moucheront & Chateau (2000), J. Colloid Interface Sci. 231,
26-31, for a finite bridge; for V → ∞ it tends to the Reynolds force 6πμR*²v/h, R* = R/2.

A shear-thinning (power-law) liquid, τ = k·γ̇ⁿ with flow index n ≠ 1 and consistency k in place
of μ: the plane-Poiseuille flux of a power-law fluid in a gap h(s) under a pressure gradient
G is q = 2n/(2n+1) (G/k)^(1/n) (h/2)^((2n+1)/n) per unit circumference; the squeeze drives
q = s·v/2 through radius s, so G(s) = 2k((2n+1)/n)ⁿ vⁿ sⁿ / h(s)^(2n+1), and the force is
F_v = π ∫₀ᵃ s² G(s) ds, integrated here by adaptive quadrature (for n = 1 it is the closed form
above). With a yield stress too, the plastic part below is added: a Herschel-Bulkley bridge.

Plastic part (yield stress τ_y, perfectly plastic lubrication limit): the pressure gradient is
|dp/ds| = 2τ_y / h(s), and the same integration gives a rate-independent force

    F_p = 2π τ_y R [a − sqrt(hR) · atan(a / sqrt(hR))].

The Bingham force is taken as the sum F_v + F_p (the superposition commonly used for
viscoplastic squeeze flow; exact in both the viscous and the plastic limit). Both resist the
motion: positive (pushing apart) while the spheres approach, negative (tension) while they
separate. The bridge ruptures at the static rupture distance of Lian, Thornton & Adams (1993),
J. Colloid Interface Sci. 161, 138-147: h_rupture = (1 + θ/2) V^(1/3).

A small roughness gap ``h_r`` is added to h so that the force is finite at contact (h = 0).

Meniscus (optional, surface tension γ > 0): the bridge's free surface pulls the spheres
together whatever the motion, by the closed form Willett, Adams, Johnson & Seville (2000,
Langmuir 16:9396) fitted to their Laplace-Young solutions for equal spheres,

    F_m = 2π R γ / (1 + 2.1 ŝ + 10 ŝ²),   ŝ = (h/2) √(R/V),

on the true gap h (a meniscus stays finite at contact, so no roughness gap). It is written here
on its own, from the paper, not taken from pcdem's ``capillary`` effect: the diagnosis is
tested on data that its candidates did not make.
"""

import math

from scipy.integrate import quad


def wetted_gap(h: float, radius: float, volume: float) -> float:
    """H, the surface gap at the edge of the wetted disc (m)."""
    return math.sqrt(h * h + 2.0 * volume / (math.pi * radius))


def wetted_radius(h: float, radius: float, volume: float) -> float:
    """a, the radius of the wetted disc (m): a² = R (H − h)."""
    return math.sqrt(radius * (wetted_gap(h, radius, volume) - h))


def viscous_force(h: float, speed: float, radius: float, volume: float, viscosity: float) -> float:
    """|F_v| (N) at gap h (m) and relative normal speed |ḣ| (m/s)."""
    big_h = wetted_gap(h, radius, volume)
    return 1.5 * math.pi * viscosity * radius**2 * speed / h * (1.0 - h / big_h) ** 2


def power_law_force(h: float, speed: float, radius: float, volume: float, consistency: float,
                    flow_index: float) -> float:
    """|F_v| (N) of a power-law liquid (consistency k in Pa·sⁿ, index n) at gap h (m) and
    approach speed |ḣ| (m/s): the pressure gradient of the squeeze integrated over the disc."""
    if flow_index == 1.0:
        return viscous_force(h, speed, radius, volume, consistency)
    n = flow_index
    scale = 2.0 * consistency * ((2.0 * n + 1.0) / n) ** n * speed**n
    a = wetted_radius(h, radius, volume)
    integral = quad(lambda s: s ** (n + 2.0) / (h + s * s / radius) ** (2.0 * n + 1.0), 0.0, a,
                    epsabs=0.0, epsrel=1e-10, limit=200)[0]
    return math.pi * scale * integral


def plastic_force(h: float, radius: float, volume: float, yield_stress: float) -> float:
    """|F_p| (N) at gap h (m): the rate-independent yield-stress resistance."""
    a = wetted_radius(h, radius, volume)
    root = math.sqrt(h * radius)
    return 2.0 * math.pi * yield_stress * radius * (a - root * math.atan(a / root))


def rupture_gap(volume: float, contact_angle: float = 0.0) -> float:
    """Static rupture distance of a liquid bridge (Lian et al. 1993), m."""
    return (1.0 + 0.5 * contact_angle) * volume ** (1.0 / 3.0)


def meniscus_force(h: float, radius: float, volume: float, surface_tension: float) -> float:
    """|F_m| (N): the meniscus's pull at gap h (m), Willett et al. (2000) for equal spheres."""
    s_hat = 0.5 * h * math.sqrt(radius / volume)
    return 2.0 * math.pi * radius * surface_tension / (1.0 + 2.1 * s_hat + 10.0 * s_hat * s_hat)


def bridge_force(
    h: float,
    h_dot: float,
    radius: float,
    volume: float,
    viscosity: float,
    yield_stress: float,
    roughness: float,
    surface_tension: float = 0.0,
    flow_index: float = 1.0,
) -> float:
    """Force of the bridge on the spheres (N): positive pushes them apart, negative pulls.

    ``h_dot`` > 0 while separating (the bridge resists: tension), < 0 while approaching. The
    meniscus (``surface_tension`` > 0) pulls in both. With ``flow_index`` n ≠ 1 the liquid is
    a power law and ``viscosity`` its consistency k (Pa·sⁿ).
    """
    pull = meniscus_force(h, radius, volume, surface_tension) if surface_tension > 0.0 else 0.0
    if h_dot == 0.0:
        return -pull
    gap = h + roughness
    viscous = power_law_force(gap, abs(h_dot), radius, volume, viscosity, flow_index)
    magnitude = viscous + plastic_force(gap, radius, volume, yield_stress)
    return -math.copysign(magnitude, h_dot) - pull
