"""Building blocks of every schema (config sections, law and effect parameters): the strict base
model and constrained field types. Below the config and the laws, so both can use them."""

from typing import Annotated

from pydantic import BaseModel, ConfigDict, Field


class StrictModel(BaseModel):
    """Frozen, rejects unknown keys (typos must not pass), validates its defaults."""

    model_config = ConfigDict(extra="forbid", frozen=True, validate_default=True)


Positive = Annotated[float, Field(gt=0.0)]
NonNegative = Annotated[float, Field(ge=0.0)]
UnitInterval = Annotated[float, Field(ge=0.0, le=1.0)]
Percent = Annotated[float, Field(ge=0.0, le=100.0)]
PositiveInt = Annotated[int, Field(gt=0)]
