"""Figures of a sweep: each metric against each axis (mean ± s.d. over the seeds), the mean
stress-strain curves coloured by each axis, and for two grid axes a heat map per metric."""

import csv
import itertools
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib import ticker  # noqa: E402

from ..analysis.panel_grid import panel_grid  # noqa: E402
from .spec import SweepSpec  # noqa: E402


def plot_sweep(out_dir: Path, spec: SweepSpec, per_variant: list[dict],
               variants_dir: Path) -> list[str]:
    """Writes the figures; returns their names."""
    written = []
    for path in spec.axes:
        name = f"metrics_{path}.png"
        plot_metrics(spec, per_variant, path, out_dir / name)
        written.append(name)
        name = f"curves_{path}.png"
        if plot_curves(spec, per_variant, path, variants_dir, out_dir / name):
            written.append(name)
    if spec.mode == "grid" and len(spec.axes) == 2:
        plot_heatmaps(spec, per_variant, out_dir / "heatmap.png")
        written.append("heatmap.png")
    return written


def _numeric(values) -> bool:
    return all(_as_float(v) is not None for v in values)


def _as_float(value):
    try:
        return float(value)
    except (TypeError, ValueError):
        return None


def _log_scale(spec: SweepSpec, path: str, values: list[float]) -> bool:
    axis = spec.axes[path]
    declared = (axis.range or axis.sample)
    if declared is not None:
        return declared.scale == "log"
    return min(values) > 0 and max(values) / min(values) >= 20.0


def _positions(spec, path, rows):
    """x of each row and the tick labels: the value itself, or category index for text."""
    labels = list(dict.fromkeys(r[path] for r in rows))
    if _numeric(labels):
        return [float(r[path]) for r in rows], None
    return [labels.index(r[path]) for r in rows], labels


_UNITS = {"_kg": "kg", "_MPa": "MPa", "_s": "s"}


def _label(metric: str) -> str:
    """'stress_at_strain.0.10' -> 'stress at strain 0.10 (MPa)', 'dt_s' -> 'dt (s)'."""
    if metric.startswith("stress_at_strain."):
        return f"stress at strain {metric.split('.', 1)[1]} (MPa)"
    for suffix, unit in _UNITS.items():
        if metric.endswith(suffix):
            return f"{metric[:-len(suffix)].replace('_', ' ')} ({unit})"
    return metric.replace("_", " ")


def _tick(value) -> str:
    return f"{value:.3g}" if isinstance(value, float) else str(value)


def plot_metrics(spec: SweepSpec, rows: list[dict], path: str, out: Path) -> None:
    metrics = spec.metrics
    fig, axes = panel_grid(len(metrics), 4.2, 3.3)
    others = [p for p in spec.axes if p != path]
    groups = _groups(rows, others) if spec.mode == "grid" else {(): rows}
    for ax, metric in zip(axes, metrics, strict=True):
        for g, (key, mine) in enumerate(groups.items()):
            mine = sorted(mine, key=lambda r: _sort_key(r[path]))
            x, labels = _positions(spec, path, mine)
            y = [np.nan if r[f"{metric}_mean"] is None else r[f"{metric}_mean"] for r in mine]
            err = [0.0 if r[f"{metric}_sd"] is None else r[f"{metric}_sd"] for r in mine]
            label = ", ".join(f"{p} = {v}" for p, v in zip(others, key, strict=False)) or None
            style = "o-" if spec.mode == "grid" else "o"
            ax.errorbar(x, y, yerr=err, fmt=style, color=f"C{g % 10}", capsize=3, ms=4,
                        label=label)
            if labels is not None:
                ax.set_xticks(range(len(labels)), labels, rotation=20)
        if _numeric([r[path] for r in rows]) and _log_scale(
                spec, path, [float(r[path]) for r in rows]):
            ax.set_xscale("log")
            ax.xaxis.set_minor_formatter(ticker.NullFormatter())
        ax.set_xlabel(path)
        ax.set_ylabel(_label(metric))
        ax.grid(alpha=0.3)
    if len(groups) > 1:
        axes[0].legend(fontsize=7)
    fig.suptitle(f"{spec.name or 'sweep'}: metrics against {path} (mean ± s.d. over seeds)")
    fig.savefig(out, dpi=150)
    plt.close(fig)


def _groups(rows, paths) -> dict[tuple, list[dict]]:
    out: dict[tuple, list[dict]] = {}
    for r in rows:
        out.setdefault(tuple(r[p] for p in paths), []).append(r)
    return out


def _sort_key(value):
    number = _as_float(value)
    return (0, number, "") if number is not None else (1, 0.0, str(value))


def read_mean_curve(variant_dir: Path):
    path = variant_dir / "curves.csv"
    if not path.is_file():
        return None
    with path.open(encoding="utf-8") as fh:
        rows = list(csv.DictReader(fh))
    strain = np.array([float(r["strain"]) for r in rows])
    mean = np.array([float(r["mean_MPa"]) for r in rows])
    sd = np.array([float(r["std_MPa"]) for r in rows])
    count = np.array([int(r["specimens"]) for r in rows])
    return strain, mean, sd, count


def plot_curves(spec: SweepSpec, rows: list[dict], path: str, variants_dir: Path,
                out: Path) -> bool:
    """Mean curve of every variant, coloured by the axis value; False if none finished."""
    curves = [(r, read_mean_curve(variants_dir / r["variant"])) for r in rows]
    curves = [(r, c) for r, c in curves if c is not None]
    if not curves:
        return False
    values = [r[path] for r, _ in curves]
    fig, ax = plt.subplots(figsize=(6.4, 4.4), constrained_layout=True)
    if _numeric(values):
        numbers = np.array([float(v) for v in values])
        log = _log_scale(spec, path, list(numbers))
        norm = (matplotlib.colors.LogNorm if log and numbers.min() > 0
                else matplotlib.colors.Normalize)(numbers.min(), max(numbers.max(),
                                                                     numbers.min() * 1.0001))
        cmap = plt.get_cmap("viridis")
        colors = [cmap(norm(v)) for v in numbers]
        fig.colorbar(matplotlib.cm.ScalarMappable(norm=norm, cmap=cmap), ax=ax, label=path)
    else:
        labels = list(dict.fromkeys(values))
        colors = [f"C{labels.index(v) % 10}" for v in values]
        for k, label in enumerate(labels):
            ax.plot([], [], color=f"C{k % 10}", label=label)
        ax.legend(title=path, fontsize=8)
    for (_, (strain, mean, sd, count)), color in zip(curves, colors, strict=True):
        # solid while every specimen of the variant is still loaded; dotted beyond, where the
        # mean is over the specimens that have not reached a stop criterion yet
        every = count == count.max()
        ax.plot(strain[every], mean[every], color=color, lw=1.4)
        ax.plot(strain[~every], mean[~every], color=color, lw=0.8, ls=":")
        ax.fill_between(strain, mean - sd, mean + sd, where=every, color=color, alpha=0.12,
                        lw=0)
    ax.set_xlabel("strain (-)")
    ax.set_ylabel("stress (MPa)")
    ax.grid(alpha=0.3)
    ax.set_title(f"{spec.name or 'sweep'}: mean curve per variant (band ± s.d.; dotted: "
                 "some specimens stopped)", fontsize=9)
    fig.savefig(out, dpi=150)
    plt.close(fig)
    return True


def plot_heatmaps(spec: SweepSpec, rows: list[dict], out: Path) -> None:
    px, py = list(spec.axes)
    xs = sorted(dict.fromkeys(r[px] for r in rows), key=_sort_key)
    ys = sorted(dict.fromkeys(r[py] for r in rows), key=_sort_key)
    metrics = spec.metrics
    fig, axes = panel_grid(len(metrics), 4.4, 3.6)
    for ax, metric in zip(axes, metrics, strict=True):
        grid = np.full((len(ys), len(xs)), np.nan)
        for r in rows:
            if r[f"{metric}_mean"] is not None:
                grid[ys.index(r[py]), xs.index(r[px])] = r[f"{metric}_mean"]
        image = ax.imshow(grid, origin="lower", aspect="auto", cmap="viridis")
        for (i, j) in itertools.product(range(len(ys)), range(len(xs))):
            if np.isfinite(grid[i, j]):
                ax.text(j, i, f"{grid[i, j]:.3g}", ha="center", va="center", fontsize=7,
                        color="white")
        ax.set_xticks(range(len(xs)), [_tick(x) for x in xs], rotation=20, fontsize=7)
        ax.set_yticks(range(len(ys)), [_tick(y) for y in ys], fontsize=7)
        ax.set_xlabel(px)
        ax.set_ylabel(py)
        fig.colorbar(image, ax=ax, label=_label(metric))
    fig.suptitle(f"{spec.name or 'sweep'}: mean over seeds")
    fig.savefig(out, dpi=150)
    plt.close(fig)
