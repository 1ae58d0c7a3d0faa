"""Numerical choices of a run: time step, inertia and stiffness scaling, seed, output.

The defaults leave the choice to the run ("auto"), which reports what it used; see the
"Numerics: orders of magnitude" section of docs/design.md for the figures behind each knob.
"""

from typing import Literal

from pydantic import Field, model_validator

from ..schema import Positive, StrictModel


def _fixed_needs(model, field: str):
    """A 'fixed' policy is only meaningful with its value given."""
    if model.policy == "fixed" and getattr(model, field) is None:
        raise ValueError(f"policy 'fixed' needs {field}")
    return model


class TimeStepConfig(StrictModel):
    policy: Literal["auto", "fixed"] = Field(
        "auto", description="auto: from the stiffest contact, smallest mass and dashpot limit"
    )
    safety_factor: float = Field(
        0.2,
        gt=0.0,
        le=1.0,
        description="fraction of the stable step of the stiffest pair on the lightest particle "
        "(covers up to 1/s² such contacts on one particle: 25 at 0.2, the 12 of the densest "
        "packing guaranteed; 0.3 covers 11, was measured stable and converged on six G0.22 "
        "seeds and one Ca0.29, and takes 1.5 times fewer steps: docs/run.md, Numerics)",
    )
    fixed_s: Positive | None = Field(None, description="the step when policy is 'fixed'")
    from_contacts: bool = Field(
        True,
        description="auto: before every sample of the rest and the compaction, the stable step "
        "of the contacts that exist (a per-particle bound on the network's largest eigenvalue, "
        "core springs where cores may touch before the next sample) times "
        "contacts_safety_factor; "
        "false: the worst-case bound above throughout (docs/run.md, Numerics)",
    )
    settling_from_contacts: bool = Field(
        True,
        description="with from_contacts, the pour and the strike-off too: the step chosen "
        "from the contacts every ~20 steps over a horizon of three such chunks (particles fall "
        "at up to 2 m/s); false: their worst-case bound, as before (docs/run.md, Numerics)",
    )
    contacts_safety_factor: float = Field(
        0.5, gt=0.0, lt=1.0,
        description="fraction of the contacts' stable step taken when from_contacts is on (the "
        "bound is an upper bound on the largest eigenvalue, not an estimate)",
    )
    worst_case_floor: bool = Field(
        True,
        description="with from_contacts: never a shorter step than the worst-case bound, which "
        "was measured stable and converged (the contacts' bound overestimates the network's "
        "largest eigenvalue about threefold; docs/run.md, Numerics)",
    )

    @model_validator(mode="after")
    def _fixed_needs_value(self):
        return _fixed_needs(self, "fixed_s")


class MassScalingConfig(StrictModel):
    """Scaling of inertia only (weight keeps the true mass): legitimate while quasi-static."""

    policy: Literal["auto", "none", "fixed"] = "auto"
    factor: float | None = Field(None, ge=1.0, description="inertia factor when policy is 'fixed'")
    max_inertial_number: Positive = Field(
        1.0e-3, description="auto picks the largest factor keeping I below this at the pre-load"
    )
    by_size: bool = Field(
        True,
        description="scale each size class by f·(d̄/d)², so that its own inertial number "
        "γ̇·d·sqrt(ρ·f_d/P) meets the bound (never below 1); false: one factor f for every "
        "size (the largest classes then exceed the bound by d/d̄)",
    )

    @model_validator(mode="after")
    def _fixed_needs_value(self):
        return _fixed_needs(self, "factor")


class CoreStiffnessConfig(StrictModel):
    """Scaling of k_n,inner (Eq. 17): only has to keep core overlaps small."""

    policy: Literal["auto", "none", "fixed"] = "auto"
    stiffness_N_per_m: Positive | None = Field(None, description="k_n,inner used when 'fixed'")
    max_core_overlap_fraction: float = Field(
        0.01,
        gt=0.0,
        lt=0.2,
        description="auto: core overlap at the largest force ≤ this × diameter",
    )
    settling_overlap_fraction: float | None = Field(
        None,
        gt=0.0,
        lt=0.2,
        description="auto: the same bound for the settling stages (pour, strike-off) under "
        "their far smaller forces; default: max_core_overlap_fraction",
    )

    @model_validator(mode="after")
    def _fixed_needs_value(self):
        return _fixed_needs(self, "stiffness_N_per_m")


class OutputConfig(StrictModel):
    snapshot_interval_s: Positive = Field(5.0, description="particle snapshots (simulated seconds)")
    xdmf: bool = Field(True, description="write an XDMF index so ParaView opens the snapshots")


class NumericsConfig(StrictModel):
    seed: int = Field(1, ge=0, description="first specimen's seed; specimen k uses seed + k")
    threads: int | None = Field(None, ge=1, description="Numba threads; default: all cores")
    time_step: TimeStepConfig = TimeStepConfig()
    mass_scaling: MassScalingConfig = MassScalingConfig()
    core_stiffness: CoreStiffnessConfig = CoreStiffnessConfig()
    deposition_damping: float = Field(
        0.1, ge=0.0, lt=1.0, description="local non-viscous damping during deposition only"
    )
    output: OutputConfig = OutputConfig()
