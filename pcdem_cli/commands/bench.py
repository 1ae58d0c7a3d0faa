"""`pcdem bench pour`: the shared pour-cylinder throughput and physics benchmark."""

import json

import typer

from ..errors import UserError
from ..laws import registry

bench_app = typer.Typer(help="Benchmarks of the DEM engine.", no_args_is_help=True)

#: figures printed without --json, in this order
_TEXT_FIELDS = ("n", "threads", "particle_steps_per_s", "packing_fraction_slab",
                "coordination_number", "kinetic_energy_J", "top_z_m", "compile_s",
                "wall_stage_a_s", "wall_stage_b_s")


def register(app: typer.Typer) -> None:
    app.add_typer(bench_app, name="bench")


@bench_app.command("pour")
def pour(
    big: bool = typer.Option(False, "--big", help="N = 20000 in a 0.2 m cylinder"),
    threads: int | None = typer.Option(None, "--threads", help="Numba threads (default: all)"),
    law: str = typer.Option("hooke", "--law", help="contact law (a registered name: "
                            f"{', '.join(registry.names())})"),
    as_json: bool = typer.Option(False, "--json", help="print one JSON object"),
) -> None:
    """Pour N spheres into a cylinder, settle (stage A), then time 20000 steps (stage B)."""
    import numba

    from ..protocols import pour_benchmark

    if threads is not None and not 1 <= threads <= numba.config.NUMBA_NUM_THREADS:
        raise UserError(f"--threads: {threads} is not in 1..{numba.config.NUMBA_NUM_THREADS}")
    if law not in registry.names():
        raise UserError(f"--law: {law!r} is not a registered contact law; use one of "
                        f"{', '.join(registry.names())}")
    progress = None if as_json else typer.echo
    result = pour_benchmark.run(big=big, threads=threads, law=law, progress=progress)
    if as_json:
        typer.echo(json.dumps(result))
    else:
        for key in _TEXT_FIELDS:
            typer.echo(f"{key}: {result[key]:.6g}")
