"""The cement paste of a mix (paper §2.2, Table 1): composition only.

The paste's constitutive parameters live in the contact section (``config/contact.py``).
"""

from pydantic import Field

from ..schema import NonNegative, Percent, StrictModel


class PasteConfig(StrictModel):
    cement_kg_per_m3: float = Field(
        gt=0.0,
        le=1500.0,
        description="cement per m³ of concrete (Table 1: 215-305 glass, 400 limestone)",
    )
    water_cement_ratio: float = Field(
        ge=0.15, le=1.0, description="w/c by mass (Table 1: 0.27 glass, 0.29 limestone)"
    )
    cement_density_kg_per_m3: float = Field(
        3000.0,
        gt=1500.0,
        lt=4000.0,
        description="CEM II/A-L 42.5R; 3000 reproduces α_eq = 0.1372 of Table 3 (limestone)",
    )
    water_density_kg_per_m3: float = Field(1000.0, gt=900.0, lt=1100.0)
    retarder_percent_of_cement: Percent = Field(
        1.0,
        description="set retarder, % of cement mass (§2.2); recorded, not in the mass balance",
    )
    alpha_eq_override: NonNegative | None = Field(
        None, description="use this α_eq (Eq. 1) instead of the one computed from the mass balance"
    )
