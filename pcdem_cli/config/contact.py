"""Contact-law parameters (paper §4.3, Tables 2 and 3).

Base coefficients are per unit of overlapped paste volume V_u (Eqs. 11-14): the contact's
coefficient is V_u · K · base. K (Table 3) scales the four Burger base coefficients of Table 2
from the Carbopol of the calibration to the stiffer paste of the mixes (§6.2); it does not
scale the dimensionless α, β, ψ.
"""

from typing import Any, Literal

from pydantic import Field, ValidationError, field_validator

from .types import NonNegative, Positive, StrictModel, UnitInterval


class BurgerParams(StrictModel):
    """Normal law in the paste layer (§4.3.1); defaults are the calibration of Table 2."""

    alpha: UnitInterval = Field(
        0.0,
        description="recovered fraction of u_max on unloading, u_C = (1-α)·u_max (Table 2)",
    )
    elastic_recovery: bool = Field(
        True,
        description="unloading recovers at least the Maxwell spring's elastic part F_B/k_m "
        "(regularises α = 0's vertical drop; false: the printed line exactly)",
    )
    beta: Positive = Field(
        1.333, description="Striction length factor: u_β = (0.8-β)/0.8 · u_b (Eq. 16, Table 2)"
    )
    psi: NonNegative = Field(
        0.775, description="Tensile strength factor: F_t,max = -ψ·F_c,max (Eq. 15, Table 2)"
    )
    kelvin_stiffness_base_N_per_m4: Positive = Field(5.23e6, description="B_k,kn (Eq. 11, Table 2)")
    kelvin_viscosity_base_N_s_per_m4: Positive = Field(
        1.43e6, description="B_η,kn (Eq. 12, Table 2)"
    )
    maxwell_stiffness_base_N_per_m4: Positive = Field(
        7.60e7, description="B_k,mn (Eq. 13, Table 2)"
    )
    maxwell_viscosity_base_N_s_per_m4: Positive = Field(
        6.18e7, description="B_η,mn (Eq. 14, Table 2)"
    )


class KelvinVoigtParams(StrictModel):
    """Baseline the paper argues against (§4.3.1): spring ∥ dashpot, both V_u · K · base.

    Defaults: the Kelvin unit of Table 2 alone, so the two laws share their delayed response.
    """

    stiffness_base_N_per_m4: Positive = Field(
        5.23e6, description="spring base coefficient (Table 2, B_k,kn)"
    )
    viscosity_base_N_s_per_m4: Positive = Field(
        1.43e6, description="dashpot base coefficient (Table 2, B_η,kn)"
    )


class HookeParams(StrictModel):
    """Linear spring-dashpot + Coulomb law of the shared pour benchmark (no paste, no K scaling)."""

    stiffness_N_per_m: Positive = Field(1.0e4, description="normal spring k_n")
    restitution: float = Field(
        0.5, gt=0.0, le=1.0, description="normal restitution e of the dashpot"
    )
    friction: NonNegative = Field(0.5, description="Coulomb friction coefficient μ")
    tangential_stiffness_ratio: Positive = Field(2.0 / 7.0, description="k_t / k_n")


class TangentialParams(StrictModel):
    """Tangential law (§4.3.2): spring k_t in series with a Bingham element, capped by Coulomb."""

    poisson_ratio: float = Field(
        0.25,
        ge=0.0,
        lt=0.5,
        description="ν of Eqs. 19-20; not stated in the paper (assumed, typical of cement paste)",
    )
    layer_friction: NonNegative = Field(0.6, description="α_fric,e, paste layer (Table 3)")
    core_friction: NonNegative = Field(
        0.25, description="α_fric,i, between cores (Table 3; 0.75 for limestone, §6.3)"
    )
    yield_base_N_per_m3: Positive = Field(
        1.0e6,
        description="F_y,tan per unit overlapped volume (Table 3 'Yield', read as a base coef.)",
    )


class CoreParams(StrictModel):
    """Direct contact of the aggregate cores (Eq. 17)."""

    stiffness_N_per_m: Positive = Field(5.5e10, description="k_n,inner (Table 3)")


class ContactConfig(StrictModel):
    """Which contact law acts, and the values of all of them (only the chosen one is used)."""

    law: Literal["burger", "kelvin_voigt", "hooke"] = Field(
        "burger", description="normal law: the paper's Burger law or a baseline"
    )
    scaling_K: Positive = Field(
        1000.0, description="K, multiplies the base coefficients (Table 3, §6.2)"
    )
    burger: BurgerParams = BurgerParams()
    kelvin_voigt: KelvinVoigtParams = KelvinVoigtParams()
    hooke: HookeParams = HookeParams()
    tangential: TangentialParams = TangentialParams()
    core: CoreParams = CoreParams()
    effects: dict[str, Any] = Field(
        default_factory=dict,
        description="optional extra physics by name (pcdem_cli/laws/effects), each with its "
        "parameters; an effect not listed is off",
    )

    @field_validator("effects")
    @classmethod
    def _validate_effects(cls, value: dict[str, Any]) -> dict[str, Any]:
        if not value:  # the default: no registry needed (an effect module may be importing us)
            return value
        # Imported here: the effect registry lives with the laws, the schema of each effect too.
        from pcdem_cli.laws.effects.chain import effect_names, get_effect

        out = {}
        for name, params in value.items():
            if name not in effect_names():
                raise ValueError(f"unknown effect {name!r}; known: {', '.join(effect_names())}")
            model = get_effect(name).Params
            if isinstance(params, model):
                out[name] = params
                continue
            try:
                out[name] = model.model_validate(params)
            except ValidationError as err:
                problems = [
                    f"{name}.{'.'.join(map(str, e['loc']))}: {e['msg']}" for e in err.errors()
                ]
                raise ValueError("; ".join(problems)) from None
        return out
