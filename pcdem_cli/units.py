"""Unit factors: multiply a lab-unit value by the factor to get SI.

YAML field names end in their unit (``diameter_mm``); the config models convert to SI once,
through these factors, so no other module ever sees a lab unit. Outputs that report a lab
unit (MPa, mm) convert back through the reciprocals below, never through a bare literal.
"""

MM = 1.0e-3  # m per mm
MPA = 1.0e6  # Pa per MPa
KN = 1.0e3  # N per kN
PER_MIN = 1.0 / 60.0  # 1/s per 1/min
PERCENT = 1.0e-2  # fraction per percent

# SI -> lab unit, for reports: multiply by the reciprocal factors (each is the same double as
# the literal it replaces: 1e3, 1e-6, 1e-3).
MM_PER_M = 1.0 / MM
MPA_PER_PA = 1.0 / MPA
KN_PER_N = 1.0 / KN
