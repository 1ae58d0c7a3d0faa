"""`pcdem synth shyshko|compaction`: measured-like data, from an independent physical model or
from pcdem's own model with chosen effects hidden in it."""

import json
from pathlib import Path

import typer

from ..io.output_dir import TABLES_FREE_BYTES, check_output_dir
from ..provenance import versions

synth_app = typer.Typer(help="Write synthetic, measured-like data sets.", no_args_is_help=True)


def register(app: typer.Typer) -> None:
    app.add_typer(synth_app, name="synth")


@synth_app.command("shyshko")
def shyshko(
    out: Path = typer.Option(Path("results/shyshko_reference"), "--out", help="output folder"),
    seed: int = typer.Option(2016, "--seed", help="seed of the measurement noise"),
    model: str = typer.Option("squeeze_flow", "--model", help="squeeze_flow: the independent "
                              "Bingham bridge model; pcdem: pcdem's own Burger law (Table 2) "
                              "with the --effect terms on"),
    effect: list[str] = typer.Option([], "--effect", help="NAME=VALUE (its first parameter) or "
                                     "NAME.FIELD=VALUE, repeatable; implies --model pcdem"),
    noise: float = typer.Option(0.01, "--noise", min=0.0, help="--model pcdem: noise s.d. as "
                                "a fraction of each curve's peak force"),
    meniscus: float = typer.Option(0.0, "--meniscus", min=0.0, help="--model squeeze_flow: "
                                   "γ cos θ (N/m) of the bridge's meniscus (Willett et al. "
                                   "2000; water 0.072); 0: none"),
    flow_index: float = typer.Option(1.0, "--flow-index", min=0.1, max=2.0, help="--model "
                                     "squeeze_flow: n of a power-law (Herschel-Bulkley) "
                                     "liquid; 1: Bingham"),
    consistency: float | None = typer.Option(None, "--consistency", min=0.0, help="--model "
                                             "squeeze_flow: k (Pa·sⁿ; with n = 1 the plastic "
                                             "viscosity, Pa·s); default: Carbopol's 4.9"),
    yield_stress: float | None = typer.Option(None, "--yield-stress", min=0.0, help="--model "
                                              "squeeze_flow: τ_y (Pa); default: Carbopol's 42"),
    layers: str = typer.Option("volume", "--layers", help="--model pcdem: where the spheres' "
                               "paste layers end, as `pcdem diagnose shyshko --layers` (the "
                               "data are the law on that mapping)"),
) -> None:
    """Two-sphere test (paper §5) data: CSV, recipe and plot.

    By default from the independent squeeze-flow model; with ``--model pcdem`` or
    ``--effect`` from pcdem's own law with chosen effects hidden in it (what the diagnosis is
    tested on), on the same separation histories."""
    from ..analysis.two_sphere_plot import plot_two_sphere
    from ..calibrate.two_sphere_setup import TwoSphereSetup, two_sphere_layers
    from ..errors import UserError
    from ..io.two_sphere_csv import write_two_sphere
    from ..synth.shyshko_reference import ReferenceRecipe, make_reference

    check_output_dir(out, free_bytes=TABLES_FREE_BYTES)
    if model not in ("squeeze_flow", "pcdem"):
        raise UserError(f"--model {model!r}: allowed squeeze_flow, pcdem")
    own_law = bool(effect) or model == "pcdem"
    if meniscus > 0.0 and own_law:
        raise UserError("--meniscus is the squeeze-flow model's; with --model pcdem use "
                        "--effect capillary=GAMMA")
    liquid = {k: v for k, v in (("flow_index", flow_index), ("viscosity_Pa_s", consistency),
                                ("yield_stress_Pa", yield_stress))
              if v is not None and not (k == "flow_index" and v == 1.0)}
    if liquid and own_law:
        raise UserError("--flow-index, --consistency and --yield-stress are the squeeze-flow "
                        "model's; with --model pcdem use --effect herschel_bulkley.FIELD=VALUE")
    setup = TwoSphereSetup(layers=two_sphere_layers(layers))
    if setup.layers != "volume" and not own_law:
        raise UserError("--layers is pcdem's mapping of the test; the squeeze-flow model has "
                        "none (use it with --model pcdem or --effect)")
    if own_law:
        from ..synth.two_sphere_model import ModelRecipe, make_model_data, parse_effects

        recipe = ModelRecipe(effects=parse_effects(effect), noise_fraction=noise, seed=seed)
        data = make_model_data(recipe, make_reference(ReferenceRecipe()), setup)
        meta = {"model": "pcdem", "recipe": recipe.describe(), "setup": setup.describe(),
                "versions": versions()}
        title = "pcdem model" + (f" + {', '.join(recipe.effects)}" if recipe.effects else "")
    else:
        reference = ReferenceRecipe(seed=seed, surface_tension_N_per_m=meniscus, **liquid)
        data = make_reference(reference)
        meta = {"model": "squeeze_flow", "recipe": reference.describe(), "versions": versions()}
        extras = ([f"n = {flow_index:g}, k = {reference.viscosity_Pa_s:g} Pa·sⁿ, "
                   f"τ_y = {reference.yield_stress_Pa:g} Pa"] if liquid else []) + (
            [f"meniscus γ = {meniscus:g} N/m"] if meniscus > 0.0 else [])
        title = "Reference two-sphere data (squeeze flow)" + (
            "\n" + ", ".join(extras) if extras else "")
    out.mkdir(parents=True, exist_ok=True)
    write_two_sphere(data, out / "shyshko_reference.csv")
    (out / "recipe.json").write_text(json.dumps(meta, indent=2), encoding="utf-8")
    plot_two_sphere(data, out / "shyshko_reference.png", title)
    typer.echo(f"wrote {out}/shyshko_reference.csv, recipe.json, shyshko_reference.png")


@synth_app.command("compaction")
def compaction(
    config: Path = typer.Option(..., "--config", help="mix config (YAML)"),
    out: Path = typer.Option(Path("results/synth_compaction"), "--out", help="output folder"),
    effect: list[str] = typer.Option([], "--effect", help="NAME=VALUE (its first parameter) or "
                                     "NAME.FIELD=VALUE, repeatable; none: the model as it is"),
    specimens: int = typer.Option(4, "--specimens", min=1, max=100),
    first_seed: int = typer.Option(1001, "--first-seed", help="seed of the first specimen "
                                   "(keep clear of the seeds a diagnosis simulates)"),
    noise: float = typer.Option(0.0, "--noise", min=0.0, help="measurement noise s.d. of "
                                "ln(stress) per sample (0.02: about 2 %)"),
    workers: int | None = typer.Option(None, "--workers", min=1),
) -> None:
    """Compaction curves of pcdem specimens with chosen effects hidden in them, one processed
    CSV (strain, stress_MPa) per specimen, as ``--measured`` folders are read."""
    from ..analysis.compaction_plot import plot_compaction
    from ..analysis.envelope import ensemble
    from ..config import load_config
    from ..synth.compaction_model import CompactionRecipe, make_compaction_data, write_processed
    from ..synth.two_sphere_model import parse_effects

    check_output_dir(out, free_bytes=TABLES_FREE_BYTES)
    cfg = load_config(config)
    recipe = CompactionRecipe(parse_effects(effect), specimens, first_seed, noise)
    curves = make_compaction_data(cfg, recipe, workers)
    out.mkdir(parents=True, exist_ok=True)
    for seed, c in zip(recipe.seeds, curves, strict=True):
        write_processed(c, out / f"specimen_{seed}.csv")
    meta = {"config": str(config), "mix": cfg.name, "recipe": recipe.describe(),
            "versions": versions()}
    (out / "recipe.json").write_text(json.dumps(meta, indent=2), encoding="utf-8")
    hidden = ", ".join(recipe.effects) or "no effect"
    plot_compaction(out / "synthetic.png", f"{cfg.name}: pcdem + {hidden} (synthetic)",
                    ensemble(curves))
    typer.echo(f"wrote {len(curves)} specimens to {out}/ (specimen_<seed>.csv, recipe.json, "
               "synthetic.png)")
