"""The specimen protocol of the paper (§6.1): deposition, strike-off and compaction.

``scene`` builds particles and walls from a mix config, ``numerics`` chooses the time step and
the scalings per stage, ``observe`` measures what is recorded, and one module per stage
(``deposition``, ``strike_off``, ``compaction``) drives the engine; ``run`` chains them for one
specimen and writes its outputs.
"""
