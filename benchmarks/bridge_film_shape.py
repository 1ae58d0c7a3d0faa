"""Which part of the films' shape leaves the held-out gap on the squeeze-flow reference: the
Bingham film alone (no Burger law), its yield stress, viscosity and roughness fitted on 200
and 10 mm/min and judged on 100, 50 and 20, for each combination of the film's edge (where
the paste layers meet, 2.35 mm, or the wetted disc of the 27 µL bridge) and the squeeze
film's roughness (a cut-off, max(h, h_r), or an offset, h + h_r; the plastic film on the true
gap). The reference's own film is the bridge's edge with the offset.

Usage (from the repository root): PYTHONPATH=. python benchmarks/bridge_film_shape.py
"""

import math

import numpy as np
from scipy.optimize import least_squares

from pcdem_cli.laws.effects.common import film_edge
from pcdem_cli.laws.effects.film_yield import film_limit
from pcdem_cli.synth.shyshko_reference import ReferenceRecipe, make_reference

R, V, LAYERS = 5e-3, 27e-9, 2.35e-3  # sphere radius, bridge volume, 2t of the volume mapping
R_STAR = R / 2
FIT, HELD = (200.0, 10.0), (100.0, 50.0, 20.0)


def film_force(p, h, h_dot, edge, roughness):
    """The Bingham film's force (N, + apart) at surface gap h for coordinates p (log10): the
    library's plastic film and bridge edge (``film_yield.film_limit``, ``common.film_edge``),
    the squeeze film with either roughness rule."""
    mu, tau, h_r = 10.0 ** p[0], 10.0 ** p[1], 10.0 ** p[2]
    volume = V if edge == "bridge" else 0.0
    g = h + h_r if roughness == "offset" else max(h, h_r)
    end = film_edge(g, LAYERS, R_STAR, volume)
    viscous = 0.0 if g >= end else (
        6.0 * math.pi * mu * R_STAR**2 * abs(h_dot) / g * (1.0 - g / end) ** 2)
    plastic = film_limit(h, film_edge(h, LAYERS, R_STAR, volume), R_STAR, tau)
    return -math.copysign(viscous + plastic, h_dot)


def residuals(p, curve, edge, roughness):
    t = curve.time_s
    h_dot = np.where(t < 0.5 * t.max(), curve.speed_m_per_s, -curve.speed_m_per_s)
    model = np.array([film_force(p, h, d, edge, roughness)
                      for h, d in zip(curve.separation_m, h_dot, strict=True)])
    return (model - curve.force_N) / np.abs(curve.force_N).max()


def main() -> None:
    data = make_reference(ReferenceRecipe())
    print("| film's edge | roughness | τ_y (Pa) | μ (Pa·s) | h_r (µm) | held-out gap |")
    print("|---|---|---|---|---|---|")
    for edge in ("layers", "bridge"):
        for roughness in ("cut-off", "offset"):
            fit = least_squares(
                lambda p, e=edge, r=roughness: np.concatenate([
                    residuals(p, data.curves[s], e, r) for s in FIT]),
                [math.log10(4.9), math.log10(42.0), math.log10(5e-5)])
            held = np.concatenate([residuals(fit.x, data.curves[s], edge, roughness)
                                   for s in HELD])
            mu, tau, h_r = 10.0 ** fit.x
            print(f"| {edge} | {roughness} | {tau:.1f} | {mu:.2f} | {h_r * 1e6:.1f} | "
                  f"{math.sqrt(np.mean(held**2)):.4f} |", flush=True)


if __name__ == "__main__":
    main()
