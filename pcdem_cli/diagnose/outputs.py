"""Files of a diagnosis: ``diagnosis.json``, the contact config with the named effects on,
tables, the residual map, the candidate ranking, the curves before and after, ``report.md``."""

import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import yaml  # noqa: E402

from ..analysis.panel_grid import panel_grid  # noqa: E402
from ..io.json_files import write_json
from ..io.tables import markdown, write_csv  # noqa: E402
from ..provenance import versions  # noqa: E402
from ..units import MM  # noqa: E402
from . import select  # noqa: E402
from .shyshko import Diagnosis  # noqa: E402

MICRO = 1e6


def write_diagnosis(d: Diagnosis, out: Path, data_label: str) -> list[str]:
    out.mkdir(parents=True, exist_ok=True)
    write_json(out / "diagnosis.json", summary(d, data_label))
    (out / "diagnosed_contact.yaml").write_text(contact_yaml(d, data_label), encoding="utf-8")
    write_csv(out / "candidates.csv", _candidate_rows(d))
    write_csv(out / "named_effects.csv", _step_rows(d))
    write_csv(out / "disagreement.csv", d.disagreement_rows)
    plot_residual_map(d, out / "residual_map.png")
    plot_candidates(d, out / "candidates.png")
    plot_curves(d, out / "curves.png")
    (out / "report.md").write_text(report(d, data_label), encoding="utf-8")
    return ["diagnosis.json", "diagnosed_contact.yaml", "candidates.csv", "named_effects.csv",
            "disagreement.csv",
            "residual_map.png", "candidates.png", "curves.png", "report.md"]


def summary(d: Diagnosis, data_label: str) -> dict:
    return {
        "data": data_label,
        "experiment": "two_sphere",
        "fit_speeds_mm_per_min": d.fit_speeds,
        "heldout_speeds_mm_per_min": d.heldout_speeds,
        "noise_of_peak": d.noise,
        "disagreements": d.disagreements,
        "candidates": [{k: r[k] for k in select.CANDIDATE_KEYS} for r in d.candidates],
        "named_effects": d.named_effects,
        "named_effect": d.named_effect,
        "gap_before": d.gap_before,
        "gap_after": d.gap_after,
        "r2_before": _by_speed(d.r2["no effect"]),
        "r2_after": _by_speed(d.r2["final"]),
        "r2": {name: _by_speed(by_speed) for name, by_speed in d.r2.items()},
        "rounds": [[{k: r[k] for k in select.CANDIDATE_KEYS} for r in rows]
                   for rows in d.rounds],
        "burger_no_effect": d.base.burger,
        "burger_with_named_effects": d.final.burger,
        "effects_with_named_effects": d.final.effects,
        "rules": {"min_bic_drop": select.MIN_BIC_DROP,
                  "max_heldout_ratio": select.MAX_HELDOUT_RATIO,
                  "min_gap_over_noise": select.MIN_GAP_OVER_NOISE_CONTACT},
        "mapping": d.setup.describe(),
        "versions": versions(),
    }


def _by_speed(r2: dict[float, float]) -> dict[str, float]:
    return {f"{s:g}": v for s, v in r2.items()}


def contact_yaml(d: Diagnosis, data_label: str) -> str:
    """The ``contact:`` block to extend from: the law refitted with the named effects on (or
    the law alone when none is named); also the file ``pcdem calibrate shyshko --effects``
    reads."""
    contact = {"scaling_K": 1.0, "burger": d.final.burger}
    if d.named_effects:
        contact["effects"] = d.final.effects
    names = ", ".join(s["effect"] for s in d.named_effects) or "none"
    head = (f"# Contact law diagnosed by 'pcdem diagnose shyshko' on {data_label}\n"
            f"# named effects, in the order added: {names}; values absolute (K = 1, the paste "
            "of the test)\n")
    return head + yaml.safe_dump({"contact": contact}, sort_keys=False)


def _candidate_rows(d: Diagnosis) -> list[dict]:
    return [{"effect": r["effect"], "params": json.dumps(r["params"]),
             "gap_fit_before": r["gap_fit_before"], "gap_fit_after": r["gap_fit_after"],
             "gap_heldout_before": r["gap_heldout_before"],
             "gap_heldout_after": r["gap_heldout_after"], "delta_bic": r["score"],
             "decision": r["decision"]} for r in d.candidates]


def _step_rows(d: Diagnosis) -> list[dict]:
    return [{"step": k + 1, "effect": r["effect"], "params": json.dumps(r["params"]),
             "gap_fit_before": r["gap_fit_before"], "gap_fit_after": r["gap_fit_after"],
             "gap_heldout_before": r["gap_heldout_before"],
             "gap_heldout_after": r["gap_heldout_after"], "delta_bic": r["delta_bic"],
             "misses_after": " | ".join(r["misses_after"]) or "nowhere beyond the noise",
             "guard": r.get("guard", ""),
             "dropped": " | ".join(map(dropped_text, r.get("dropped", [])))}
            for k, r in enumerate(d.named_effects)]


def plot_residual_map(d: Diagnosis, path: Path) -> None:
    speeds = d.data.speeds()
    model = d.model(None)
    fig, axes = plt.subplots(len(speeds), 1, figsize=(7.0, 1.7 * len(speeds) + 0.6),
                             sharex=True, constrained_layout=True)
    for ax, speed in zip(np.atleast_1d(axes), speeds, strict=True):
        c = d.data.curves[speed]
        peak = np.abs(c.force_N).max()
        turn = int(np.argmax(c.separation_m))
        r = (c.force_N - model[speed]) / peak
        ax.axhspan(-d.noise, d.noise, color="0.85", lw=0, label="noise ± 1σ")
        ax.plot(c.separation_m[: turn + 1] / MM, r[: turn + 1], color="C0", lw=1,
                label="separation")
        ax.plot(c.separation_m[turn:] / MM, r[turn:], color="C3", lw=1, label="approach")
        role = "fit" if speed in d.fit_speeds else "held out"
        ax.set_ylabel(f"{speed:g} mm/min\n({role})", fontsize=8)
        ax.axhline(0.0, color="k", lw=0.5)
    ax.set_xlabel("separation (mm)")
    np.atleast_1d(axes)[0].legend(fontsize=7, ncol=3, loc="upper right")
    fig.suptitle("residual (measured − Burger law alone) / peak force", fontsize=10)
    fig.savefig(path, dpi=150)
    plt.close(fig)


def plot_candidates(d, path: Path,
                    xlabel: str = "held-out gap: rms residual / peak force") -> None:
    """Held-out gap per candidate against the no-effect gap and the noise (any diagnosis
    with ``candidates``, ``gap_before``, ``noise`` and ``named_effect``)."""
    rows = d.candidates
    fig, ax = plt.subplots(figsize=(6.4, 0.55 * len(rows) + 1.6), constrained_layout=True)
    y = np.arange(len(rows))
    ax.barh(y, [r["gap_heldout_after"] or 0.0 for r in rows],  # None: rejected early
            color=["C2" if r["decision"].startswith("named") else "C0" if r["passes"] else "0.6"
                   for r in rows])
    ax.axvline(d.gap_before, color="C3", ls="--", label="no effect (held out)")
    ax.axvline(d.noise, color="k", ls=":", label="noise")
    ax.set_yticks(y, [r["effect"] for r in rows])
    ax.invert_yaxis()
    ax.set_xlabel(xlabel)
    ax.legend(fontsize=8)
    ax.set_title(f"candidates (green: named{'' if d.named_effect else ' — none'}; blue: "
                 "passes; grey: rejected)", fontsize=9)
    fig.savefig(path, dpi=150)
    plt.close(fig)


def plot_curves(d: Diagnosis, path: Path) -> None:
    speeds = d.data.speeds()
    before = d.model(None)
    after = d.model("final") if d.named_effects else None
    label = " + ".join(s["effect"] for s in d.named_effects)
    fig, axes = panel_grid(len(speeds), 4.2, 3.2)
    for ax, speed in zip(axes, speeds, strict=True):
        c = d.data.curves[speed]
        s = c.separation_m / MM
        ax.plot(s, c.force_N * MICRO, ".", color="0.55", ms=2, label="measured")
        ax.plot(s, before[speed] * MICRO, color="C3", lw=1.2,
                label=f"Burger alone (R² {d.r2['no effect'][speed]:.3f})")
        if after is not None:
            ax.plot(s, after[speed] * MICRO, color="C2", lw=1.2,
                    label=f"+ {label} (R² {d.r2['final'][speed]:.3f})")
        role = "fit" if speed in d.fit_speeds else "held out"
        ax.set_title(f"{speed:g} mm/min ({role})", fontsize=9)
        ax.set_xlabel("separation (mm)")
        ax.set_ylabel("force (µN)")
        ax.legend(fontsize=7)
    fig.savefig(path, dpi=150)
    plt.close(fig)


def candidate_table(rows: list[dict], digits: int, score_label: str) -> str:
    """The ranked candidates as a Markdown table (both levels of the diagnosis)."""
    def pair(r, key):
        after = r[key + "_after"]  # None: not run (a candidate rejected early)
        return f"{r[key + '_before']:.{digits}f} / " + ("—" if after is None else
                                                        f"{after:.{digits}f}")

    return markdown([{"effect": r["effect"],
                      "fitted": ", ".join(f"{k} = {v:.3g}" for k, v in r["params"].items()),
                      "gap fit before/after": pair(r, "gap_fit"),
                      "gap held-out before/after": pair(r, "gap_heldout"),
                      score_label: f"{r['score']:.1f}", "decision": r["decision"]}
                     for r in rows])


def report(d: Diagnosis, data_label: str) -> str:
    fit = ", ".join(f"{s:g}" for s in d.fit_speeds)
    held = ", ".join(f"{s:g}" for s in d.heldout_speeds)
    lines = [
        "# Diagnosis of the contact law on the two-sphere test", "",
        f"Data: {data_label}. The Burger law was fitted on {fit} mm/min and judged on {held} "
        f"mm/min (held out). Noise estimated from the data: {100 * d.noise:.1f} % of the peak "
        "force.", "",
        "## Where the law alone misses", "",
    ]
    if d.disagreements:
        lines += [f"- {x['description']}" for x in d.disagreements]
    else:
        lines.append("- nowhere beyond the noise")
    lines += ["", "![residual map](residual_map.png)", "",
              "## Candidate effects (first round: each added to the law alone)", "",
              candidate_table(d.candidates, 4, "ΔBIC (fit)"),
              "Gap: rms residual / peak force, averaged over the curves. A candidate is named "
              f"only if its BIC on the fit data drops by more than {select.MIN_BIC_DROP:g}, "
              f"its held-out gap is at most {select.MAX_HELDOUT_RATIO:g} of the current model's, "
              f"and that gap exceeds {select.MIN_GAP_OVER_NOISE_CONTACT:g} × the noise; each "
              "named effect is added to the model and the remaining candidates are tried again on "
              "what is left.", "",
              "![candidates](candidates.png)", "", "## Effects named, one by one", ""]
    lines += sequence_lines(d)
    lines += ["", "![curves](curves.png)", ""]
    return "\n".join(lines)


def dropped_text(note: dict) -> str:
    """What the backward step dropped after a step was named (``shyshko._backward``)."""
    return (f"{note['effect']} dropped, the model without it refitted leaving the held-out gap "
            f"at {note['gap_heldout_without']:.4f} (with it {note['gap_heldout_with']:.4f})")


def sequence_lines(d: Diagnosis) -> list[str]:
    """The forward selection in words: each named effect, what it closed, what is left."""
    lines = []
    for k, step in enumerate(d.named_effects, 1):
        values = ", ".join(f"{n} = {v:.3g}" for n, v in step["params"].items())
        left = "; ".join(step["misses_after"]) or "nowhere beyond the noise"
        guard = f" Named by the patch guard: {step['guard']}." if "guard" in step else ""
        dropped = "".join(f" The backward step: {dropped_text(note)}."
                          for note in step.get("dropped", []))
        lines.append(f"{k}. **{step['effect']}** ({values}): held-out gap "
                     f"{step['gap_heldout_before']:.4f} → {step['gap_heldout_after']:.4f}, fit "
                     f"gap {step['gap_fit_before']:.4f} → {step['gap_fit_after']:.4f}, ΔBIC "
                     f"{step['delta_bic']:.0f}.{guard}{dropped} Still missed after it: {left}.")
    last = d.rounds[-1] if d.rounds else []
    why = ("nothing was left to try" if not last else
           "no remaining candidate passes the held-out rule ("
           + "; ".join(f"{r['effect']}: {r['decision']}" for r in last) + ")")
    if not d.named_effects:
        lines.append(("No candidate explains the gap"
                      if select.gap_to_explain(d.gap_before, d.noise,
                                               select.MIN_GAP_OVER_NOISE_CONTACT) else
                      "The law alone fits within the noise: no effect is needed")
                     + f" (held-out gap {d.gap_before:.4f}, noise {d.noise:.4f}); {why}.")
        return lines
    r2a, r2b = d.r2["final"], d.r2["no effect"]
    lines += ["", f"Stopped: {why}. Held-out gap {d.gap_before:.4f} → {d.gap_after:.4f} "
              f"(noise {d.noise:.4f}). R² by speed, law alone → with the named effects: "
              + ", ".join(f"{s:g} mm/min {r2b[s]:.3f} → {r2a[s]:.3f}" for s in d.data.speeds())
              + ". `diagnosed_contact.yaml` holds the refitted law with the effects on."]
    return lines
