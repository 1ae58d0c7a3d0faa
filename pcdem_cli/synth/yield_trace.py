"""The paste yield's base coefficient Y, traced to the two-sphere test as Table 2 is.

Carbopol's yield stress τ_y = 42 Pa (paper §5) acting in the test's bridge (two 10 mm spheres,
27 µL; the mapping of ``calibrate/two_sphere_setup.py``, u = 2t − s, with its layers sized
so that V_u at core contact holds the bridge, ``layers = "volume"``: a volume law traced to
the bridge needs the bridge's volume) gives the Bingham bridge's
rate-independent plastic force F_p(s) = 2π τ_y R [a − √(hR)·atan(a/√(hR))] (``squeeze_flow``,
h = s + the reference's 50 µm roughness). pcdem's normal yield is Y·V_u(u) (the
``paste_yield`` effect); the least-squares Y = Σ F_p·V_u / Σ V_u² over the separations where the
modelled layers overlap (0 ≤ s ≤ 2t) is the value configs/base/paper.yaml ships, before K.
"""

import numpy as np

from ..calibrate.two_sphere_setup import TwoSphereSetup
from ..laws.geometry import paste_overlap_volume
from .squeeze_flow import plastic_force

CARBOPOL_YIELD_STRESS_PA = 42.0  # paper §5
ROUGHNESS_M = 50.0e-6  # the reference data's cut-off (data/shyshko_reference/README.md)


def traced_yield_base(yield_stress_pa: float = CARBOPOL_YIELD_STRESS_PA,
                      roughness_m: float = ROUGHNESS_M, samples: int = 400,
                      setup: TwoSphereSetup = TwoSphereSetup(layers="volume")):
    """(Y in N/m³, separations m, plastic force N, V_u m³) of the least-squares trace."""
    r, t, volume = setup.core_radius_m, setup.paste_thickness_m, setup.bridge_volume_m3
    s = np.linspace(0.0, 2.0 * t, samples)
    force = np.array([plastic_force(x + roughness_m, r, volume, yield_stress_pa) for x in s])
    v_u = np.array([paste_overlap_volume(2.0 * t - x, r, t, r, t, False) for x in s])
    return float((force * v_u).sum() / (v_u * v_u).sum()), s, force, v_u
