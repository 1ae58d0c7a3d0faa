"""Test geometry (paper §2.3-2.4, Fig. 2, Fig. 13): mould, filling funnel, compaction plate."""

from pydantic import Field, model_validator

from ..schema import Positive, StrictModel
from ..units import MM


class Mould(StrictModel):
    diameter_mm: Positive = Field(100.0, description="inner diameter (§2.3)")
    height_mm: Positive = Field(
        200.0, description="height, also the struck-off specimen height (§2.3)"
    )

    @property
    def radius_m(self) -> float:
        return 0.5 * self.diameter_mm * MM

    @property
    def height_m(self) -> float:
        return self.height_mm * MM


class Funnel(StrictModel):
    """Cone frustum on top of the mould used while filling (Fig. 13b; its size is not given).

    Assumed: from the mould diameter at the mould top to ``top_diameter_mm`` over ``height_mm``.
    """

    height_mm: Positive = Field(100.0, description="height of the frustum (assumed)")
    top_diameter_mm: Positive = Field(150.0, description="opening at its top (assumed)")

    @property
    def height_m(self) -> float:
        return self.height_mm * MM

    @property
    def top_radius_m(self) -> float:
        return 0.5 * self.top_diameter_mm * MM


class Plate(StrictModel):
    diameter_mm: Positive = Field(95.0, description="compaction cylinder diameter (§2.4, Fig. 2c)")

    @property
    def radius_m(self) -> float:
        return 0.5 * self.diameter_mm * MM


class GeometryConfig(StrictModel):
    mould: Mould = Mould()
    funnel: Funnel = Funnel()
    plate: Plate = Plate()

    @model_validator(mode="after")
    def _fits(self):
        if self.plate.diameter_mm >= self.mould.diameter_mm:
            raise ValueError(
                f"plate.diameter_mm {self.plate.diameter_mm} must be smaller than "
                f"mould.diameter_mm {self.mould.diameter_mm} (the plate moves inside the mould)"
            )
        if self.funnel.top_diameter_mm < self.mould.diameter_mm:
            raise ValueError(
                f"funnel.top_diameter_mm {self.funnel.top_diameter_mm} must be at least "
                f"mould.diameter_mm {self.mould.diameter_mm} (the funnel widens upwards)"
            )
        return self
