"""Wall time of `pcdem run` on the paper's mixes, stage by stage, and the law's cost per contact.

Usage: python benchmarks/run_budget.py [--configs configs/G022.yaml configs/Ca029.yaml]
                                       [--repeat 3] [--threads T [T ...]] [--out results/budget]
                                       [--law-cost] [--no-runs]

Runs one specimen (seed 1) of each config ``--repeat`` times in fresh processes (warm Numba
cache; a first call compiles), interleaved (G0.22, Ca0.29, G0.22, ...) so that the drift of a
shared machine hits every config alike, once per thread count of ``--threads`` (default: the
run's default, every core). Prints per config the median whole-process wall time (its range),
the median wall time of each stage with its steps and particle-steps per second (from the
specimen's summary.json: ``stages.<stage>.wall_s``), and the budget: G0.22 ≤ 12 s and
Ca0.29 ≤ 90 s on a 2-core machine with the shipped defaults.

``--law-cost`` deposits and strikes off one specimen of each config in this process and times
the engine's pair kernel on its struck-off pair list (positions frozen, the contact histories
of the run) with the shipped law and effects, the law without effects, and Hooke with the same
core stiffness: time per step, per live contact, and the ratio to Hooke (median of 7 blocks).
"""

import argparse
import json
import statistics
import subprocess
import sys
import time
from pathlib import Path

BUDGET_S = {"G022": 12.0, "Ca029": 90.0}  # the main job in minutes (docs/run.md, "Cost")
STAGES = ("deposition", "strike_off", "rest", "compaction")


def run_once(config: Path, out: Path, threads: int | None) -> dict:
    cmd = [sys.executable, "-m", "pcdem_cli", "run", str(config), "--out", str(out), "--seeds",
           "1", "--quiet"]
    if threads:
        cmd += ["--threads", str(threads)]
    start = time.perf_counter()
    subprocess.run(cmd, check=True, capture_output=True, text=True)
    wall = time.perf_counter() - start
    summary = json.loads((out / "summary.json").read_text())
    spec = json.loads((out / "specimens" / f"seed_{summary['seeds'][0]}" / "summary.json")
                      .read_text())
    return {"wall_s": wall, "stages": spec["stages"], "n": spec["n_particles"],
            "n_poured": spec["n_particles_poured"], "threads": spec["numerics"]["threads"]}


def report_runs(config: Path, runs: list[dict], threads) -> None:
    walls = [r["wall_s"] for r in runs]
    median = statistics.median(walls)
    budget = BUDGET_S.get(config.stem)
    verdict = "" if budget is None else (f" (budget {budget:.0f} s: "
                                         f"{'met' if median <= budget else 'NOT met'})")
    print(f"\n{config.stem}: {runs[0]['n_poured']} poured -> {runs[0]['n']} particles, "
          f"{runs[0]['threads']} thread(s){'' if threads else ' (default)'}; whole process "
          f"{median:.1f} s median of {len(runs)} ({min(walls):.1f}-{max(walls):.1f}){verdict}")
    print("| stage | wall (s, median) | steps | particle-steps/s | us/step |")
    print("|---|---|---|---|---|")
    for stage in STAGES:
        wall = statistics.median(r["stages"][stage]["wall_s"] for r in runs)
        steps = runs[0]["stages"][stage]["steps"]
        rate = statistics.median(r["stages"][stage]["particle_steps_per_s"] for r in runs)
        print(f"| {stage} | {wall:.1f} | {steps} | {rate:.3g} | {wall / steps * 1e6:.0f} |")
    inside = statistics.median(sum(r["stages"][s]["wall_s"] for s in STAGES) for r in runs)
    print(f"| all stages | {inside:.1f} | {sum(runs[0]['stages'][s]['steps'] for s in STAGES)} "
          f"| | |  (start-up, compile check and outputs: {median - inside:.1f} s)")


def law_cost(config: Path, blocks: int = 7, steps: int = 100) -> None:
    """The pair kernel's cost per step on the struck-off specimen of ``config`` (docstring)."""
    import numpy as np

    from pcdem_cli import jit
    from pcdem_cli.config.loader import load_config
    from pcdem_cli.engine.forces import pair_forces
    from pcdem_cli.laws import contact_force
    from pcdem_cli.protocols.specimen import deposition, strike_off
    from pcdem_cli.protocols.specimen.run import prepare
    from pcdem_cli.protocols.specimen.scene import law_params
    from pcdem_cli.protocols.specimen.stage import RunContext

    jit.prepare()
    cfg = load_config(config)
    _, numerics, placement, sim = prepare(cfg, cfg.numerics.seed)
    ctx = RunContext(sim, cfg, numerics)
    deposition.run(ctx, placement.lift)
    strike_off.run(ctx)
    particles, pairs, _ = sim.kernel_arrays()
    live = sim.history[:, 0] != 0.0
    m, k_core = sim.owner.size, numerics.core_stiffness_N_per_m

    def per_step(law: str, effects: bool) -> float:
        contact = cfg.contact.model_copy(update={"law": law, **({} if effects else
                                                                {"effects": {}})})
        params = law_params(cfg.model_copy(update={"contact": contact}), k_core,
                            numerics.compaction.frequency_rad_per_s)
        n_hist = contact_force.history_width(law, params)
        if law == cfg.contact.law:
            history = sim.history[:, :n_hist].copy()
        else:  # the same contacts, fresh: Hooke keeps no state beyond "in contact"
            history = np.zeros((m, n_hist))
            history[:, 0] = live
        moment = np.zeros((m, contact_force.moment_width(law, params)))
        args = (particles, pairs._replace(history=history, moment=moment),
                contact_force.law_id(law), params, sim.dt)
        pair_forces(*args)
        times = []
        for _ in range(blocks):
            t0 = time.perf_counter()
            for _ in range(steps):
                pair_forces(*args)
            times.append((time.perf_counter() - t0) / steps)
        return statistics.median(times)

    shipped = per_step(cfg.contact.law, True)
    bare = per_step(cfg.contact.law, False)
    hooke = per_step("hooke", False)
    print(f"\n{config.stem} struck-off: {sim.particles.n} particles, {m} listed pairs, "
          f"{int(live.sum())} live contacts; pair kernel per step:")
    print("| law | us/step | ns per live contact | vs Hooke |")
    print("|---|---|---|---|")
    for name, t in ((f"{cfg.contact.law} + effects (shipped)", shipped),
                    (f"{cfg.contact.law}", bare), ("hooke", hooke)):
        print(f"| {name} | {t * 1e6:.0f} | {t / live.sum() * 1e9:.0f} | {t / hooke:.2f} |")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--configs", nargs="+", type=Path,
                        default=[Path("configs/G022.yaml"), Path("configs/Ca029.yaml")])
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--threads", type=int, nargs="+", default=[None])
    parser.add_argument("--out", type=Path, default=Path("results/budget"))
    parser.add_argument("--law-cost", action="store_true", help="also time the pair kernel")
    parser.add_argument("--no-runs", action="store_true", help="only the law cost")
    args = parser.parse_args()
    if not args.no_runs:
        for threads in args.threads:
            runs = {c: [] for c in args.configs}
            for r in range(args.repeat):
                for config in args.configs:
                    out = args.out / f"{config.stem}_t{threads or 0}_{r}"
                    runs[config].append(run_once(config, out, threads))
                    print(f"{config.stem} run {r + 1}: {runs[config][-1]['wall_s']:.1f} s",
                          flush=True)
            for config in args.configs:
                report_runs(config, runs[config], threads)
    if args.law_cost or args.no_runs:
        import numba
        if args.threads[0]:
            numba.set_num_threads(args.threads[0])
        for config in args.configs:
            law_cost(config)


if __name__ == "__main__":
    main()
