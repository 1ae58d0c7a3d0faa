"""Points of a sweep → full mix configs, each validated and named by the hash of its config.

Everything is checked before anything runs: an unknown axis path is reported once; a value
that makes point 37 invalid is reported as point 37 before point 1 starts.
"""

import copy
import itertools
import json
import warnings
from dataclasses import dataclass
from pathlib import Path

from pydantic import ValidationError

from ..config.loader import allowed_keys, describe_error, load_config, merge, short_repr
from ..config.mix import MixConfig
from ..errors import ConfigError
from ..provenance import config_hash
from .spec import BASE_AXIS, SweepSpec

MAX_LINES = 20  # problems listed before "... and N more"


@dataclass(frozen=True)
class Variant:
    index: int  # point number, from 1
    point: dict  # axis path -> value, as written in the sweep file
    config: MixConfig
    sha256: str

    @property
    def name(self) -> str:
        """The variant's folder name."""
        return self.sha256[:12]

    def seeds(self, n: int) -> list[int]:
        first = self.config.numerics.seed
        return list(range(first, first + n))


def expand_points(spec: SweepSpec) -> list[dict]:
    """Axis path -> value for every point, in order."""
    paths = list(spec.axes)
    if spec.mode == "grid":
        combos = itertools.product(*(spec.axes[p].listed() for p in paths))
    elif spec.mode == "zip":
        combos = zip(*(spec.axes[p].listed() for p in paths), strict=True)
    else:
        combos = (_from_unit(spec, paths, u) for u in _unit_points(spec, len(paths)))
    return [dict(zip(paths, combo, strict=True)) for combo in combos]


def _unit_points(spec: SweepSpec, d: int):
    # imported here: scipy.stats takes ~1 s to import, which every `pcdem` command would pay
    from scipy.stats import qmc

    if spec.mode == "lhs":
        return qmc.LatinHypercube(d=d, seed=spec.sample_seed).random(spec.samples)
    with warnings.catch_warnings():  # Sobol balance needs 2^m points; any count is allowed
        warnings.simplefilter("ignore", UserWarning)
        return qmc.Sobol(d=d, scramble=True, seed=spec.sample_seed).random(spec.samples)


def _from_unit(spec: SweepSpec, paths: list[str], u) -> tuple:
    out = []
    for path, x in zip(paths, u, strict=True):
        axis = spec.axes[path]
        if axis.sample is not None:
            out.append(axis.sample.value(float(x)))
        else:  # a list of values is a category: equal shares of the unit interval
            out.append(axis.values[min(int(x * len(axis.values)), len(axis.values) - 1)])
    return tuple(out)


def build_variants(spec: SweepSpec, spec_path: Path) -> list[Variant]:
    """Every point as a validated config; raises ConfigError listing every problem."""
    bases = _base_configs(spec, spec_path)
    problems = [f"{spec_path}: axes: {path}: {msg}" for path in spec.axes if path != BASE_AXIS
                for msg in {_path_problem(b, path) for b in bases.values()} if msg]
    if problems:
        raise ConfigError(problems)
    variants, seen = [], {}
    for index, point in enumerate(expand_points(spec), start=1):
        data = copy.deepcopy(bases[point.get(BASE_AXIS, spec.base)])
        for path, value in point.items():
            if path != BASE_AXIS:
                _set(data, path.split("."), value)
        try:
            cfg = MixConfig.model_validate(data)
        except ValidationError as err:
            problems += [f"{spec_path}: point {index} ({describe_point(point)}): "
                         f"{describe_error(e, MixConfig)}" for e in err.errors()]
            continue
        digest = config_hash(cfg)
        if digest in seen:
            problems.append(f"{spec_path}: point {index} ({describe_point(point)}) gives the "
                            f"same config as point {seen[digest]}: remove one")
        seen.setdefault(digest, index)
        variants.append(Variant(index, point, cfg, digest))
    if problems:
        extra = len(problems) - MAX_LINES
        raise ConfigError(problems[:MAX_LINES] + ([f"... and {extra} more"] if extra > 0 else []))
    return variants


def _base_configs(spec: SweepSpec, spec_path: Path) -> dict[str, dict]:
    """Mix file as written -> its resolved config (plain data)."""
    names = spec.axes[BASE_AXIS].values if BASE_AXIS in spec.axes else [spec.base]
    out = {}
    for name in names:
        path = spec_path.parent / name
        if not path.is_file():
            where = "axes: base" if BASE_AXIS in spec.axes else "base"
            raise ConfigError(f"{spec_path}: {where}: '{name}' not found (looked for {path})")
        out[name] = load_config(path).model_dump(mode="json")
    return out


def _path_problem(data: dict, path: str) -> str | None:
    """Why ``path`` does not name a field of the config (None if it does)."""
    parts = path.split(".")
    node: object = data
    for depth, part in enumerate(parts):
        allowed = allowed_keys(MixConfig, tuple(parts[:depth]))
        where = ".".join(parts[:depth]) or "the top level"
        if allowed and part not in allowed:
            return f"unknown config path; allowed at {where}: {', '.join(allowed)}"
        if not isinstance(node, dict):
            return f"{where} is a value, not a section"
        if not allowed:  # a free mapping (e.g. contact.effects): validation checks the rest
            return None
        node = node.get(part)
    return None


def _set(data: dict, parts: list[str], value) -> None:
    for part in parts[:-1]:
        child = data.get(part)
        data[part] = child = child if isinstance(child, dict) else {}
        data = child
    old = data.get(parts[-1])
    merges = isinstance(value, dict) and isinstance(old, dict)
    data[parts[-1]] = merge(old, value) if merges else copy.deepcopy(value)


def describe_point(point: dict) -> str:
    return ", ".join(f"{path} = {value:.6g}" if isinstance(value, float)
                     else f"{path} = {short_repr(value, 40)}" for path, value in point.items())


def point_label(value):
    """An axis value as a table cell: numbers and strings as they are, the rest as JSON."""
    if isinstance(value, str | int | float | bool):
        return value
    return json.dumps(value, sort_keys=True)
