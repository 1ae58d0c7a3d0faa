"""The sweep file (YAML, validated like a mix config: one line per problem, file and line).

    name: K for G0.22
    base: ../G022.yaml            # a mix config, relative to this file
    axes:                         # dotted config path -> values, a range or a sampling spec
      contact.scaling_K: {range: {start: 3.0e4, stop: 3.0e5, num: 3, scale: log}}
      contact.tangential.layer_friction: [0.4, 0.6]
    mode: grid                    # grid (Cartesian product) | zip | lhs | sobol
    seeds: 2                      # specimens per point (numerics.seed, +1, ...)
    metrics: [final_porosity, stress_at_strain.0.10]

The axis ``base`` runs over whole mix files instead (e.g. the glass mixes, or grading Ca vs Cb).
A mapping value at a section (e.g. ``numerics.time_step: [{policy: auto}, ...]``) merges into
it, as ``extends:`` does. ``lhs`` and ``sobol`` draw ``samples`` points with ``sample_seed``:
``sample`` axes between ``low`` and ``high`` (linear or log), ``values`` axes as categories.
"""

import math
from typing import Any, Literal

import numpy as np
from pydantic import Field, field_validator, model_validator

from ..schema import PositiveInt, StrictModel
from .metrics import DEFAULT_METRICS, METRICS

BASE_AXIS = "base"  # the axis over whole mix files
Scale = Literal["linear", "log"]


class Range(StrictModel):
    start: float
    stop: float
    num: PositiveInt = Field(description="number of values, start and stop included")
    scale: Scale = "linear"

    @model_validator(mode="after")
    def _log_positive(self):
        if self.scale == "log" and (self.start <= 0.0 or self.stop <= 0.0):
            raise ValueError(f"a log range needs start and stop > 0, got {self.start}, "
                             f"{self.stop}")
        return self

    def values(self) -> list[float]:
        space = np.geomspace if self.scale == "log" else np.linspace
        return [float(v) for v in space(self.start, self.stop, self.num)]


class Sample(StrictModel):
    low: float
    high: float
    scale: Scale = "linear"
    integer: bool = Field(False, description="round to whole numbers (counts)")

    @model_validator(mode="after")
    def _ordered(self):
        if not self.high > self.low:
            raise ValueError(f"high ({self.high}) must exceed low ({self.low})")
        if self.scale == "log" and self.low <= 0.0:
            raise ValueError(f"a log sample needs low > 0, got {self.low}")
        return self

    def value(self, u: float) -> float | int:
        """The value at the unit-interval coordinate ``u``."""
        if self.scale == "log":
            v = math.exp(math.log(self.low) + u * (math.log(self.high) - math.log(self.low)))
        else:
            v = self.low + u * (self.high - self.low)
        return int(round(v)) if self.integer else float(v)


class Axis(StrictModel):
    """Exactly one of: a list of values, a range, a sampling spec (a bare list = values)."""

    values: list[Any] | None = Field(None, min_length=1)
    range: Range | None = None
    sample: Sample | None = None

    @model_validator(mode="before")
    @classmethod
    def _bare_list(cls, data):
        return {"values": data} if isinstance(data, list) else data

    @model_validator(mode="after")
    def _one_kind(self):
        given = [k for k in ("values", "range", "sample") if getattr(self, k) is not None]
        if len(given) != 1:
            raise ValueError("give exactly one of values (a list), range or sample, got "
                             f"{', '.join(given) or 'none'}")
        return self

    @property
    def kind(self) -> str:
        return "values" if self.values is not None else "range" if self.range else "sample"

    def listed(self) -> list:
        """The values of a values or range axis."""
        return list(self.values) if self.values is not None else self.range.values()


class SweepSpec(StrictModel):
    name: str = ""
    description: str = ""
    base: str | None = Field(None, description="mix config file, relative to the sweep file")
    axes: dict[str, Axis] = Field(description="config path -> axis")
    mode: Literal["grid", "zip", "lhs", "sobol"] = "grid"
    samples: PositiveInt | None = Field(None, description="points drawn by lhs / sobol")
    sample_seed: int = 0
    seeds: PositiveInt = Field(1, description="specimens per point")
    metrics: list[str] = Field(list(DEFAULT_METRICS), min_length=1)

    @field_validator("axes")
    @classmethod
    def _some_axis(cls, axes):
        if not axes:
            raise ValueError("no axis: give at least one config path with its values")
        return axes

    @field_validator("metrics")
    @classmethod
    def _known_metrics(cls, names):
        unknown = [n for n in names if n not in METRICS]
        if unknown:
            raise ValueError(f"unknown metric {', '.join(unknown)}; allowed: "
                             f"{', '.join(METRICS)}")
        return names

    @model_validator(mode="after")
    def _consistent(self):
        if self.base is None and BASE_AXIS not in self.axes:
            raise ValueError("give base (a mix config file) or an axis 'base' over mix files")
        base_axis = self.axes.get(BASE_AXIS)
        if base_axis is not None and (base_axis.kind != "values" or not all(
                isinstance(v, str) for v in base_axis.values)):
            raise ValueError("axis 'base' takes a list of mix config files")
        kinds = {path: axis.kind for path, axis in self.axes.items()}
        if self.mode in ("grid", "zip"):
            sampled = [p for p, k in kinds.items() if k == "sample"]
            if sampled:
                raise ValueError(f"mode {self.mode} needs values or a range on every axis; "
                                 f"{', '.join(sampled)} has a sample spec (use mode lhs/sobol)")
            if self.samples is not None:
                raise ValueError(f"samples is for mode lhs/sobol, not {self.mode}")
        else:
            ranged = [p for p, k in kinds.items() if k == "range"]
            if ranged:
                raise ValueError(f"mode {self.mode} draws values: give {', '.join(ranged)} a "
                                 "sample spec (low, high, scale) or a list of values")
            if self.samples is None:
                raise ValueError(f"mode {self.mode} needs samples (the number of points)")
        if self.mode == "zip":
            lengths = {p: len(a.listed()) for p, a in self.axes.items()}
            if len(set(lengths.values())) > 1:
                raise ValueError("mode zip needs axes of equal length, got "
                                 + ", ".join(f"{p}: {n}" for p, n in lengths.items()))
        return self
