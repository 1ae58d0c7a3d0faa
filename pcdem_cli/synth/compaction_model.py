"""Measured-like compaction curves from pcdem's own specimens, with chosen effects switched on.

Each "measured" specimen is a pcdem specimen of the mix (its own seed: the default seeds start
at ``FIRST_SEED``, far from the seeds a diagnosis simulates, so no packing is shared), with the
effects asked for in ``contact.effects``, processed as the test method processes a press log,
then given a multiplicative measurement noise exp(N(0, noise_fraction)) per sample. Written as
processed curves (``strain,stress_MPa``), the layout ``pcdem diagnose compaction --measured``
and ``pcdem report --measured`` read.
"""

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..config.mix import MixConfig
from ..config.overrides import with_effects
from ..errors import UserError
from ..measure.press_curve import StressStrain
from ..protocols.specimen.curves import specimen_curves
from ..units import MPA

FIRST_SEED = 1001


@dataclass(frozen=True)
class CompactionRecipe:
    effects: dict = field(default_factory=dict)  # effect name -> its Params fields
    specimens: int = 4
    first_seed: int = FIRST_SEED
    noise_fraction: float = 0.0
    noise_seed: int = 0

    @property
    def seeds(self) -> list[int]:
        return list(range(self.first_seed, self.first_seed + self.specimens))

    def describe(self) -> dict:
        return {"model": "pcdem specimens + effects", "effects": self.effects,
                "seeds": self.seeds, "noise_fraction": self.noise_fraction,
                "noise_seed": self.noise_seed}


def make_compaction_data(cfg: MixConfig, recipe: CompactionRecipe,
                         workers: int | None = None) -> list[StressStrain]:
    hidden = with_effects(cfg, recipe.effects)
    curves = specimen_curves([(hidden, s) for s in recipe.seeds], workers)
    failed = [c for c in curves if isinstance(c, str)]
    if failed:
        raise UserError(f"{cfg.name}: a specimen with the effects "
                        f"{', '.join(recipe.effects)} does not run: {failed[0]}")
    rng = np.random.default_rng(recipe.noise_seed)
    out = []
    for c in curves:
        noise = np.exp(rng.normal(0.0, recipe.noise_fraction, c.stress_Pa.size))
        out.append(StressStrain(c.strain, c.stress_Pa * noise, c.stop_reason))
    return out


def write_processed(curve: StressStrain, path: Path) -> None:
    lines = ["strain,stress_MPa"] + [f"{e:.6g},{s / MPA:.6g}"
                                     for e, s in zip(curve.strain, curve.stress_Pa,
                                                     strict=True)]
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
