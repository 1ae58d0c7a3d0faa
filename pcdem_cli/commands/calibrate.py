"""`pcdem calibrate shyshko`: the contact law calibrated on the two-sphere test (paper §5)."""

from pathlib import Path

import typer

from ..io.output_dir import TABLES_FREE_BYTES, check_output_dir

calibrate_app = typer.Typer(help="Calibrate the contact law.", no_args_is_help=True)


def register(app: typer.Typer) -> None:
    app.add_typer(calibrate_app, name="calibrate")


@calibrate_app.command("shyshko")
def shyshko(
    data: Path | None = typer.Option(
        None, "--data", help="two-sphere CSV or folder of CSVs; default: the shipped reference"
    ),
    fit_speed: float = typer.Option(200.0, "--fit-speed", help="speed to fit on (mm/min)"),
    out: Path = typer.Option(Path("results/calibration"), "--out", help="output folder"),
    bridge_volume_uL: float = typer.Option(27.0, "--bridge-volume-uL", min=0.001),
    sphere_diameter_mm: float = typer.Option(10.0, "--sphere-diameter-mm", min=0.001),
    layers: str = typer.Option("volume", "--layers", help="where the spheres' paste layers "
                               "end: 'volume' (where the paste at core contact holds the "
                               "bridge) or 'rupture' (where the bridge ruptures; the films are "
                               "the bridge); docs/calibration.md"),
    starts: int = typer.Option(16, "--starts", min=1, help="multi-start count"),
    seed: int = typer.Option(0, "--seed", help="seed of the start points"),
    effects: Path | None = typer.Option(
        None, "--effects", help="effects to calibrate the law with (the "
        "diagnosed_contact.yaml of 'pcdem diagnose shyshko'), held at the file's values; "
        "reported beside the law alone"),
    refit_effects: bool = typer.Option(
        False, "--refit-effects", help="with --effects: fit the effects too, on the one "
        "speed (which does not pin a film's yield against its viscosity: docs/calibration.md)"),
) -> None:
    """Fit the Burger law at one speed, predict the others, write the report to --out; with
    --effects, also the law refitted with the named effects."""
    from ..calibrate.outputs import write_calibration
    from ..calibrate.shyshko import calibrate_shyshko
    from ..calibrate.two_sphere_setup import TwoSphereSetup, two_sphere_layers
    from ..data import shyshko_reference_csv
    from ..io.two_sphere_csv import read_two_sphere

    check_output_dir(out, free_bytes=TABLES_FREE_BYTES)
    named = None
    if effects is not None:  # a bad file fails before any fitting
        from ..diagnose.effects_file import read_effects

        named, burger_start = read_effects(effects)
    label = "reference" if data is None else str(data)
    measured = read_two_sphere(shyshko_reference_csv() if data is None else data)
    setup = TwoSphereSetup(
        core_radius_m=0.5e-3 * sphere_diameter_mm, bridge_volume_m3=1e-9 * bridge_volume_uL,
        layers=two_sphere_layers(layers)
    )
    typer.echo(f"fitting {len(measured.curves)} speeds' data at {fit_speed:g} mm/min "
               f"({starts} starts)...")  # fmt: skip
    cal = calibrate_shyshko(measured, fit_speed, setup, starts, seed)
    if named is not None:
        from ..diagnose.effects_calibration import calibrate_with_effects

        typer.echo(f"fitting the law with {' + '.join(named)} at {fit_speed:g} mm/min...")
        cal = calibrate_with_effects(cal, named, burger_start, str(effects), refit_effects)
    write_calibration(cal, out, label)
    for speed in measured.speeds():
        role = "fit" if speed == fit_speed else "predicted"
        extra = "" if cal.with_effects is None else \
            f"  with effects {cal.with_effects.r2[speed]:.4f}"
        typer.echo(f"  {speed:>6g} mm/min  R2 {cal.r2[speed]:.4f}{extra}  ({role})")
    typer.echo(f"wrote {out}/calibration.json, calibrated.yaml, report.md, curves.png, r2.png")
