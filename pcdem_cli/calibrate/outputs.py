"""Files of a two-sphere calibration: JSON, the YAML block to extend from, tables, plots, report."""

import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import yaml  # noqa: E402

from ..analysis.panel_grid import panel_grid  # noqa: E402
from ..io.json_files import write_json
from ..io.tables import markdown, write_csv  # noqa: E402
from ..provenance import versions  # noqa: E402
from ..units import MM  # noqa: E402
from .burger_fit import NAMES  # noqa: E402
from .shyshko import PAPER_R2, TABLE2, Calibration, branch_gaps  # noqa: E402

MILLI = 1.0e3


def write_calibration(cal: Calibration, out: Path, data_label: str) -> None:
    out.mkdir(parents=True, exist_ok=True)
    summary = _summary(cal, data_label)
    write_json(out / "calibration.json", summary)
    (out / "calibrated.yaml").write_text(_calibrated_yaml(cal, data_label), encoding="utf-8")
    params, r2, gaps = _param_rows(cal), _r2_rows(cal), branch_gaps(cal)
    for name, rows in (("params", params), ("r2", r2), ("branch_gaps", gaps)):
        write_csv(out / f"{name}.csv", rows)
    _plot_curves(cal, out / "curves.png")
    _plot_r2(cal, out / "r2.png")
    (out / "report.md").write_text(_report(cal, data_label, params, r2, gaps), encoding="utf-8")


def _finite(x: float) -> float | None:
    return x if math.isfinite(x) else None  # JSON has no infinity: null = not determined


def _summary(cal: Calibration, data_label: str) -> dict:
    fit = cal.fit
    return {
        "params": fit.params,
        "std_error": {k: _finite(v) for k, v in fit.std_error.items()},
        "at_bound": list(fit.at_bound),
        "r2": {f"{s:g}": v for s, v in cal.r2.items()},
        "r2_table2": {f"{s:g}": v for s, v in cal.r2_table2.items()},
        "fit_speed_mm_per_min": cal.fit_speed,
        "data": data_label,
        "paper_r2": {f"{s:g}": v for s, v in PAPER_R2.items()},
        "paper_params": TABLE2,
        "starts": fit.starts,
        "starts_at_best": fit.starts_at_best,
        "mapping": cal.setup.describe(),
        **_with_effects(cal),
        "versions": versions(),
    }


def _with_effects(cal: Calibration) -> dict:
    w = cal.with_effects
    if w is None:
        return {}
    return {"effects_file": w.source, "effects": w.effects, "effects_refitted": w.refitted,
            "burger_with_effects": w.burger,
            "r2_with_effects": {f"{s:g}": v for s, v in w.r2.items()}}


def _calibrated_yaml(cal: Calibration, data_label: str) -> str:
    lines = [
        f"# Burger-law parameters fitted by 'pcdem calibrate shyshko' on {data_label}",
        f"# at {cal.fit_speed:g} mm/min (R2 {cal.r2[cal.fit_speed]:.4f}). They are absolute values",
        "# for the calibration fluid (K = 1). For a mix, extend this file after the mix's base and",
        "# keep contact.scaling_K for the paste (the paper uses K = 1000, section 6.2):",
        "#   extends: [base/glass.yaml, path/to/calibrated.yaml]",
    ]
    undetermined = [n for n, e in cal.fit.std_error.items() if not math.isfinite(e)]
    if undetermined:
        lines.append(f"# Not determined by the data (kept from the fit): {', '.join(undetermined)}")
    block = {"contact": {"burger": {n: float(f"{cal.fit.params[n]:.6g}") for n in NAMES}}}
    return "\n".join(lines) + "\n" + yaml.safe_dump(block, sort_keys=False)


def _param_rows(cal: Calibration) -> list[dict]:
    return [
        {
            "parameter": n,
            "fitted": cal.fit.params[n],
            "std_error": cal.fit.std_error[n] if math.isfinite(cal.fit.std_error[n]) else "n/d",
            "table2": TABLE2[n],
            "fitted_over_table2": cal.fit.params[n] / TABLE2[n] if TABLE2[n] else "",
        }
        for n in NAMES
    ]


def _r2_rows(cal: Calibration) -> list[dict]:
    return [
        {
            "speed_mm_per_min": s,
            "role": "fit" if s == cal.fit_speed else "validation",
            "r2_fitted": cal.r2[s],
            "r2_table2_params": cal.r2_table2[s],
            **({} if cal.with_effects is None else {"r2_with_effects": cal.with_effects.r2[s]}),
            "r2_paper": PAPER_R2.get(s, ""),
        }
        for s in cal.data.speeds()
    ]


def _plot_curves(cal: Calibration, path: Path) -> None:
    speeds = cal.data.speeds()
    fig, axes = panel_grid(len(speeds), 4.2, 3.3)
    for ax, speed in zip(axes, speeds, strict=True):
        c = cal.data.curves[speed]
        s = c.separation_m / MM
        ax.plot(s, MILLI * c.force_N, ".", ms=2.5, color="0.45", label="measured")
        ax.plot(s, MILLI * cal.model[speed], "-", color="C0", lw=1.4, label="fitted law")
        ax.plot(s, MILLI * cal.model_table2[speed], "--", color="C3", lw=1.0, label="Table 2")
        if cal.with_effects is not None:
            ax.plot(s, MILLI * cal.with_effects.model[speed], "-", color="C2", lw=1.2,
                    label=f"law + {' + '.join(cal.with_effects.effects)} "
                    f"(R² {cal.with_effects.r2[speed]:.3f})")
        role = "fit" if speed == cal.fit_speed else "prediction"
        ax.set_title(f"{speed:g} mm/min ({role}), R² = {cal.r2[speed]:.3f}", fontsize=9)
        ax.set_xlabel("separation (mm)")
        ax.set_ylabel("force (mN)")
        ax.axhline(0.0, color="0.7", lw=0.6)
        ax.grid(True, alpha=0.3)
    axes[0].legend(fontsize=7)
    fig.savefig(path, dpi=150)
    plt.close(fig)


def _plot_r2(cal: Calibration, path: Path) -> None:
    speeds = cal.data.speeds()
    x = range(len(speeds))
    fig, ax = plt.subplots(figsize=(6.0, 3.6), constrained_layout=True)
    width = 0.27
    ax.bar([i - width for i in x], [cal.r2[s] for s in speeds], width, label="pcdem fit")
    ax.bar(list(x), [cal.r2_table2[s] for s in speeds], width, label="Table 2 params")
    ax.bar([i + width for i in x], [PAPER_R2.get(s, math.nan) for s in speeds], width,
           label="paper (its data)")  # fmt: skip
    if cal.with_effects is not None:
        ax.plot(list(x), [cal.with_effects.r2[s] for s in speeds], "o", color="C2",
                label="law + named effects")
    ax.set_xticks(list(x), [f"{s:g}" for s in speeds])
    ax.set_xlabel("speed (mm/min)")
    ax.set_ylabel("R² at equal displacements")
    ax.set_ylim(min(0.0, *[cal.r2_table2[s] for s in speeds]), 1.0)
    ax.axhline(0.0, color="0.5", lw=0.6)
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    fig.savefig(path, dpi=150)
    plt.close(fig)


def _report(cal: Calibration, data_label: str, params, r2, gaps) -> str:
    fit = cal.fit
    worst = sorted(gaps, key=lambda g: -g["rms_gap_of_peak"])[:3]
    lines = [
        "# Two-sphere calibration of the Burger law",
        "",
        f"Data: {data_label}. Fitted on {cal.fit_speed:g} mm/min, the other speeds predicted "
        "with the same parameters (paper §5).",
        f"Mapping: {cal.setup.describe()['overlap']}, paste layer "
        f"{cal.setup.paste_thickness_m / MM:.3f} mm on {cal.setup.core_radius_m / MM:g} mm cores "
        "(it holds the bridge volume at core contact); a preparation stage loads the contact "
        "to core contact before the measured separation.",
        f"Multi-start fit: {fit.starts} starts, {fit.starts_at_best} within 1 % of the best cost.",
        "",
        "## R² per speed",
        "",
        markdown(r2, {"r2_fitted": ".4f", "r2_table2_params": ".4f", "r2_with_effects": ".4f"}),
        *_effects_lines(cal),
        "## Parameters",
        "",
        markdown(params, {"fitted": ".4g", "table2": ".4g", "fitted_over_table2": ".3g"}),
        "`n/d`: not determined by this data (the fit is insensitive to it).",
        "",
        "## Where the model misses",
        "",
    ]
    target = 0.975
    if cal.r2[cal.fit_speed] < target:
        lines.append(
            f"The fit itself reaches R² = {cal.r2[cal.fit_speed]:.3f} at {cal.fit_speed:g} mm/min, "
            f"short of the paper's {target}: the law's shape, not the parameters, limits it."
        )
    for g in worst:
        lines.append(
            f"- {g['branch']} branch, {g['region']}, {g['speed_mm_per_min']:g} mm/min: the "
            f"measured force is {g['measured_vs_model']} than the model's "
            f"(rms gap {g['rms_gap_of_peak']:.1%} of the measured peak)."
        )
    lines += [
        "",
        "Table 2's own parameters, run through the same protocol, give the R² in the table "
        "above: they were fitted to Shyshko's measurements, not to these data.",
        "",
        "![curves](curves.png)",
        "",
        "![R2](r2.png)",
        "",
    ]
    return "\n".join(lines)


def _effects_lines(cal: Calibration) -> list[str]:
    w = cal.with_effects
    if w is None:
        return []
    values = "; ".join(f"{e}: " + ", ".join(f"{k} = {v:.4g}" for k, v in f.items())
                       for e, f in w.effects.items())
    r2 = ", ".join(f"{s:g}: {v:.3f}" for s, v in w.r2.items())
    how = ("fitted with the law" if w.refitted else
           "held at the file's values, the law refitted with them")
    return ["", f"**With the named effects** ({w.source}), {how} on "
            f"{cal.fit_speed:g} mm/min: {values}. R² {r2} (column r2_with_effects; lowest "
            f"{min(w.r2.values()):.3f}).", ""]
