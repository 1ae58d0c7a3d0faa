"""The six mixes of the paper (Table 1) as ``pcdem paper`` runs them: the shipped configs, one
folder each, the paper's specimen count (``--quick``: one)."""

from dataclasses import dataclass
from pathlib import Path

from ..config import load_config
from ..config.mix import MixConfig
from ..errors import UserError
from ..provenance import config_hash


@dataclass(frozen=True)
class Mix:
    key: str  # the config's file name without .yaml, and the folder's name
    family: str  # glass | limestone


MIXES = (Mix("G015", "glass"), Mix("G017", "glass"), Mix("G020", "glass"),
         Mix("G022", "glass"), Mix("Ca029", "limestone"), Mix("Cb029", "limestone"))
GLASS = tuple(m.key for m in MIXES if m.family == "glass")
LIMESTONE = tuple(m.key for m in MIXES if m.family == "limestone")


@dataclass(frozen=True)
class MixRun:
    mix: Mix
    path: Path  # the config file
    config: MixConfig
    sha256: str
    seeds: tuple[int, ...]


def load_mixes(configs: Path, quick: bool) -> list[MixRun]:
    """Every mix's config, validated (a missing file or a bad field: UserError), with the
    seeds to run: the config's ``protocol.specimens`` (the shipped configs hold the paper's 5
    glass and 3 limestone), or one with ``quick``."""
    runs = []
    for mix in MIXES:
        path = configs / f"{mix.key}.yaml"
        if not path.is_file():
            raise UserError(f"{path}: not found; pcdem paper reads the six mixes "
                            f"({', '.join(m.key for m in MIXES)}) from --configs (default: "
                            "configs/ of the repository, run from its root)")
        cfg = load_config(path)
        count = 1 if quick else cfg.protocol.specimens
        seeds = tuple(range(cfg.numerics.seed, cfg.numerics.seed + count))
        runs.append(MixRun(mix, path, cfg, config_hash(cfg), seeds))
    return runs
