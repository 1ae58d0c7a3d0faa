"""The contact-level diagnosis's noise floor: what the held-out gap over the noise estimate is
when the model is the truth, over many noise seeds (``select.MIN_GAP_OVER_NOISE_CONTACT``).

Usage (from the repository root): PYTHONPATH=. python benchmarks/noise_floor.py [--seeds 400]
       [--meniscus 0.0]

For each seed the independent reference (``pcdem synth shyshko``, its recipe with
``--meniscus``) is made with its 1 % noise, and scored against the same recipe without noise:
the gap of the held-out speeds (100, 50, 20 mm/min, the diagnosis's default split) over the
noise the diagnosis estimates from the noisy curves (``disagreement.noise_sigma``). No fit is
involved, so this is the ratio a perfect model would reach: its spread says how far above 1 a
held-out gap must be before it is more than the noise.
"""

import argparse

import numpy as np

from pcdem_cli.diagnose.select import MIN_GAP_OVER_NOISE_CONTACT
from tests.diagnose.test_select import true_model_ratios


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--seeds", type=int, default=400)
    parser.add_argument("--meniscus", type=float, default=0.0, help="γ cos θ (N/m); 0: none")
    args = parser.parse_args()
    r = true_model_ratios(args.seeds, args.meniscus)
    sd = r.std(ddof=1)
    print(f"true model's held-out gap / noise over {r.size} seeds: mean {r.mean():.3f}, "
          f"s.d. {sd:.3f}, min {r.min():.3f}, max {r.max():.3f}, 99th percentile "
          f"{np.percentile(r, 99):.3f}; floor {MIN_GAP_OVER_NOISE_CONTACT:g} = mean + "
          f"{(MIN_GAP_OVER_NOISE_CONTACT - r.mean()) / sd:.1f} s.d.")


if __name__ == "__main__":
    main()
