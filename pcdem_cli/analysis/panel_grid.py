"""A figure of n panels, at most three per row (or ``max_cols``), the unused cells of the last
row hidden."""

import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def panel_grid(n: int, width: float, height: float, max_cols: int = 3, **subplots):
    """(figure, the first n axes) of a grid whose panels are width × height inches
    (``subplots``: e.g. ``sharey=True``)."""
    cols = min(max_cols, n)
    rows = math.ceil(n / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(width * cols, height * rows), squeeze=False,
                             constrained_layout=True, **subplots)
    for ax in list(axes.flat)[n:]:
        ax.set_visible(False)
    return fig, list(axes.flat)[:n]
