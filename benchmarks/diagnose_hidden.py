"""The contact-level diagnosis on data with a hidden effect, two together, none, and on the
independent reference: which effects it names (in order), the held-out gap before and after,
the fitted values, R² per speed, and the time it takes.

Usage (from the repository root): PYTHONPATH=. python benchmarks/diagnose_hidden.py [--starts 12]
       [--seed 3] [--only TEXT] [--layers volume|rupture]  (--only: the cases whose label
       contains TEXT; --layers: the two-sphere mapping, calibrate/two_sphere_setup.py)

The hidden-effect data are pcdem's own Burger law (Table 2, K = 1) with one effect on, through
the reference's separation histories, with 1 % noise (``pcdem synth shyshko --effect``); the
effect sizes are those of tests/diagnose/test_shyshko_diagnosis.py. The reference with a
meniscus (``pcdem synth shyshko --meniscus``) is independent data too: the meniscus is the
squeeze-flow model's own, not pcdem's ``capillary`` effect.
"""

import argparse
import time

from pcdem_cli.calibrate.two_sphere_setup import LAYERS, TwoSphereSetup
from pcdem_cli.diagnose.shyshko import diagnose_shyshko
from pcdem_cli.synth.shyshko_reference import ReferenceRecipe, make_reference
from pcdem_cli.synth.two_sphere_model import ModelRecipe, make_model_data
from tests.diagnose.test_shyshko_diagnosis import HIDDEN

MENISCI = (0.03, 0.05, 0.065)  # γ cos θ (N/m) of the meniscus hidden in the independent reference
#: liquids of the independent reference other than its Bingham Carbopol: (label, recipe fields)
LIQUIDS = (
    ("power law n = 0.45", {"flow_index": 0.45, "viscosity_Pa_s": 40.0, "yield_stress_Pa": 0.0}),
    ("power law n = 0.7", {"flow_index": 0.7, "viscosity_Pa_s": 18.0, "yield_stress_Pa": 0.0}),
    ("Newtonian", {"yield_stress_Pa": 0.0}),
)


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--starts", type=int, default=12)
    parser.add_argument("--seed", type=int, default=3)
    parser.add_argument("--only", default="", help="only the cases whose label contains it")
    parser.add_argument("--workers", type=int, default=None, help="processes (default: cores)")
    parser.add_argument("--layers", choices=LAYERS, default=LAYERS[0],
                        help="where the two-sphere mapping's layers end")
    args = parser.parse_args()
    setup = TwoSphereSetup(layers=args.layers)
    reference = make_reference(ReferenceRecipe())
    cases = {f"{name} hidden": ("model", {name: fields}) for name, fields in HIDDEN.items()}
    cases["lubrication + capillary hidden"] = ("model", {e: HIDDEN[e] for e in ("lubrication",
                                                                                 "capillary")})
    cases["nothing hidden (null)"] = ("model", {})
    cases["squeeze-flow reference"] = ("reference", {})
    for gamma in MENISCI:
        cases[f"squeeze-flow reference + meniscus γ = {gamma} N/m"] = (
            "reference", {"surface_tension_N_per_m": gamma})
    for label, fields in LIQUIDS:
        cases[f"squeeze-flow {label}"] = ("reference", fields)
    print("| data | named, in order | held-out gap before → after | noise | fitted | "
          "lowest R² before → after | time (s) |")
    print("|---|---|---|---|---|---|---|")
    for label, case in cases.items():
        if args.only in label:
            run_case(label, data_for(case, reference, args.seed, setup), args.starts,
                     args.workers, setup=setup)


def data_for(case, reference, seed, setup=TwoSphereSetup()):
    """pcdem's own law with the effects on, on the mapping the diagnosis uses (``setup``), or
    the reference (with its recipe's fields)."""
    kind, value = case
    if kind == "model":
        return make_model_data(ModelRecipe(effects=value, seed=seed), reference, setup)
    return make_reference(ReferenceRecipe(**value)) if value else reference


def run_case(label, data, starts, workers=None, candidates=None, setup=TwoSphereSetup()):
    """One row of the matrix."""
    started = time.perf_counter()
    d = diagnose_shyshko(data, starts=starts, workers=workers, candidates=candidates,
                         setup=setup)
    wall = time.perf_counter() - started
    fitted = "; ".join(", ".join(f"{k} = {v:.3g}" for k, v in fields.items()
                                 if k not in setup.held_fields)
                       for fields in d.final.effects.values())
    names = " → ".join(s["effect"] + (" (guard)" if "guard" in s else "")
                       + "".join(f" (drops {n['effect']})" for n in s.get("dropped", []))
                       for s in d.named_effects) or "none"
    r2 = f"{min(d.r2['no effect'].values()):.3f} → {min(d.r2['final'].values()):.3f}"
    print(f"| {label} | {names} | {d.gap_before:.4f} → {d.gap_after:.4f} | {d.noise:.4f} "
          f"| {fitted} | {r2} | {wall:.0f} |", flush=True)


if __name__ == "__main__":
    main()
