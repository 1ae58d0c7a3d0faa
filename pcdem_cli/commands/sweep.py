"""`pcdem sweep SPEC`: parameter sweeps on local worker processes or a Dask cluster."""

import os
from pathlib import Path

import typer

from ..interrupt import Stopped
from ..io.output_dir import check_output_dir
from ..io.tables import markdown
from ..progress import format_seconds
from ..sweep.run import SweepInterrupted, dry_run_rows, human_outcome, load_sweep, run_sweep


def register(app: typer.Typer) -> None:
    @app.command("sweep")
    def sweep(
        spec: Path = typer.Argument(..., help="sweep file (YAML): base config, axes, mode, "
                                    "seeds, metrics"),
        out: Path | None = typer.Option(None, "--out", help="output folder (default "
                                        "results/sweeps/<sweep name>); rerun to resume"),
        workers: int = typer.Option(os.cpu_count() or 1, "--workers", min=1,
                                    help="specimens run at once (one process and one Numba "
                                    "thread each; with --dask local: the cluster's workers)"),
        dask: str | None = typer.Option(None, "--dask", help="run on a Dask scheduler: its "
                                        "address (tcp://host:8786) or 'local' for a "
                                        "LocalCluster"),
        dry_run: bool = typer.Option(False, "--dry-run", help="list the variants and the "
                                     "estimated cost, run nothing"),
        quiet: bool = typer.Option(False, "--quiet", help="no progress display"),
    ) -> None:
        """Run every variant of a sweep; skips what a previous run finished."""
        out = out if out is not None else Path("results") / "sweeps" / spec.stem
        if dry_run:
            spec_model, variants = load_sweep(spec)
            rows = dry_run_rows(spec_model, variants)
            total = sum(r["estimated_s"] for r in rows)
            typer.echo(markdown(rows, {"dt_compaction_s": ".3g", "estimated_s": ".0f"}))
            typer.echo(f"{len(rows)} variant(s) × {spec_model.seeds} seed(s); estimated "
                       f"{format_seconds(total)} of one core, about "
                       f"{format_seconds(total / workers)} on {workers} worker(s) "
                       "(estimate good to a factor of two; docs/sweep.md)")
            return
        check_output_dir(out)
        try:
            outcome = run_sweep(spec, out, workers, dask, quiet)
        except SweepInterrupted as stop:
            raise Stopped(f"{out}: {stop}", stop.signal.exit_code) from None
        typer.echo(human_outcome(outcome, out))
