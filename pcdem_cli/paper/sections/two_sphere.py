"""§5, Fig. 12, Table 2: the two-sphere calibration at 200 mm/min and its predictions at
100-10 mm/min, the fitted parameters beside Table 2; then the diagnosis of what the law
misses and the calibration with the named effects (docs/calibration.md, docs/diagnose.md).

Shyshko et al.'s curves are not published: the data are the shipped stand-in (an independent
squeeze-flow model, docs/shyshko_reference.md) unless ``--two-sphere-data`` gives others. The
paper's R² are for its own fit to its own data; a verdict "agrees" means pcdem's R² is no more
than ``R2_MARGIN`` below the paper's at that speed."""

from ...io.tables import markdown
from ..context import PaperContext, Section, read_json
from ..published import PAPER_R2, TABLE2
from ..two_sphere import CALIBRATION, DIAGNOSIS, WITH_EFFECTS
from ..verdicts import NOT_RUN, at_least, ratio, verdict_row

TITLE = "§5, Fig. 12, Table 2: the two-sphere calibration, the diagnosis, the named effects"
R2_MARGIN = 0.02
PARAMS_TOLERANCE = 0.1  # a fitted parameter "agrees" with Table 2 within 10 %


def build(ctx: PaperContext) -> Section:
    folder = ctx.two_sphere
    cal = read_json(folder / CALIBRATION / "calibration.json")
    diag = read_json(folder / DIAGNOSIS / "diagnosis.json")
    eff = read_json(folder / WITH_EFFECTS / "calibration.json")
    if cal is None or diag is None or eff is None:
        return Section(TITLE, "Not run: the two-sphere task did not finish (rerun "
                       "`pcdem paper` with the same --out to finish it).",
                       [verdict_row("§5", "two-sphere calibration", "R² per speed", "–",
                                    NOT_RUN)], {"r2": None})
    speeds = list(cal["r2"])
    named = [s["effect"] for s in diag["named_effects"]]
    with_effects = eff.get("r2_with_effects")
    fit_speeds = " + ".join(f"{v:g}" for v in diag["fit_speeds_mm_per_min"])
    verdicts, rows = [], []
    for s in speeds:
        paper = PAPER_R2.get(float(s))
        role = "fit" if float(s) == cal["fit_speed_mm_per_min"] else "predicted"
        rows.append({"speed (mm/min)": s, "role": role,
                     "paper": "–" if paper is None else f"{paper:.3f}",
                     "law alone": f"{cal['r2'][s]:.3f}",
                     "Table 2's parameters": f"{cal['r2_table2'][s]:.3f}",
                     f"diagnosis (fit {fit_speeds})": f"{diag['r2_after'][s]:.3f}",
                     "law + named effects": "–" if not with_effects else
                     f"{with_effects[s]:.3f}"})
        if paper is None:
            continue
        verdicts.append(verdict_row("§5", f"R² at {s} mm/min, law alone ({role})",
                                    f"{paper:.3f}", f"{cal['r2'][s]:.3f}",
                                    at_least(cal["r2"][s], paper, R2_MARGIN)))
        if with_effects:
            verdicts.append(verdict_row("§5", f"R² at {s} mm/min, law + {' + '.join(named)}",
                                        f"{paper:.3f}", f"{with_effects[s]:.3f}",
                                        at_least(with_effects[s], paper, R2_MARGIN)))
    params = [{"parameter": n, "Table 2": f"{TABLE2[n]:.4g}", "fitted": f"{v:.4g}",
               "verdict": ratio(v, TABLE2[n], PARAMS_TOLERANCE)}
              for n, v in cal["params"].items()]
    verdicts += [verdict_row("Table 2", p["parameter"], p["Table 2"], p["fitted"],
                             p["verdict"]) for p in params]
    steps = [{"round": k, "named": s["effect"],
              "held-out gap": f"{s['gap_heldout_before']:.4f} → {s['gap_heldout_after']:.4f}",
              "ΔBIC": f"{s['delta_bic']:.0f}",
              "values": ", ".join(f"{f} {v:.3g}" for f, v in s["params"].items())}
             for k, s in enumerate(diag["named_effects"], 1)]
    body = "\n".join([
        f"Data: {cal['data']}; fitted at {cal['fit_speed_mm_per_min']:g} mm/min "
        f"({cal['starts']} starts), as the paper fits Table 2. Verdicts: pcdem's R² no more "
        f"than {R2_MARGIN:g} below the paper's; a parameter within "
        f"{PARAMS_TOLERANCE:.0%} of Table 2.", "", markdown(rows),
        ctx.image("two-sphere curves, law alone", folder / CALIBRATION / "curves.png"),
        "Fitted parameters beside Table 2 (K = 1, the paste of the test). On these data they "
        "are far from Table 2 and trade off against each other: the law alone cannot follow "
        "the squeeze film near contact (docs/calibration.md), which is what the diagnosis "
        "below names.", "",
        markdown(params),
        f"The diagnosis (fit on {fit_speeds} mm/min, judged on the others; "
        f"{ctx.rel(folder / DIAGNOSIS / 'report.md')}) names, in order: "
        + (", then ".join(named) if named else "nothing") + ".", "",
        markdown(steps) if steps else "",
        ctx.image("two-sphere curves, law + named effects",
                  folder / WITH_EFFECTS / "curves.png")])
    data = {"r2": {"paper": {f"{k:g}": v for k, v in PAPER_R2.items()},
                   "law_alone": cal["r2"], "table2_params": cal["r2_table2"],
                   "diagnosis_final": diag["r2_after"], "with_named_effects": with_effects},
            "two_sphere": {"params": cal["params"], "table2": TABLE2, "named_effects": named,
                           "gap_heldout_before": diag["gap_before"],
                           "gap_heldout_after": diag["gap_after"], "data": cal["data"],
                           "starts": {"calibration": cal["starts"]}}}
    return Section(TITLE, body, verdicts, data)
