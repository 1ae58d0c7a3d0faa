"""`pcdem mix CONFIG`: the particle population a mix becomes (mass balance, paper §4.1)."""

import json
from pathlib import Path

import typer

from ..config import load_config
from ..io.output_dir import TABLES_FREE_BYTES, check_output_dir
from ..io.tables import markdown, write_csv
from ..mix import build_population
from ..mix.summary import class_rows, population_summary
from ..provenance import provenance

_FORMATS = {
    "diameter_mm": ".3f",
    "min_diameter_mm": ".3f",
    "max_diameter_mm": ".3f",
    "mass_fraction": ".4f",
    "count_fraction": ".4f",
    "paste_thickness_mm": ".4f",
    "core_mass_kg": ".4e",
    "particle_mass_kg": ".4e",
    "count_per_m3": ".0f",
}


def register(app: typer.Typer) -> None:
    @app.command("mix")
    def mix(
        config: Path = typer.Argument(..., help="mix config file (YAML)"),
        as_json: bool = typer.Option(False, "--json", help="print exactly one JSON object"),
        out: Path | None = typer.Option(
            None, "--out", help="also write population.csv/.md/.json and grading.png here"
        ),
    ) -> None:
        """Print the size classes, paste layer and particle counts of a mix."""
        cfg = load_config(config)
        if out is not None:
            check_output_dir(out, free_bytes=TABLES_FREE_BYTES)
        pop = build_population(cfg)
        summary = {**population_summary(pop), "provenance": provenance(cfg, str(config))}
        if out is not None:
            _write_outputs(out, cfg, pop, summary)
        if as_json:
            typer.echo(json.dumps(summary, indent=2))
        else:
            typer.echo(_human(summary, class_rows(pop)))
            if out is not None:
                typer.echo(
                    f"wrote {out}/population.csv, population.md, population.json, grading.png"
                )


def _human(summary: dict, rows: list[dict]) -> str:
    head = (
        f"{summary['mix']}: alpha_eq {summary['alpha_eq']:.4f} "
        f"(Eq. 2 as printed would give {summary['alpha_eq_printed_eq2']:.4f}), "
        f"P/A {summary['p_over_a']:.3f}\n"
        f"per m3 of concrete: aggregate {summary['aggregate_volume_per_m3']:.4f} m3, "
        f"paste {summary['paste_volume_per_m3']:.4f} m3 "
        f"({summary['paste_density_kg_per_m3']:.0f} kg/m3)\n"
        f"pour: {summary['particles_to_generate']} particles to fill "
        f"{1e3 * summary['fill_volume_m3']:.3f} L "
        f"at packing {summary['loose_packing_fraction']:.2f}; "
        f"expected specimen {summary['expected_specimen_mass_kg']:.3f} kg, "
        f"porosity {summary['expected_initial_porosity']:.2f}\n"
    )
    return head + "\n" + markdown(rows, _FORMATS)


def _write_outputs(out: Path, cfg, pop, summary: dict) -> None:
    # imported here: matplotlib is ~0.5 s that the other commands need not pay at start-up
    from ..analysis.grading_plot import plot_grading

    out.mkdir(parents=True, exist_ok=True)
    rows = class_rows(pop)
    write_csv(out / "population.csv", rows)
    (out / "population.md").write_text(_human(summary, rows), encoding="utf-8")
    (out / "population.json").write_text(json.dumps(summary, indent=2), encoding="utf-8")
    plot_grading(cfg.aggregate.grading, pop, out / "grading.png")
