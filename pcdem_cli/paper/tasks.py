"""The work of ``pcdem paper`` as tasks for the sweep's executor: every specimen of every mix
(then its pores, for the report's pores section),
the two-sphere chain of §5 and the convergence check, each writing its own folder under the
output folder, each marked done by a file it writes last. A rerun builds the same list and runs
only what is not done.

    DIR/mixes/<mix>/config.yaml, specimens/seed_<s>/   (a run folder, as ``pcdem run``'s)
    DIR/two_sphere/calibration|diagnosis|calibration_with_effects/
    DIR/convergence/<mix>/                                (``pcdem run --check-convergence``)
"""

from dataclasses import dataclass
from pathlib import Path

import numba
import yaml

from ..config.mix import MixConfig
from ..protocols.specimen.cost import estimate
from ..sweep.execute import CONFIG_FILE, DONE, Task, recorded_run, specimen_status
from .mixes import MixRun
from .two_sphere import WITH_EFFECTS, TwoSphereStarts, run_two_sphere, step_done

MIXES_DIR, TWO_SPHERE_DIR, CONVERGENCE_DIR = "mixes", "two_sphere", "convergence"
CONVERGENCE_MIX = "G022"  # the cheapest mix: its check costs about five of its specimens
#: the convergence check runs the rest and the compaction four times, one at half the step
CONVERGENCE_COST = 5.4
#: the two-sphere chain on one core (measured, docs/paper.md "Cost"): each calibration about
#: 0.5 s per start; the diagnosis mostly its candidates' fits, 90 s, plus 1.5 s per start
CALIBRATION_S_PER_START, DIAGNOSIS_FIXED_S, DIAGNOSIS_S_PER_START = 0.5, 90.0, 1.5


@dataclass(frozen=True, eq=False)
class TwoSphereTask:
    folder: Path
    data: str | None
    starts: TwoSphereStarts
    label = "two-sphere calibration and diagnosis"
    slots = 1

    def submit(self, executor):
        return executor.submit(run_two_sphere, str(self.folder), self.data, self.starts)

    def done(self) -> bool:
        return step_done(self.folder, WITH_EFFECTS)

    def cost_s(self) -> float:
        return (2 * CALIBRATION_S_PER_START * self.starts.calibration + DIAGNOSIS_FIXED_S
                + DIAGNOSIS_S_PER_START * self.starts.diagnosis)


@dataclass(frozen=True, eq=False)
class ConvergenceTask:
    folder: Path
    config: dict
    config_path: str
    label = "convergence check"
    slots = 1

    def submit(self, executor):
        return executor.submit(run_convergence, str(self.folder), self.config, self.config_path)

    def done(self) -> bool:
        return (self.folder / "convergence.json").is_file()


def run_convergence(folder: str, config: dict, config_path: str) -> str:
    """Worker side: ``check_convergence`` of the mix into ``folder``. DONE or FAILED."""
    from ..protocols.specimen.convergence import check_convergence

    numba.set_num_threads(1)
    out = Path(folder)
    return recorded_run(out, lambda: check_convergence(MixConfig.model_validate(config), out,
                                                       config_path, quiet=True))


def mix_dir(out: Path, mix: MixRun) -> Path:
    return out / MIXES_DIR / mix.mix.key


def prepare_mix_folders(out: Path, mixes: list[MixRun]) -> None:
    """Each mix's folder with its resolved config (what its specimens are run from)."""
    for m in mixes:
        folder = mix_dir(out, m)
        folder.mkdir(parents=True, exist_ok=True)
        (folder / CONFIG_FILE).write_text(yaml.safe_dump(m.config.model_dump(mode="json"),
                                                         sort_keys=False), encoding="utf-8")


def all_tasks(out: Path, mixes: list[MixRun], data: str | None, starts: TwoSphereStarts,
              convergence: bool, workers: int = 1) -> list:
    """Every task of the paper, done or not, longest first (the order they start in, so the
    last to start are the short ones: the cores stay busy to the end). A specimen longer than
    a worker's fair share of the whole would end alone on one core: it takes every worker's
    slot and thread instead (its results are bit-for-bit the same on any thread count)."""
    specimen_s = {m.mix.key: estimate(m.config).wall_s for m in mixes}
    wide = wide_mixes(specimen_s, {m.mix.key: len(m.seeds) for m in mixes}, workers)
    tasks = [(specimen_s[m.mix.key],
              Task(mix_dir(out, m).resolve(), m.config.model_dump(mode="json"), s,
                   threads=workers if m.mix.key in wide else 1, pores=True,
                   config_label=(mix_dir(out, m) / CONFIG_FILE).relative_to(out).as_posix()))
             for m in mixes for s in m.seeds]
    two = TwoSphereTask((out / TWO_SPHERE_DIR).resolve(), data, starts)
    tasks.append((two.cost_s(), two))
    conv = [m for m in mixes if m.mix.key == CONVERGENCE_MIX]
    if convergence and conv:
        check = ConvergenceTask((out / CONVERGENCE_DIR / CONVERGENCE_MIX).resolve(),
                                conv[0].config.model_dump(mode="json"), str(conv[0].path))
        tasks.append((CONVERGENCE_COST * specimen_s[CONVERGENCE_MIX], check))
    return [PlannedTask(t, cost) for cost, t in sorted(tasks, key=lambda ct: -ct[0])]


def wide_mixes(specimen_s: dict[str, float], counts: dict[str, int], workers: int) -> set:
    """The mixes whose one specimen costs more than a worker's share of all specimens."""
    total = sum(specimen_s[k] * counts[k] for k in specimen_s)
    return {k for k, cost in specimen_s.items() if workers > 1 and cost > total / workers}


@dataclass(frozen=True)
class PlannedTask:
    task: object
    cost_s: float  # estimated seconds of one core (good to about a factor of two)


def is_done(task) -> bool:
    if isinstance(task, Task):
        return specimen_status(task.variant_dir, task.seed) == DONE
    return task.done()
