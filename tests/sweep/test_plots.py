"""The sweep figures from a table alone (no simulation): numeric and categorical axes, two
grid axes giving a heat map, metrics that some variants did not reach."""

import matplotlib.image as mpimg
import numpy as np

from pcdem_cli.sweep.plots import plot_sweep
from pcdem_cli.sweep.spec import SweepSpec

K = "contact.scaling_K"


def table(spec: SweepSpec) -> list[dict]:
    rows = []
    for point, (base, k) in enumerate(((b, k) for b in ("G015.yaml", "G022.yaml")
                                       for k in (1e4, 1e5, 1e6)), start=1):
        rows.append({"point": point, "variant": f"v{point}", "base": base, K: k, "done": 2,
                     "failed": 0, "final_porosity_mean": 0.3 + 0.01 * point,
                     "final_porosity_sd": 0.01, "final_porosity_n": 2,
                     # the stiffest variant stops before this strain
                     "stress_at_strain.0.10_mean": None if k == 1e4 else 0.1 * point,
                     "stress_at_strain.0.10_sd": None, "stress_at_strain.0.10_n": 0})
    return rows


def test_two_grid_axes_give_metric_figures_and_a_heat_map(tmp_path):
    spec = SweepSpec.model_validate({
        "axes": {"base": ["G015.yaml", "G022.yaml"],
                 K: {"range": {"start": 1e4, "stop": 1e6, "num": 3, "scale": "log"}}},
        "metrics": ["final_porosity", "stress_at_strain.0.10"]})
    written = plot_sweep(tmp_path, spec, table(spec), tmp_path / "variants")
    # no variant folder has curves.csv: no curve figure, the rest is drawn
    assert written == ["metrics_base.png", f"metrics_{K}.png", "heatmap.png"]
    for name in written:
        image = mpimg.imread(tmp_path / name)
        assert image.shape[0] > 300 and np.ptp(image) > 0.5, name  # drawn, not blank
