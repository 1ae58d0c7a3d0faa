"""`pcdem paper`: every table and figure of the paper the model reproduces, in one report."""

import os
from pathlib import Path

import typer

from ..interrupt import Stopped
from ..io.output_dir import check_output_dir


def register(app: typer.Typer) -> None:
    @app.command("paper")
    def paper(
        out: Path = typer.Option(Path("results/paper"), "--out", help="output folder; rerun "
                                 "to finish what an interrupted run left"),
        quick: bool = typer.Option(False, "--quick", help="one specimen per mix and fewer "
                                   "two-sphere starts (about 15 minutes on 2 cores, most "
                                   "of it one Ca0.29 specimen; docs/paper.md)"),
        workers: int = typer.Option(os.cpu_count() or 1, "--workers", min=1,
                                    help="tasks run at once (one process and one Numba "
                                    "thread each; with --dask local: the cluster's workers)"),
        dask: str | None = typer.Option(None, "--dask", help="run on a Dask scheduler: its "
                                        "address (tcp://host:8786) or 'local'"),
        configs: Path = typer.Option(Path("configs"), "--configs", help="folder of the six "
                                     "mix configs (G015, G017, G020, G022, Ca029, Cb029 .yaml)"),
        two_sphere_data: Path | None = typer.Option(None, "--two-sphere-data", help="two-sphere "
                                                    "CSV or folder for §5; default: the shipped "
                                                    "reference"),
        quiet: bool = typer.Option(False, "--quiet", help="no progress display"),
    ) -> None:
        """Reproduce the paper: Table 3's α_eq, Fig. 9, the two-sphere calibration and
        diagnosis, the six mixes' specimens, the deviations and the numerics, each beside the
        paper's published value with a verdict; report.md and paper.json in --out."""
        from ..paper.run import PaperInterrupted, human_outcome, run_paper

        if two_sphere_data is not None and not two_sphere_data.exists():
            from ..errors import UserError

            raise UserError(f"--two-sphere-data {two_sphere_data}: not found (a two-sphere "
                            "CSV or a folder of them)")
        check_output_dir(out)
        try:
            outcome = run_paper(out, configs, quick, workers, dask, two_sphere_data, quiet,
                                echo=lambda line: typer.echo(line, err=True))
        except PaperInterrupted as stop:
            raise Stopped(f"{out}: {stop}", stop.signal.exit_code) from None
        typer.echo(human_outcome(outcome, out))
