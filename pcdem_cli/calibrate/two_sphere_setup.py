"""Mapping the two-sphere experiment (paper §5) onto one bi-phasic contact.

Each sphere is an aggregate core (radius 5 mm for Shyshko's 10 mm spheres) with a paste layer
of thickness t; the contact between the two layers is the liquid bridge. With the measured
separation s between the sphere surfaces, the outer-layer overlap is

    u = 2t − s          (cores touching at s = 0).

Where the layers end (``layers``; the paper does not say):

* ``"volume"`` (the default): t such that the paste overlapped at core contact, V_u(u = 2t),
  equals the bridge's volume (the contact bridge of §4.2 *is* the liquid bridge; t = 1.173 mm
  for 27 µL on 5 mm cores). The layers then part at s = 2t = 2.35 mm, inside the bridge's
  static rupture distance (Lian, Thornton & Adams 1993: V^(1/3) = 3 mm for a wetting liquid),
  so every force of the model ends before the bridge's does, and the film effects end where
  the layers meet.
* ``"rupture"``: the layers part where the bridge ruptures, 2t = V^(1/3) (t = 1.5 mm), so the
  contact lives as long as the bridge; and the film effects and the meniscus are that bridge
  (``held_fields``: their ``bridge_volume_m3`` is V, so a film ends at the bridge's wetted
  disc, ``laws.effects.common.film_edge``). The Burger law's V_u at core contact is then the
  layers' geometry, not the bridge's volume. On the squeeze-flow reference the films it names
  recover the Carbopol's yield stress and viscosity and a meniscus beside them; why it is not
  the default (the matrix of effects hidden in pcdem's own law): docs/diagnose.md.

The test starts with the spheres in contact and the bridge in place. The model has no such
state out of nothing, so a preparation stage first brings the layers from touching (u = 0) to
core contact (u = 2t) at the test speed; it sets the compressive history (F_c,max of Eq. 15)
that the tensile stage needs, and is not compared with the measurement. The measured
separation history then drives the contact sample by sample.
"""

from dataclasses import dataclass
from typing import Literal

import numpy as np
from scipy.optimize import brentq

from ..errors import UserError
from ..io.two_sphere_csv import TwoSphereCurve
from ..laws.effects.common import BRIDGE_FIELD
from ..laws.effects.registry import get_effect
from ..laws.geometry import paste_overlap_volume

PREPARATION_SAMPLES = 40
#: where the layers end (module docstring), the default first
LAYERS = ("volume", "rupture")


def two_sphere_layers(value: str) -> str:
    """``value`` if it is one of ``LAYERS``, else a user error naming them (``--layers``)."""
    if value not in LAYERS:
        raise UserError(f"--layers {value!r}: allowed {', '.join(LAYERS)}")
    return value


@dataclass(frozen=True)
class TwoSphereSetup:
    core_radius_m: float = 5.0e-3  # Shyshko's 10 mm spheres
    bridge_volume_m3: float = 27.0e-9  # the reference data's bridge (27 µL)
    layers: Literal["volume", "rupture"] = "volume"  # where the layers end (module docstring)

    @property
    def paste_thickness_m(self) -> float:
        """t such that V_u at core contact (u = 2t) holds the bridge volume, or ("rupture")
        such that the layers part at the bridge's rupture distance."""
        r = self.core_radius_m
        if self.layers == "rupture":
            return 0.5 * self.bridge_volume_m3 ** (1.0 / 3.0)

        def excess(t: float) -> float:
            return paste_overlap_volume(2.0 * t, r, t, r, t, False) - self.bridge_volume_m3

        return brentq(excess, 1e-9 * r, r, xtol=1e-15, rtol=1e-12)

    @property
    def held_fields(self) -> dict:
        """The effects' fields this setup fixes: the bridge volume of the films and the
        meniscus with ``layers = "rupture"``, none by default."""
        return {BRIDGE_FIELD: self.bridge_volume_m3} if self.layers == "rupture" else {}

    def held_for(self, effect: str) -> dict:
        """The fields of ``held_fields`` that ``effect``'s Params has."""
        own = get_effect(effect).Params.model_fields
        return {k: v for k, v in self.held_fields.items() if k in own}

    def with_held(self, effects: dict) -> dict:
        """``{effect: fields}`` with the held fields each effect has added (a field given keeps
        its value): pcdem's own law with effects on, on this setup (``synth``)."""
        return {name: {**self.held_for(name), **(fields or {})} for name, fields in
                effects.items()}

    def describe(self) -> dict:
        return {
            "core_radius_m": self.core_radius_m,
            "bridge_volume_m3": self.bridge_volume_m3,
            "layers": self.layers,
            "paste_thickness_m": self.paste_thickness_m,
            "overlap": "u = 2 t - separation",
            "preparation": "u from 0 to 2 t at the test speed, not compared",
        }


def imposed_history(setup: TwoSphereSetup, curve: TwoSphereCurve):
    """Time (s) and overlap (m) to impose, and the index of the first measured sample.

    The preparation ends at core contact (u = 2t) at the moment the measured separation
    extrapolates to zero, so the first measured sample follows it without a jump.
    """
    t = setup.paste_thickness_m
    v = curve.speed_m_per_s
    contact_time = curve.time_s[0] - curve.separation_m[0] / v
    duration = 2.0 * t / v
    steps = np.arange(PREPARATION_SAMPLES + 1) / PREPARATION_SAMPLES
    prep_time = contact_time - duration * (1.0 - steps)
    prep_overlap = 2.0 * t * steps
    if curve.time_s[0] <= contact_time:  # the record starts exactly at contact
        prep_time, prep_overlap = prep_time[:-1], prep_overlap[:-1]
    time = np.concatenate([prep_time, curve.time_s])
    overlap = np.concatenate([prep_overlap, 2.0 * t - curve.separation_m])
    return time, overlap, prep_time.size
