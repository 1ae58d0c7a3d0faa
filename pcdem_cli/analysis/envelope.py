"""Several stress-strain curves on one strain grid: envelope (min-max), mean and scatter.

Measured specimens give the grey envelope of the paper's Figs. 15-16; simulated specimens give
the mean curve and its band. Each curve counts only over the strain range it covers, so a grid
point's statistics use the curves that reached it (``count`` says how many).
"""

import warnings
from dataclasses import dataclass

import numpy as np

from ..measure.press_curve import StressStrain


@dataclass(frozen=True)
class Ensemble:
    strain: np.ndarray
    mean_Pa: np.ndarray
    std_Pa: np.ndarray  # sample standard deviation (ddof=1); 0 where one curve covers the point
    min_Pa: np.ndarray
    max_Pa: np.ndarray
    count: np.ndarray


def ensemble(curves: list[StressStrain], n_grid: int = 200) -> Ensemble:
    """Statistics of ``curves`` on ``n_grid`` strains from 0 to the largest strain reached."""
    usable = [c for c in curves if c.strain.size >= 2]
    if not usable:
        raise ValueError("no curve has two or more points")
    grid = np.linspace(0.0, max(c.strain[-1] for c in usable), n_grid)
    values = np.full((len(usable), n_grid), np.nan)
    for k, c in enumerate(usable):
        inside = (grid >= c.strain[0]) & (grid <= c.strain[-1])
        values[k, inside] = np.interp(grid[inside], c.strain, c.stress_Pa)
    count = np.sum(~np.isnan(values), axis=0)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # all-NaN columns: no curve reached them
        mean = np.nanmean(values, axis=0)
        std = np.where(count > 1, np.nanstd(values, axis=0, ddof=1), 0.0)
        low, high = np.nanmin(values, axis=0), np.nanmax(values, axis=0)
    return Ensemble(grid, mean, std, low, high, count)
