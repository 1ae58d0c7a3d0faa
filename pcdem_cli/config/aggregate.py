"""The aggregate of a mix: material, content and grading (paper §2.1, Table 1, Fig. 1d)."""

from pydantic import Field, field_validator, model_validator

from ..schema import NonNegative, Percent, Positive, PositiveInt, StrictModel
from ..units import MM, PERCENT


class MonoSize(StrictModel):
    """A nominally single-sized aggregate, e.g. the 18 ± 0.5 mm glass spheres of Phase I."""

    diameter_mm: Positive = Field(description="nominal diameter")
    tolerance_mm: NonNegative = Field(0.0, description="half-width of the size band, d ± tolerance")

    @model_validator(mode="after")
    def _band_positive(self):
        if self.tolerance_mm >= self.diameter_mm:
            raise ValueError(
                f"tolerance_mm {self.tolerance_mm} must be smaller than "
                f"diameter_mm {self.diameter_mm}"
            )
        return self


class SievePoint(StrictModel):
    """One point of a sieve analysis: opening and cumulative percent passing by mass."""

    sieve_mm: Positive
    passing_percent: Percent


class Grading(StrictModel):
    """Either a mono-size band or a grading curve (cumulative % passing by mass)."""

    mono_size: MonoSize | None = None
    curve: list[SievePoint] | None = Field(
        None,
        description="sieve points, openings increasing, % passing non-decreasing from 0 to 100",
    )

    @field_validator("curve", mode="before")
    @classmethod
    def _pairs_to_points(cls, value):
        # Accept the compact YAML form [[sieve_mm, passing_percent], ...] as well as mappings.
        if isinstance(value, list):
            return [
                {"sieve_mm": p[0], "passing_percent": p[1]}
                if isinstance(p, list | tuple) and len(p) == 2
                else p
                for p in value
            ]
        return value

    @field_validator("curve")
    @classmethod
    def _curve_shape(cls, curve):
        if curve is None:
            return curve
        if len(curve) < 2:
            raise ValueError("a grading curve needs at least two sieve points")
        for k in range(1, len(curve)):
            if curve[k].sieve_mm <= curve[k - 1].sieve_mm:
                raise ValueError(
                    f"sieve openings must increase: point {k} has sieve_mm {curve[k].sieve_mm} "
                    f"after {curve[k - 1].sieve_mm}"
                )
            if curve[k].passing_percent < curve[k - 1].passing_percent:
                raise ValueError(
                    f"percent passing must not decrease: point {k} has {curve[k].passing_percent} "
                    f"after {curve[k - 1].passing_percent}"
                )
        if curve[0].passing_percent != 0.0 or curve[-1].passing_percent != 100.0:
            raise ValueError(
                "the curve must start at 0 % passing (the smallest size present) and end at 100 % "
                f"(the largest); got {curve[0].passing_percent} and {curve[-1].passing_percent}"
            )
        return curve

    @model_validator(mode="after")
    def _exactly_one(self):
        if (self.mono_size is None) == (self.curve is None):
            raise ValueError("give exactly one of 'mono_size' or 'curve'")
        return self

    def sieves_m(self) -> list[float]:
        """Sieve openings (m) of the curve; a mono-size band becomes [d - tol, d + tol] (P
        linear in ln d across it) and an exact mono-size the single point [d]."""
        if self.curve is not None:
            return [p.sieve_mm * MM for p in self.curve]
        d, tol = self.mono_size.diameter_mm, self.mono_size.tolerance_mm
        return [d * MM] if tol == 0.0 else [(d - tol) * MM, (d + tol) * MM]

    def passing_fractions(self) -> list[float]:
        """Cumulative fraction passing (0-1) at each sieve of ``sieves_m``."""
        if self.curve is not None:
            return [p.passing_percent * PERCENT for p in self.curve]
        return [1.0] if self.mono_size.tolerance_mm == 0.0 else [0.0, 1.0]

    @property
    def is_mono_size(self) -> bool:
        return self.mono_size is not None


class AggregateConfig(StrictModel):
    name: str = Field(
        description="what the aggregate is, e.g. 'glass spheres', 'crushed limestone'"
    )
    density_kg_per_m3: float = Field(
        gt=500.0, lt=6000.0, description="particle density: 2570 glass, 2640 limestone (§2.1)"
    )
    water_absorption_percent: Percent = Field(
        0.0, description="by mass (0.83 % for the limestone, §2.1); recorded, not used by Eq. 1"
    )
    content_kg_per_m3: Positive = Field(
        1400.0, description="aggregate per m³ of concrete (Table 1)"
    )
    grading: Grading
    n_classes: PositiveInt = Field(
        1, le=50, description="number of discrete size classes used to represent the grading"
    )

    @property
    def density(self) -> float:
        return self.density_kg_per_m3

    @model_validator(mode="after")
    def _mono_size_one_class(self):
        if (
            self.grading.is_mono_size
            and self.grading.mono_size.tolerance_mm == 0.0
            and self.n_classes > 1
        ):
            raise ValueError("a mono-size grading with tolerance_mm 0 can only have n_classes 1")
        return self
