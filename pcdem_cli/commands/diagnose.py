"""`pcdem diagnose shyshko|compaction`: where the model misses, which effect explains it."""

from pathlib import Path

import typer

from ..io.output_dir import TABLES_FREE_BYTES, check_output_dir

diagnose_app = typer.Typer(help="Find what the model is missing.", no_args_is_help=True)


def register(app: typer.Typer) -> None:
    app.add_typer(diagnose_app, name="diagnose")


def _echo_rounds(rounds: list[list[dict]], digits: int) -> None:
    """Every round of the forward selection, a line per candidate."""
    for k, rows in enumerate(rounds, 1):
        for r in rows:
            gap, after = ("held-out", "gap_heldout") if r["gap_heldout_after"] is not None \
                else ("fit", "gap_fit")  # rejected early: its held-out seeds never ran
            typer.echo(f"  round {k}: {r['effect']:<19} {gap} gap "
                       f"{r[after + '_before']:.{digits}f} -> "
                       f"{r[after + '_after']:.{digits}f}  ({r['decision']})")


@diagnose_app.command("shyshko")
def shyshko(
    data: Path | None = typer.Option(
        None, "--data", help="two-sphere CSV or folder of CSVs; default: the shipped reference"),
    out: Path = typer.Option(Path("results/diagnosis"), "--out", help="output folder"),
    fit_speeds: list[float] = typer.Option([], "--fit-speed", help="a speed to fit on "
                                           "(mm/min), repeatable; default: the fastest and the "
                                           "slowest; the others are held out"),
    starts: int = typer.Option(12, "--starts", min=1, help="multi-start count of the fit of "
                               "the law alone"),
    seed: int = typer.Option(0, "--seed", help="seed of the start points"),
    bridge_volume_uL: float = typer.Option(27.0, "--bridge-volume-uL", min=0.001),
    sphere_diameter_mm: float = typer.Option(10.0, "--sphere-diameter-mm", min=0.001),
    layers: str = typer.Option("volume", "--layers", help="where the spheres' paste layers "
                               "end: 'volume' (where the paste at core contact holds the "
                               "bridge) or 'rupture' (where the bridge ruptures; the films are "
                               "the bridge); docs/calibration.md"),
    effects: list[str] = typer.Option([], "--candidate", help="only this candidate effect, "
                                      "repeatable; default: every one that applies"),
    workers: int | None = typer.Option(None, "--workers", min=1, help="processes for a "
                                       "round's candidate fits (default: the cores)"),
) -> None:
    """Fit the Burger law, map where it misses, try every candidate effect on held-out
    speeds, name the one that explains most of the gap, add it and try the others on what is
    left, until none passes (or name none); a second effect that only patches the first one's
    shape gives way to the first one's richer form."""
    from ..calibrate.two_sphere_setup import TwoSphereSetup, two_sphere_layers
    from ..data import shyshko_reference_csv
    from ..diagnose.candidates import TWO_SPHERE, two_sphere_candidates
    from ..diagnose.outputs import write_diagnosis
    from ..diagnose.shyshko import choose_speeds, diagnose_shyshko
    from ..errors import UserError
    from ..io.two_sphere_csv import read_two_sphere

    check_output_dir(out, free_bytes=TABLES_FREE_BYTES)
    unknown = [e for e in effects if e not in TWO_SPHERE]
    if unknown:
        raise UserError(f"--candidate {unknown[0]!r}: allowed "
                        f"{', '.join(c.effect for c in two_sphere_candidates())}")
    label = "the shipped reference (squeeze flow)" if data is None else str(data)
    measured = read_two_sphere(shyshko_reference_csv() if data is None else data)
    fit, held = choose_speeds(measured, fit_speeds or None)  # a bad choice fails before work
    setup = TwoSphereSetup(core_radius_m=0.5e-3 * sphere_diameter_mm,
                           bridge_volume_m3=1e-9 * bridge_volume_uL,
                           layers=two_sphere_layers(layers))
    typer.echo(f"fitting on {', '.join(f'{s:g}' for s in fit)} mm/min, judging on "
               f"{', '.join(f'{s:g}' for s in held)} ({starts} starts)...", err=True)
    d = diagnose_shyshko(measured, fit_speeds or None, starts, seed, setup,
                         progress=lambda line: typer.echo(f"  {line}", err=True),
                         candidates=effects or None, workers=workers)
    written = write_diagnosis(d, out, label)
    for x in d.disagreements:
        typer.echo(f"  misses: {x['description']}")
    _echo_rounds(d.rounds, digits=4)
    for step in d.named_effects:
        if "guard" in step:
            typer.echo(f"  guard: {step['guard']}")
    names = " + ".join(s["effect"] for s in d.named_effects) or "none"
    r2 = ", ".join(f"{s:g}: {d.r2['no effect'][s]:.3f} -> {d.r2['final'][s]:.3f}"
                   for s in d.data.speeds())
    typer.echo(f"named effects: {names} (held-out gap {d.gap_before:.4f} -> {d.gap_after:.4f}; "
               f"R² {r2})\nwrote {out}/" + ", ".join(written))


def _say_estimate(cost: dict) -> None:
    """The diagnosis's plan before it runs: one line on stderr."""
    again = (f"; {cost['read_back_planned']} of them kept from an earlier attempt"
             if cost["read_back_planned"] else "")
    typer.echo(f"[diagnose] cost: ~{cost['estimated_first_round_specimens']} specimens for "
               f"the first round{again} (fewer where a candidate is rejected early, more for a "
               f"later round), about {cost['estimated_s'] / 60:.0f} min on "
               f"{cost['workers']} process(es): each trial priced at its own time step, at "
               f"{cost['estimate_basis']}", err=True)


@diagnose_app.command("compaction")
def compaction(
    config: Path = typer.Option(..., "--config", help="mix config (YAML)"),
    measured: Path = typer.Option(..., "--measured", help="folder of measured specimens, one "
                                  "CSV each (raw press log, processed or digitised)"),
    out: Path = typer.Option(Path("results/diagnosis_compaction"), "--out",
                             help="output folder"),
    seeds: int = typer.Option(3, "--seeds", min=1, max=50, help="simulated specimens per "
                              "trial, for the fit half and again for the held-out half"),
    effects: list[str] = typer.Option([], "--candidate", help="only this candidate effect, "
                                      "repeatable; default: every one that applies"),
    trials: int = typer.Option(4, "--trials", min=3, max=12, help="coarse trials per "
                               "candidate over its range (then two refinements)"),
    measurement_error: float | None = typer.Option(
        None, "--measurement-error", min=0.0, help="stated relative error of the measured "
        "stress (e.g. 0.1); default: the scatter of the measured specimens"),
    workers: int | None = typer.Option(None, "--workers", min=1, help="processes "
                                       "(default: the cores)"),
    max_effects: int | None = typer.Option(None, "--max-effects", min=1, help="stop after "
                                           "naming this many effects (default: until none "
                                           "passes)"),
    quiet: bool = typer.Option(False, "--quiet", help="no progress display"),
) -> None:
    """Simulate the mix, map where its curves miss the measured ones, try every candidate
    effect (fitted on half the specimens, judged on the other half and on fresh seeds) and
    name the one that explains the gap (or none)."""
    from ..config import load_config
    from ..diagnose.candidates import SPECIMEN, specimen_candidates
    from ..diagnose.compaction import diagnose_compaction, split_measured
    from ..diagnose.compaction_outputs import write_compaction_diagnosis
    from ..diagnose.compaction_trials import TRIALS_DIR
    from ..errors import UserError
    from ..interrupt import Stopped, interrupted
    from .report import read_measured_or_fail

    check_output_dir(out, free_bytes=TABLES_FREE_BYTES)
    cfg = load_config(config)
    unknown = [e for e in effects if e not in SPECIMEN]
    if unknown:
        raise UserError(f"--candidate {unknown[0]!r}: allowed "
                        f"{', '.join(c.effect for c in specimen_candidates())}")
    meas = read_measured_or_fail(measured)
    split_measured(meas)  # too few specimens fails before any simulation
    say = None if quiet else (lambda line: typer.echo(line, err=True))
    try:
        d = diagnose_compaction(cfg, meas, seeds, effects or None, trials, measurement_error,
                                workers, say, max_effects, out, _say_estimate)
    except KeyboardInterrupt as err:
        stop = interrupted(err)
        kept = len(list((out / TRIALS_DIR).glob("*/seed_*.json")))
        raise Stopped(f"pcdem diagnose compaction: interrupted by {stop.name}{stop.how}; the "
                      f"{kept} trial specimens that finished are kept in {out / TRIALS_DIR}: "
                      "run the same command again to continue", stop.exit_code) from None
    written = write_compaction_diagnosis(d, out, str(config), str(measured))
    for x in d.disagreements:
        typer.echo(f"  misses: {x['description']}")
    _echo_rounds(d.rounds, digits=3)
    names = " + ".join(s["effect"] for s in d.named_effects) or "none"
    typer.echo(f"named effects: {names} (held-out gap {d.gap_before:.3f} -> {d.gap_after:.3f};"
               f" {d.simulated_specimens} specimens)\nwrote {out}/" + ", ".join(written))
