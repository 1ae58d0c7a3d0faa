"""The contact-level diagnosis on data with a hidden effect, with none, and on the independent
reference: which effect it names, the held-out gap before and after, and the time it takes.

Usage (from the repository root): PYTHONPATH=. python benchmarks/diagnose_hidden.py [--starts 12]
       [--seed 3]

The hidden-effect data are pcdem's own Burger law (Table 2, K = 1) with one effect on, through
the reference's separation histories, with 1 % noise (``pcdem synth shyshko --effect``); the
effect sizes are those of tests/diagnose/test_shyshko_diagnosis.py.
"""

import argparse
import time

from pcdem_cli.diagnose.shyshko import diagnose_shyshko
from pcdem_cli.synth.shyshko_reference import ReferenceRecipe, make_reference
from pcdem_cli.synth.two_sphere_model import ModelRecipe, make_model_data
from tests.diagnose.test_shyshko_diagnosis import HIDDEN


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--starts", type=int, default=12)
    parser.add_argument("--seed", type=int, default=3)
    args = parser.parse_args()
    reference = make_reference(ReferenceRecipe())
    cases = {f"{name} hidden": {name: fields} for name, fields in HIDDEN.items()}
    cases["nothing hidden (null)"] = {}
    print("| data | named | held-out gap before → after | noise | fitted | time (s) |")
    print("|---|---|---|---|---|---|")
    for label, effects in [*cases.items(), ("squeeze-flow reference", None)]:
        data = reference if effects is None else make_model_data(
            ModelRecipe(effects=effects, seed=args.seed), reference)
        started = time.perf_counter()
        d = diagnose_shyshko(data, starts=args.starts)
        wall = time.perf_counter() - started
        fitted = ("" if d.named_effect is None else ", ".join(
            f"{k} = {v:.3g}" for k, v in d.fits[d.named_effect].effect_fields.items()))
        print(f"| {label} | {d.named_effect or 'none'} | {d.gap_before:.4f} → {d.gap_after:.4f}"
              f" | {d.noise:.4f} | {fitted} | {wall:.0f} |")


if __name__ == "__main__":
    main()
