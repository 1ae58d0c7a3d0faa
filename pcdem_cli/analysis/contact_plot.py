"""Figures of single-contact responses: the Fig. 9 layout and the Kelvin-Voigt/Burger contrast."""

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from ..laws.driver import ContactRecord  # noqa: E402
from ..units import MM  # noqa: E402

MN = 1.0e3  # N → mN


def plot_contact(rec: ContactRecord, path: Path, title: str = "") -> None:
    """Force-overlap (a), force-time (b) and the law's coefficients over time (c): those its
    module declares (``COEFFICIENTS``: the Burger law's four, Kelvin-Voigt's two)."""
    fig, axes = plt.subplots(1, 3, figsize=(13.5, 4.0), constrained_layout=True)
    ax = axes[0]
    ax.plot(rec.overlap_m / MM, rec.force_N * MN, color="C0")
    ax.axhline(0.0, color="0.6", lw=0.8)
    ax.set_xlabel("overlap u (mm)")
    ax.set_ylabel("normal force F (mN)")
    ax.set_title("(a) force-displacement")
    ax = axes[1]
    ax.plot(rec.time_s, rec.force_N * MN, color="C0")
    ax.axhline(0.0, color="0.6", lw=0.8)
    ax.set_xlabel("time t (s)")
    ax.set_ylabel("normal force F (mN)")
    ax.set_title("(b) force over time")
    ax = axes[2]
    for name, values in rec.coefficients.items():
        ax.plot(rec.time_s, values, "--" if name.startswith("eta") else "-",
                label=_coefficient_label(name))
    if rec.coefficients:
        ax.legend(frameon=False)
    ax.set_xlabel("time t (s)")
    ax.set_ylabel("coefficient = $V_u$·K·B")
    ax.set_title("(c) coefficients over time")
    if title:
        fig.suptitle(title)
    fig.savefig(path, dpi=150)
    plt.close(fig)


def _coefficient_label(column: str) -> str:
    """``k_kn_N_per_m`` -> "$k_{kn}$ (N/m)", ``eta_N_s_per_m`` -> "$\\eta$ (N·s/m)"."""
    symbol, _, unit = column.partition("_N_")
    name, _, index = symbol.partition("_")
    tex = r"\eta" if name == "eta" else name
    unit = "N·s/m" if unit == "s_per_m" else "N/m"
    return f"${tex}_{{{index}}}$ ({unit})" if index else f"${tex}$ ({unit})"


def plot_recovery(records: dict[str, ContactRecord], t_removed: float, path: Path) -> None:
    """Overlap under a force held then removed, one line per law (paper §4.3.1)."""
    fig, axes = plt.subplots(1, 2, figsize=(10.5, 4.0), constrained_layout=True)
    for k, (label, rec) in enumerate(records.items()):
        axes[0].plot(rec.time_s, rec.overlap_m / MM, color=f"C{k}", label=label)
        axes[1].plot(rec.time_s, rec.force_N * MN, color=f"C{k}", label=label)
    for ax in axes:
        ax.axvline(t_removed, color="0.6", lw=0.8, ls=":")
        ax.set_xlabel("time t (s)")
        ax.legend(frameon=False)
    axes[0].set_ylabel("overlap u (mm)")
    axes[0].set_title("overlap: load held, then removed")
    axes[1].set_ylabel("imposed normal force F (mN)")
    axes[1].set_title("force history")
    fig.savefig(path, dpi=150)
    plt.close(fig)
