"""Files of a specimen-level diagnosis: ``diagnosis.json``, the mix config with the named effect
on, tables, the residual map, the candidate ranking, the curves before and after, ``report.md``.
"""

import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import yaml  # noqa: E402

from ..io.json_files import write_json  # noqa: E402
from ..io.tables import write_csv  # noqa: E402
from ..provenance import versions  # noqa: E402
from ..units import MPA  # noqa: E402
from . import compaction_map as cmap  # noqa: E402
from . import select  # noqa: E402
from .compaction import CompactionDiagnosis  # noqa: E402
from .outputs import candidate_table, plot_candidates  # noqa: E402

GAP_LABEL = "held-out gap: rms of ln(measured / model stress)"


def write_compaction_diagnosis(d: CompactionDiagnosis, out: Path, config_path: str,
                               measured_label: str) -> list[str]:
    out.mkdir(parents=True, exist_ok=True)
    write_json(out / "diagnosis.json", summary(d, config_path, measured_label))
    (out / "diagnosed_config.yaml").write_text(config_yaml(d, config_path), encoding="utf-8")
    write_csv(out / "candidates.csv", [{**{k: r[k] for k in select.CANDIDATE_KEYS},
                                        "params": json.dumps(r["params"])}
                                       for r in d.candidates])
    write_csv(out / "disagreement.csv", d.disagreement_rows)
    plot_residual_map(d, out / "residual_map.png")
    plot_candidates(d, out / "candidates.png", GAP_LABEL)
    plot_curves(d, out / "curves.png")
    (out / "report.md").write_text(report(d, config_path, measured_label), encoding="utf-8")
    return ["diagnosis.json", "diagnosed_config.yaml", "candidates.csv", "disagreement.csv",
            "residual_map.png", "candidates.png", "curves.png", "report.md"]


def summary(d: CompactionDiagnosis, config_path: str, measured_label: str) -> dict:
    return {
        "config": config_path,
        "measured": measured_label,
        "experiment": "compaction",
        "mix": d.mix,
        "measured_fit": [m.name for m in d.measured_fit],
        "measured_heldout": [m.name for m in d.measured_heldout],
        "seeds_fit": d.seeds_fit,
        "seeds_heldout": d.seeds_heldout,
        "strain_range": [0.0, float(d.grid[-1])],
        "stated_error": d.stated_error,
        "noise": d.noise,
        "disagreements": d.disagreements,
        "candidates": [{k: r[k] for k in select.CANDIDATE_KEYS} for r in d.candidates],
        "named_effects": d.named_effects,
        "named_effect": d.named_effect,
        "rounds": [[{k: r[k] for k in select.CANDIDATE_KEYS} for r in rows]
                   for rows in d.rounds],
        "gap_before": d.gap_before,
        "gap_after": d.gap_after,
        "stopped": d.stopped,
        "simulated_specimens": d.simulated_specimens,
        "cost": d.cost,
        "failures": d.failures,
        "rules": {"min_score_drop": select.MIN_BIC_DROP,
                  "max_heldout_ratio": select.MAX_HELDOUT_RATIO,
                  "min_gap_over_noise": select.MIN_GAP_OVER_NOISE,
                  "stretch_mean_over_noise": cmap.MEAN_SE,
                  "stretch_same_sign_share": cmap.SAME_SIGN},
        "versions": versions(),
    }


def config_yaml(d: CompactionDiagnosis, config_path: str) -> str:
    """A mix config extending the diagnosed one with the named effects on (nothing else)."""
    names = ", ".join(s["effect"] for s in d.named_effects)
    head = (f"# {d.mix} with the effects named by 'pcdem diagnose compaction' "
            f"({names or 'none named: the config as it was'})\n")
    body = {"extends": str(Path(config_path).resolve())}
    if d.named_effects:
        body["contact"] = {"effects": {s["effect"]: s["params"] for s in d.named_effects}}
    return head + yaml.safe_dump(body, sort_keys=False)


def plot_residual_map(d: CompactionDiagnosis, path: Path) -> None:
    fig, ax = plt.subplots(figsize=(6.4, 3.6), constrained_layout=True)
    res = d.base_fit
    ax.fill_between(res.strain, -cmap.MEAN_SE * res.noise, cmap.MEAN_SE * res.noise,
                    color="0.85", lw=0, label=f"noise ± {cmap.MEAN_SE:g} s.e.")
    ax.plot(res.strain, res.value, color="C3", lw=1.5, label="model as configured (fit half)")
    ax.plot(d.base_heldout.strain, d.base_heldout.value, color="C3", lw=1, ls="--",
            label="model as configured (held out)")
    for name, _, (low, high) in cmap.stretches(res.strain):
        ax.axvline(high, color="k", lw=0.4)
        ax.text(0.5 * (low + high), 0.98, name, transform=ax.get_xaxis_transform(),
                ha="center", va="top", fontsize=7)
    ax.axhline(0.0, color="k", lw=0.5)
    ax.set_xlabel("strain")
    ax.set_ylabel("ln(measured / model stress),\nread across the curve in the rise")
    ax.set_title(f"{d.mix}: where the model misses (above 0: model too soft)", fontsize=9)
    ax.legend(fontsize=7, loc="lower left")
    fig.savefig(path, dpi=150)
    plt.close(fig)


def _geometric_mean(curves, grid) -> np.ndarray:
    return np.exp(cmap.log_ensemble(curves, grid).mean)


def plot_curves(d: CompactionDiagnosis, path: Path) -> None:
    fig, axes = plt.subplots(1, 2, figsize=(10.0, 4.0), sharey=True, constrained_layout=True)
    grid = d.grid
    for ax, half, measured in zip(axes, ("fit", "heldout"), (d.measured_fit,
                                                            d.measured_heldout), strict=True):
        for k, m in enumerate(measured):
            ax.plot(m.curve.strain, m.curve.stress_Pa / MPA, color="0.6", lw=0.8,
                    label="measured specimens" if k == 0 else None)
        before = _geometric_mean(d.curves[None][half], grid)
        ax.plot(grid, before / MPA, color="C3", lw=1.6, label="model as configured")
        if d.named_effects:
            after = _geometric_mean(d.curves["final"][half], grid)
            ax.plot(grid, after / MPA, color="C2", lw=1.6,
                    label="+ " + " + ".join(s["effect"] for s in d.named_effects))
        seeds = d.seeds_fit if half == "fit" else d.seeds_heldout
        ax.set_title(f"{'fit' if half == 'fit' else 'held-out'} half (seeds "
                     f"{seeds[0]}-{seeds[-1]}, geometric mean)", fontsize=9)
        ax.set_yscale("log")
        ax.set_xlabel("strain")
        ax.grid(True, alpha=0.3, which="both")
        ax.legend(fontsize=7, loc="upper left")
    axes[0].set_ylabel("stress (MPa)")
    fig.savefig(path, dpi=150)
    plt.close(fig)


def report(d: CompactionDiagnosis, config_path: str, measured_label: str) -> str:
    lines = [
        f"# Diagnosis of {d.mix} on its compaction curves", "",
        f"Config: `{config_path}`. Measured: {measured_label}; fitted on "
        f"{', '.join(m.name for m in d.measured_fit)} with simulated seeds "
        f"{d.seeds_fit[0]}-{d.seeds_fit[-1]}, judged on "
        f"{', '.join(m.name for m in d.measured_heldout)} with seeds "
        f"{d.seeds_heldout[0]}-{d.seeds_heldout[-1]} ({d.simulated_specimens} simulated "
        f"specimens in all). Compared: ln(stress) on strains 0-{d.grid[-1]:.3f}; noise from "
        + ("the specimen scatter" if d.stated_error is None else
           f"a stated measurement error of {100 * d.stated_error:g} %")
        + f" ({d.noise:.3f} in ln(stress)).", "",
        "## Where the model misses", "",
    ]
    lines += [f"- {x['description']}" for x in d.disagreements] or ["- nowhere beyond the "
                                                                     "noise"]
    lines += ["", "![residual map](residual_map.png)", "", "## Candidate effects", "",
              candidate_table(d.candidates, 3, "Δ score (fit)") if d.candidates
              else "(no candidate ran)",
              "Gap: rms over the strain grid of ln(measured / model stress). Score: "
              "χ² + k·ln(n) with the noise above and n the independent strain points "
              f"(every {cmap.DECORRELATION_STRAIN:g}). A candidate is named only if its score "
              f"drops by more than {select.MIN_BIC_DROP:g}, its held-out gap is at most "
              f"{select.MAX_HELDOUT_RATIO:g} of the model's as configured, and that gap "
              f"exceeds {select.MIN_GAP_OVER_NOISE:g} × the noise.", "",
              "![candidates](candidates.png)", "", "## Effects named, one by one", ""]
    for k, step in enumerate(d.named_effects, 1):
        left = "; ".join(step["misses_after"]) or "nowhere beyond the noise"
        values = ", ".join(f"{n} = {v:.3g}" for n, v in step["params"].items())
        lines.append(f"{k}. **{step['effect']}** ({values}): held-out gap "
                     f"{step['gap_heldout_before']:.3f}"
                     f" → {step['gap_heldout_after']:.3f}, Δ score {step['delta_bic']:.1f}. "
                     f"Still missed after it: {left}.")
    last = d.rounds[-1] if d.rounds else []
    why = d.stopped or ("; ".join(f"{r['effect']}: {r['decision']}" for r in last) if last
                        else "no candidate left")
    if d.named_effects:
        lines += ["", f"Stopped ({why}). Held-out gap {d.gap_before:.3f} → {d.gap_after:.3f} "
                  f"(noise {d.noise:.3f}). `diagnosed_config.yaml` extends the config with the "
                  "effects on."]
    else:
        lines.append(("No candidate explains the gap"
                      if select.gap_to_explain(d.gap_before, d.noise) else
                      "The model fits within the noise: no effect is needed")
                     + f" (held-out gap {d.gap_before:.3f}, noise {d.noise:.3f}).")
    if d.cost:
        lines += ["", "## Cost", "", cost_line(d.cost)]
    if d.failures:
        lines += ["", "Trials the numerics could not follow (left out of the fit):", ""]
        lines += [f"- {m}" for m in d.failures]
    lines += ["", "![curves](curves.png)", ""]
    return "\n".join(lines)


def cost_line(cost: dict) -> str:
    """The estimates made before the diagnosis ran and after its first batch, beside the
    time it took."""
    kept = (f", {cost['read_back_specimens']} of them read back from an earlier attempt"
            if cost["read_back_specimens"] else "")
    after = cost.get("estimated_after_first_batch_s")
    first = cost.get("measured_first_round_s")
    return (f"First round, estimated before it ran: {cost['estimated_s'] / 60:.1f} min "
            f"(~{cost['estimated_first_round_specimens']} specimens on {cost['workers']} "
            f"process(es), each trial priced at its own time step, at "
            f"{cost['estimate_basis']})"
            + (f"; after the model's specimens, at this machine's measured rate: "
               f"{after / 60:.1f} min" if after is not None else "")
            + (f"; measured: {first / 60:.1f} min" if first is not None else "")
            + f". All rounds: {cost['measured_s'] / 60:.1f} min, "
            f"{cost['simulated_specimens']} specimens{kept}; this machine ran "
            f"{cost['seconds_per_predicted_second']:.2f} s per predicted second.")
