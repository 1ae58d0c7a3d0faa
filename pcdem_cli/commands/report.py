"""`pcdem report RUN_DIR [--measured DIR]`: redraw plots, tables and report of a finished run."""

from pathlib import Path

import typer

from ..analysis.run_report import PartialRun, write_report
from ..errors import UserError
from ..io.compaction_csv import read_measured
from ..io.output_dir import TABLES_FREE_BYTES, check_output_dir


def read_measured_or_fail(path: Path):
    """Measured specimens of a folder (or one CSV); UserError if there is nothing to read."""
    if not path.exists():
        raise UserError(f"{path}: --measured: no such file or folder (one CSV per specimen)")
    specimens = read_measured(path)
    if not specimens:
        raise UserError(f"{path}: --measured: no *.csv file in the folder")
    usable = [m for m in specimens if m.curve.strain.size >= 2]
    if not usable:
        raise UserError(f"{path}: --measured: no file gives a curve of two points or more "
                        "(pre-load never reached?)")
    return usable


def register(app: typer.Typer) -> None:
    @app.command("report")
    def report(
        run_dir: Path = typer.Argument(..., help="folder written by `pcdem run`"),
        measured: Path | None = typer.Option(None, "--measured", help="folder of measured "
                                             "curves, one CSV per specimen"),
    ) -> None:
        """Redraw the plots, tables and report.md of a run, optionally over measured data."""
        if not run_dir.is_dir():
            raise UserError(f"{run_dir}: not a folder; give the folder `pcdem run` wrote")
        check_output_dir(run_dir, "RUN_DIR", TABLES_FREE_BYTES)  # report writes into it
        meas = read_measured_or_fail(measured) if measured is not None else None
        try:
            summary = write_report(run_dir, meas, str(measured) if measured else "")
        except FileNotFoundError as err:
            raise UserError(str(err)) from None
        except PartialRun as partial:  # an interrupted run: what it holds, not an error
            typer.echo(f"{run_dir}: a partial run, no specimen finished:")
            for line in partial.lines:
                typer.echo(f"  {line}")
            return
        typer.echo(f"{summary['mix']}: wrote {run_dir}/report.md, summary.json, curves.csv, "
                   "validation.md, stress_strain.png, specimen_state.png")
        for line in summary["partial_specimens"]:
            typer.echo(f"  not in the report: {line}")
