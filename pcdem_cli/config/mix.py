"""The top-level config of a mix: everything one `pcdem` run needs."""

from pydantic import Field, model_validator

from ..schema import StrictModel
from ..units import MM_PER_M
from .aggregate import AggregateConfig
from .contact import ContactConfig
from .geometry import GeometryConfig
from .numerics import NumericsConfig
from .paste import PasteConfig
from .protocol import ProtocolConfig


class MixConfig(StrictModel):
    name: str = Field(description="short mix name, e.g. 'G0.15' (Table 1)")
    description: str = ""
    aggregate: AggregateConfig
    paste: PasteConfig
    contact: ContactConfig = ContactConfig()
    geometry: GeometryConfig = GeometryConfig()
    protocol: ProtocolConfig = ProtocolConfig()
    numerics: NumericsConfig = NumericsConfig()

    @model_validator(mode="after")
    def _fits_geometry(self):
        fill = self.protocol.deposition.fill_height_above_mould_mm
        if fill > self.geometry.funnel.height_mm:
            raise ValueError(
                f"protocol.deposition.fill_height_above_mould_mm {fill} exceeds "
                f"geometry.funnel.height_mm {self.geometry.funnel.height_mm}: "
                "the pour would overflow"
            )
        largest_mm = max(self.aggregate.grading.sieves_m()) * MM_PER_M
        if largest_mm >= self.geometry.mould.diameter_mm:
            raise ValueError(
                f"the largest aggregate ({largest_mm:g} mm) does not fit the mould "
                f"(geometry.mould.diameter_mm {self.geometry.mould.diameter_mm})"
            )
        return self
