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


FIG9_FILE, RECOVERY_FILE = "laws_fig9.png", "laws_kv_vs_burger.png"
#: the recovery test: 1 mN held for T_REMOVED_S, then removed, to T_END_S
FORCE_N, T_REMOVED_S, T_END_S, DT_S = 1.0e-3, 2.0, 8.0, 2.0e-3


def fig9(out: Path) -> Path:
    """Fig. 9 setting (α = 0, ψ = 0.5, β = 0.8): press-speed loading, then fast separation."""
    cfg = ContactConfig(scaling_K=K_PRINTED, burger={"alpha": 0.0, "psi": 0.5, "beta": 0.8})
    t, u = linear_ramps([(0.0, 0.0), (1.2, 0.4e-3), (1.3, -0.1e-3)], 1.0e-4)
    rec = run_overlap_history(cfg, PAIR, t, u)
    path = out / FIG9_FILE
    plot_contact(rec, path, "Burger law, α = 0, ψ = 0.5, β = 0.8 (paper Fig. 9)")
    return path


def recovery_records() -> dict:
    """§4.3.1's test: a force held, then removed; Kelvin-Voigt beside the Burger law."""
    t = np.arange(0.0, T_END_S + 1e-9, DT_S)
    f = np.where(t <= T_REMOVED_S, FORCE_N, 0.0)
    return {
        "Kelvin-Voigt": run_force_history(
            ContactConfig(scaling_K=K_PRINTED, law="kelvin_voigt"), PAIR, t, f),
        "Burger, α = 0.3": run_force_history(
            ContactConfig(scaling_K=K_PRINTED, burger={"alpha": 0.3}), PAIR, t, f),
        "Burger, α = 0 (Table 2)": run_force_history(ContactConfig(scaling_K=K_PRINTED),
                                                     PAIR, t, f),
    }


def recovery(out: Path, records: dict | None = None) -> Path:
    path = out / RECOVERY_FILE
    plot_recovery(records or recovery_records(), T_REMOVED_S, path)
    return path


def main(argv: list[str]) -> None:
    out = Path(argv[0] if argv else "docs/figures")
    out.mkdir(parents=True, exist_ok=True)
    fig9(out)
    recovery(out)


if __name__ == "__main__":
    main(sys.argv[1:])
