"""The pour and the strike-off at the step of their contacts against their worst-case step.

Usage: python benchmarks/settling_step.py [CONFIG ...] [--seeds 1 2 3]
                                          [--effect NAME.FIELD=VALUE ...]

Deposits and strikes off each seed of each CONFIG (default configs/G022.yaml) twice in this
process, alternating, with ``numerics.time_step.settling_from_contacts`` on (the default) and
off: the steps and wall time of the two stages, the specimen's mass and initial porosity. Prints
a Markdown table per config and the medians of the paired ratios (off / on) of steps and wall
time per simulated second (the bed settles in its own time, which the step changes).
``--effect`` switches an effect on with a value (the diagnosis's stiff wall-shear trial:
``--effect wall_adhesion.shear_base_N_per_m3=3.16e11``). The first variant run pays the cold
compile if the cache is cold: run it once before timing (docs/run.md, "The settling step")."""

import argparse
import statistics
import time
from pathlib import Path

from pcdem_cli.config import load_config
from pcdem_cli.config.overrides import with_effects
from pcdem_cli.protocols.specimen import deposition, strike_off
from pcdem_cli.protocols.specimen.run import prepare
from pcdem_cli.protocols.specimen.stage import RunContext


def with_settling_step(cfg, from_contacts: bool):
    """``cfg`` with the settling stages' step from the contacts (True) or the worst case."""
    numerics = cfg.numerics
    step = numerics.time_step.model_copy(update={"settling_from_contacts": from_contacts})
    return cfg.model_copy(update={"numerics": numerics.model_copy(update={"time_step": step})})


def parse_effects(items: list[str]) -> dict:
    """{name: {field: value}} of ``NAME.FIELD=VALUE`` items."""
    effects: dict = {}
    for item in items:
        key, value = item.split("=", 1)
        name, field = key.split(".", 1)
        effects.setdefault(name, {})[field] = float(value)
    return effects


def settle(cfg, seed: int) -> dict:
    """Pour and strike off one specimen: steps, wall time, mass, porosity."""
    pop, numerics, placement, sim = prepare(cfg, seed)
    ctx = RunContext(sim, cfg, numerics)
    started = time.perf_counter()
    poured = deposition.run(ctx, placement.lift)
    struck = strike_off.run(ctx)
    return {"wall_s": time.perf_counter() - started,
            "steps": (poured["steps"], struck["steps"]),
            "time_s": (poured["time_s"], struck["time_s"]),
            "mass_kg": struck["specimen_mass_kg"], "porosity": struck["initial_porosity"],
            "n": struck["n_particles"]}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("configs", nargs="*", type=Path, default=[Path("configs/G022.yaml")])
    parser.add_argument("--seeds", type=int, nargs="+", default=[1])
    parser.add_argument("--effect", dest="effects", action="append", default=[])
    args = parser.parse_args()
    for path in args.configs:
        cfg = with_effects(load_config(path), parse_effects(args.effects))
        print(f"\n{cfg.name} ({path}) {' '.join(args.effects)}")
        print("| seed | step | deposition: steps, simulated s, mean step (s) | strike-off | "
              "wall (s) | particles | mass (kg) | porosity |\n|---|---|---|---|---|---|---|---|")
        ratios = {"steps": [], "wall": []}
        for seed in args.seeds:
            rows = {}
            for label, on in (("contacts", True), ("worst case", False)):
                r = settle(with_settling_step(cfg, on), seed)
                rows[label] = r
                stages = " | ".join(f"{n}, {t:.2f}, {t / n:.2e}"
                                    for n, t in zip(r["steps"], r["time_s"], strict=True))
                print(f"| {seed} | {label} | {stages} | {r['wall_s']:.1f} | {r['n']} | "
                      f"{r['mass_kg']:.3f} | {r['porosity']:.3f} |")
            on, off = rows["contacts"], rows["worst case"]
            # steps per simulated second: the settling times differ between the two runs
            ratios["steps"].append(sum(off["steps"]) / sum(off["time_s"])
                                   / (sum(on["steps"]) / sum(on["time_s"])))
            ratios["wall"].append(off["wall_s"] / sum(off["time_s"])
                                  / (on["wall_s"] / sum(on["time_s"])))
        print(f"\nworst case / contacts, median over {len(args.seeds)} seed(s): steps per "
              f"simulated second {statistics.median(ratios['steps']):.2f}, wall time per "
              f"simulated second "
              f"{statistics.median(ratios['wall']):.2f}")


if __name__ == "__main__":
    main()
