"""Time step and run-health checks.

Time step
---------
The leapfrog is stable for a linear spring k between masses of effective mass m_eff while
omega dt < 2 with omega = sqrt(k / m_eff); a dashpot of ratio zeta = c / (2 sqrt(k m_eff))
lowers the bound to 2/omega (sqrt(1 + zeta^2) - zeta). A dashpot alone (an explicit
dashpot in parallel, as in the Kelvin-Voigt law) is stable while dt < 2 m_eff / c; a dashpot in
series with a spring (the Burgers element, integrated implicitly) needs only the spring's bound
(tests/engine/test_time_step.py). The smallest effective mass of a pair is half the smallest
inertial mass. The step used is ``safety_factor`` times the smallest of these bounds.

Contacts in parallel. A particle with z contacts of stiffness <= k on masses >= m has
lambda_max(M^-1 K) <= 2 z k / m (Gershgorin), so the bound falls by sqrt(z) at most and a
safety factor s holds for up to z = 1/s^2 such contacts (25 at the default 0.2; a chain, z = 2,
is at 1/sqrt(2) of the pair bound, tests/engine/test_time_step.py). Measured on a G0.22
compaction (benchmarks/stability_margin.py, every live contact linearised with its actual
stiffness: cores where they touch, the Burgers element's tangent elsewhere, tangential
springs, rotations): dt times the largest eigenvalue's bound is 0.30-0.34 of the stability
limit at safety 0.2 (Gershgorin row sums: 0.49-0.60), with up to 11 contacts and 9 core
contacts on one particle; several contacts in parallel do not make the default step unstable.

Health
------
``check_health`` looks for the usual ways a DEM run goes wrong and names the likely cause and
the config field to change, so the run stops with a message instead of producing garbage.
"""

from dataclasses import dataclass

import numpy as np

#: config fields named in messages (see pcdem_cli.config.numerics)
SAFETY_FIELD = "numerics.time_step.safety_factor"
FIXED_STEP_FIELD = "numerics.time_step.fixed_s"
MASS_SCALING_FIELD = "numerics.mass_scaling.factor"
CORE_STIFFNESS_FIELD = "numerics.core_stiffness"


@dataclass(frozen=True)
class TimeStep:
    dt: float  # s, the step used
    spring_limit_s: float  # stable bound of the stiffest spring
    viscous_limit_s: float  # stable bound of the strongest dashpot (inf if none)
    safety_factor: float


def stable_time_step(stiffness_max, mass_inertial_min, safety_factor, damping_max=0.0):
    """Step from the stiffest contact (N/m), the smallest inertial mass (kg) and the
    strongest dashpot coefficient (N s/m); see the module docstring."""
    m_eff = 0.5 * mass_inertial_min
    omega = np.sqrt(stiffness_max / m_eff)
    zeta = damping_max / (2.0 * np.sqrt(stiffness_max * m_eff))
    spring = 2.0 / omega * (np.sqrt(1.0 + zeta * zeta) - zeta)
    viscous = 2.0 * m_eff / damping_max if damping_max > 0.0 else np.inf
    return TimeStep(safety_factor * min(spring, viscous), spring, viscous, safety_factor)


@dataclass(frozen=True)
class HealthLimits:
    max_overlap_fraction: float = 0.25  # of the outer radius, particle-particle or wall
    max_speed_m_per_s: float = np.inf  # a particle faster than this means energy is created
    step_field: str = SAFETY_FIELD  # the config field that sets the step (fixed: fixed_s)


def check_health(x, v, max_overlap_fraction, limits: HealthLimits, step: int, dt: float):
    """Messages (empty when healthy) naming the likely cause and the field to change."""
    advice = (f"the time step {dt:.3g} s is too large for the stiffest contact or dashpot: "
              f"lower {limits.step_field}, or raise {MASS_SCALING_FIELD}")
    if not (np.isfinite(x).all() and np.isfinite(v).all()):
        return [f"non-finite positions or velocities at step {step}: {advice}"]
    problems = []
    if max_overlap_fraction > limits.max_overlap_fraction:
        problems.append(
            f"runaway overlap at step {step}: {max_overlap_fraction:.3g} of the outer radius "
            f"(limit {limits.max_overlap_fraction:g}): contacts too soft for the load (raise the "
            f"law stiffness or {CORE_STIFFNESS_FIELD}) or particles tunnelling: {advice}")
    speed = float(np.sqrt((v * v).sum(axis=1).max())) if len(v) else 0.0
    if speed > limits.max_speed_m_per_s:
        problems.append(
            f"energy blow-up at step {step}: a particle moves at {speed:.3g} m/s (limit "
            f"{limits.max_speed_m_per_s:.3g} m/s): {advice}")
    return problems


class EngineHealthError(RuntimeError):
    """The run became unphysical; ``lines`` say why and what to change."""

    def __init__(self, lines):
        self.lines = list(lines)
        super().__init__("\n".join(self.lines))
