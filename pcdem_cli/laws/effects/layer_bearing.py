"""The plastic contact of two paste layers where they meet: the paste's bearing capacity over
the contact disc, the shallow-overlap partner of ``film_yield``.

Two coated particles that touch press their paste layers into each other before any film forms
between the cores. A yield-stress paste pressed by a blunt body flows once the mean pressure on
the contact reaches its bearing capacity, N_c·τ_y: the limit load of a rigid-plastic (Tresca)
half-space under a circular punch, N_c = 5.69 for a smooth punch (Shield 1955; 6.05 rough,
Eason & Shield 1960; 2 + π for a strip, Prandtl). Over the disc where the two outer spheres
intersect, of radius a (a² = A² − x², x = (d² + A² − B²)/(2d), d = A + B − u, A and B the outer
radii; a wall: a² = 2Au − u²),

    F = N_c · τ_y · π a²    (≈ 2π N_c τ_y R*u at small u, R* of the outer radii).

The force grows with the area of contact, not with the paste volume overlapped: at equal strain
it grows as the square of the aggregate's size, so the stress it carries does not depend on the
size (``paste_yield``'s Y·V_u grows as the cube). Where ``film_yield`` is the paste squeezed out
of the narrowing gap between the cores (it vanishes as the layers just meet and peaks at core
contact), this is the paste pushed aside where the layers first meet: it holds a particle where
it lands at a shallow overlap. When both are on they add (two mechanisms of one flow, each
written where it governs: a simple upper estimate in between).

Rate-independent, against the motion, through the elastic-plastic element of ``paste_yield``
(``common.yield_element``: a spring F/δ capped at m_eff·ω², in series with a slider at ±F).

The same disc resists sliding: a Tresca paste sheared over it yields at τ_y, so the tangential
force is an elastic-plastic spring (stiffness τ_y·πa²/δ, capped at m_eff·ω² like the normal
one; the stored vector turned into the contact plane each step, as the law's is) capped at
τ_y·πa² (``shear_factor`` × that; 0 switches it off). Without it the law's Coulomb cap μ·|F_n|
would see only the law's own normal force, which at K = 1000 is millinewtons: the films would
hold the particles apart and let them slide on each other freely.

A paste's shear strength also grows with the normal stress on the plane it is sheared on:
Assaad, Harb & Maalouf (2014, J. Non-Newt. Fluid Mech. 214:18) measured cement pastes by direct
shear and found the Mohr-Coulomb law τ = C + σ tan φ, and Lu & Wang (2011, Cem. Concr. Compos.
33:319) found the same for fresh mortars. Over the disc that is τ_y·πa² + tan φ·N, with N the
normal force the contact carries when this effect acts (the law's, the films' before it in the
chain, and its own bearing force; a net pull leaves the cohesion alone, without a tension
cut-off below it). This is the friction that the films' normal force lacks otherwise: the
law's μ sees only its own force, so the law's own normal force (millinewtons at K = 1000) is
counted twice, once by the law's μ and once here. tan φ defaults to 0 (the
cohesion alone, as before); the trial model takes 0.3 (docs/run.md: no value of φ for a paste
at w/c 0.27-0.29 was found, so it is set on G0.22's published mass).
τ_y is in the paste's own unit, Pa: K does not multiply it. The two-sphere test's paste is a
bridge between bare spheres, not two layers meeting, so this effect is for specimens only.
"""

import math

from numba import njit
from pydantic import Field

from pcdem_cli.laws.effects import common
from pcdem_cli.laws.effects.common import yield_element
from pcdem_cli.laws.effects.film_yield import MAX_YIELD_STRESS_PA
from pcdem_cli.laws.effects.fitting import FittedField, Fitting
from pcdem_cli.laws.tangential import spring_slider
from pcdem_cli.schema import NonNegative, Positive, StrictModel

NAME = "layer_bearing"
#: in the paste's own unit (Pa): K does not scale it (module docstring)
SCALED_BY_K: tuple[str, ...] = ()
HISTORY: tuple[str, ...] = ("force", "shear_x", "shear_y", "shear_z")
PARAMS = ("yield_stress", "bearing_factor", "shear_factor", "friction", "yield_displacement",
          "cap_frequency_squared")
SIGNATURE = {"rate": "independent", "phase": "approach and separation, opposite to the motion",
             "range": "grows with the contact disc of the paste layers, from their first touch",
             "mix": "paste yield stress"}
APPLIES_TO = ("specimen",)

#: fitting range (``fitting.py``): as film_yield's in a specimen, 10 Pa to 30 kPa
FITTING = {"specimen": Fitting((FittedField("yield_stress_Pa", 1.0, 4.5),))}
#: the film it models is the paste layers' (a law without them is refused)
NEEDS_PASTE_LAYER = True
#: Shield (1955): a smooth rigid circular punch on a Tresca half-space
SHIELD_SMOOTH_PUNCH = 5.69


class Params(StrictModel):
    yield_stress_Pa: Positive = Field(
        le=MAX_YIELD_STRESS_PA, description="τ_y: yield stress of the paste (Pa), in its own "
        "unit (contact.scaling_K does not multiply it); as film_yield's")
    bearing_factor: Positive = Field(
        SHIELD_SMOOTH_PUNCH, le=10.0, description="N_c: the mean contact pressure at flow over "
        "τ_y (5.69 smooth circular punch, Shield 1955; 6.05 rough)")
    shear_factor: NonNegative = Field(
        1.0, le=10.0, description="the shear's cohesion is this × τ_y·πa² (1: a Tresca "
        "paste sheared over the disc; 0: none, only the Mohr-Coulomb part if tan φ > 0)")
    friction_coefficient: NonNegative = Field(
        0.0, le=2.0, description="tan φ: the Mohr-Coulomb part of the layers' shear, on the "
        "normal force the contact carries (0: the cohesion τ_y·πa² alone)")
    yield_displacement_m: Positive = Field(
        1.0e-5, description="δ: normal (and tangential) travel over which the force builds "
        "up after a reversal (m), as paste_yield's")
    cap_frequency_rad_per_s: Positive | None = Field(
        None, description="ω: the spring F/δ is at most m_eff·ω² (rad/s), as paste_yield's; "
        "none: uncapped")


def pack(p: Params) -> list[float]:
    return [p.yield_stress_Pa, p.bearing_factor, p.shear_factor, p.friction_coefficient,
            p.yield_displacement_m, common.packed_cap(p)]


#: its spring is capped at m_eff·ω², as paste_yield's
CAPPED = True


def step_limits(p: Params, volume_m3: float, radius_m: float) -> tuple[float, float]:
    """(stiffness N/m, explicit dashpot N·s/m) before the cap: the spring follows the contact
    disc, not V_u, so the cap is what binds."""
    return float("inf"), 0.0


@njit(cache=True, inline="always")
def contact_disc_area(u, outer_i, outer_j, wall):
    """π a² of the disc where two outer spheres (or a sphere and a wall) overlapping by u meet."""
    if u <= 0.0:
        return 0.0
    if wall:
        return math.pi * max(u * (2.0 * outer_i - u), 0.0)
    d = outer_i + outer_j - u
    x = (d * d + outer_i * outer_i - outer_j * outer_j) / (2.0 * d)
    return math.pi * max(outer_i * outer_i - x * x, 0.0)


_TAU, _N_C, _SHEAR, _MU, _DELTA, _CAP = 0, 1, 2, 3, 4, 5


@njit(cache=True)
def apply(c, f, params, hist):
    fn, ftx, fty, ftz, mx, my, mz = f
    if c.u <= 0.0:
        hist[0] = hist[1] = hist[2] = hist[3] = 0.0
        return fn, ftx, fty, ftz, mx, my, mz
    area = contact_disc_area(c.u, c.r_i + c.t_i, c.r_j + c.t_j, c.wall)
    limit = params[_N_C] * params[_TAU] * area
    k_max = c.m_eff * params[_CAP]
    held = yield_element(hist[0], limit, params[_DELTA], c.u_dot, c.dt, k_max)
    hist[0] = held
    shear = params[_SHEAR] * params[_TAU] * area + params[_MU] * max(fn + held, 0.0)
    k_t = min(shear / params[_DELTA], k_max)
    sx, sy, sz = spring_slider(hist, 1, k_t, c.dsx, c.dsy, c.dsz, shear, c.nx, c.ny, c.nz)
    return fn + held, ftx + sx, fty + sy, ftz + sz, mx, my, mz
