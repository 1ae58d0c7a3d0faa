"""The figures of docs/laws.md: ``python -m pcdem_cli.analysis.law_figures docs/figures``.

The contacts use the paper's printed K = 1000 (Table 3), as the figures always have."""

import sys
from pathlib import Path

import numpy as np

from ..config.contact import ContactConfig
from ..laws.driver import Pair, linear_ramps, run_force_history, run_overlap_history
from .contact_plot import plot_contact, plot_recovery

PAIR = Pair(4.0e-3, 0.3e-3, 4.0e-3, 0.3e-3)  # two 8 mm aggregates, 0.3 mm paste
K_PRINTED = 1000.0  # Table 3


def fig9(out: Path) -> None:
    """Fig. 9 setting (α = 0, ψ = 0.5, β = 0.8): press-speed loading, then fast separation."""
    cfg = ContactConfig(scaling_K=K_PRINTED, burger={"alpha": 0.0, "psi": 0.5, "beta": 0.8})
    t, u = linear_ramps([(0.0, 0.0), (1.2, 0.4e-3), (1.3, -0.1e-3)], 1.0e-4)
    rec = run_overlap_history(cfg, PAIR, t, u)
    plot_contact(rec, out / "laws_fig9.png", "Burger law, α = 0, ψ = 0.5, β = 0.8 (paper Fig. 9)")


def recovery(out: Path) -> None:
    t = np.arange(0.0, 8.0 + 1e-9, 2.0e-3)
    f = np.where(t <= 2.0, 1.0e-3, 0.0)
    records = {
        "Kelvin-Voigt": run_force_history(
            ContactConfig(scaling_K=K_PRINTED, law="kelvin_voigt"), PAIR, t, f),
        "Burger, α = 0.3": run_force_history(
            ContactConfig(scaling_K=K_PRINTED, burger={"alpha": 0.3}), PAIR, t, f),
        "Burger, α = 0 (Table 2)": run_force_history(ContactConfig(scaling_K=K_PRINTED),
                                                     PAIR, t, f),
    }
    plot_recovery(records, 2.0, out / "laws_kv_vs_burger.png")


def main(argv: list[str]) -> None:
    out = Path(argv[0] if argv else "docs/figures")
    out.mkdir(parents=True, exist_ok=True)
    fig9(out)
    recovery(out)


if __name__ == "__main__":
    main(sys.argv[1:])
