"""What every stage shares: advancing the engine by recording intervals, and the record itself.

A stage advances the simulation one recording interval at a time (``advance``), then measures
and appends one sample (``record``) to the run file, so the Python work is per sample, not per
step, and an interrupted run keeps every sample taken.
"""

import math

from ...engine.simulation import Simulation
from . import observe


def advance(sim: Simulation, interval_s: float) -> int:
    """Run whole steps covering ``interval_s``; returns the number of steps."""
    steps = max(1, int(math.ceil(interval_s / sim.dt - 1e-9)))
    sim.run(steps)
    return steps


class StageClock:
    """Simulated time of one stage (the engine's clock counts steps at changing dt)."""

    def __init__(self):
        self.time_s = 0.0
        self.steps = 0
        #: the step a stage chose from its contacts for its last chunk (``step.advance_settling``)
        self.chosen_step_s: float | None = None

    def tick(self, sim: Simulation, interval_s: float) -> None:
        steps = advance(sim, interval_s)
        self.steps += steps
        self.time_s += steps * sim.dt


def base_sample(sim: Simulation, stage_time: float, run_time: float) -> dict[str, float]:
    """The quantities every stage records (compaction adds the press channels)."""
    ke = sim.kinetic_energy()
    sample = {
        "time_s": run_time,
        "stage_time_s": stage_time,
        "kinetic_energy_J": ke,
        "kinetic_ratio": observe.kinetic_ratio(sim),
        "bed_height_m": observe.bed_height(sim),
        "n_particles": float(sim.particles.n),
    }
    sample.update(observe.contact_counts(sim))
    return sample


class RunContext:
    """The state a stage works on: the simulation, the config, the record and the run clock."""

    def __init__(self, sim: Simulation, cfg, numerics, run_file=None, progress=None):
        self.sim = sim
        self.cfg = cfg
        self.numerics = numerics
        self.run_file = run_file
        self.progress = progress  # callable(stage name) -> Progress, or None
        self.time_s = 0.0
        self.stage_results: dict[str, dict] = {}

    def record(self, stage: str, sample: dict[str, float]) -> None:
        if self.run_file is not None:
            self.run_file.append(stage, sample)

    def snapshot(self, stage: str) -> None:
        if self.run_file is not None:
            self.run_file.snapshot(stage, self.time_s, observe.snapshot_arrays(self.sim))

    def progress_for(self, stage: str):
        return self.progress(stage) if self.progress is not None else None

    def tick(self, clock: StageClock, interval_s: float) -> None:
        before = clock.time_s
        clock.tick(self.sim, interval_s)
        self.time_s += clock.time_s - before
