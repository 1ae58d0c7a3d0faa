"""`pcdem diagnose shyshko`: where the contact law misses, which effect explains it."""

from pathlib import Path

import typer

diagnose_app = typer.Typer(help="Find what the model is missing.", no_args_is_help=True)


def register(app: typer.Typer) -> None:
    app.add_typer(diagnose_app, name="diagnose")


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
) -> None:
    """Fit the Burger law, map where it misses, try every candidate effect on held-out
    speeds and name the one that explains the gap (or none)."""
    from ..calibrate.two_sphere_setup import TwoSphereSetup
    from ..data import shyshko_reference_csv
    from ..diagnose.outputs import write_diagnosis
    from ..diagnose.shyshko import choose_speeds, diagnose_shyshko
    from ..io.two_sphere_csv import read_two_sphere

    label = "the shipped reference (squeeze flow)" if data is None else str(data)
    measured = read_two_sphere(shyshko_reference_csv() if data is None else data)
    fit, held = choose_speeds(measured, fit_speeds or None)  # a bad choice fails before work
    typer.echo(f"fitting on {', '.join(f'{s:g}' for s in fit)} mm/min, judging on "
               f"{', '.join(f'{s:g}' for s in held)} ({starts} starts)...", err=True)
    setup = TwoSphereSetup(core_radius_m=0.5e-3 * sphere_diameter_mm,
                           bridge_volume_m3=1e-9 * bridge_volume_uL)
    d = diagnose_shyshko(measured, fit_speeds or None, starts, seed, setup)
    written = write_diagnosis(d, out, label)
    for x in d.disagreements:
        typer.echo(f"  misses: {x['description']}")
    for r in d.candidates:
        typer.echo(f"  {r['effect']:<15} held-out gap {r['gap_heldout_before']:.4f} -> "
                   f"{r['gap_heldout_after']:.4f}  ({r['decision']})")
    typer.echo(f"named effect: {d.named_effect or 'none'}\nwrote {out}/" + ", ".join(written))
