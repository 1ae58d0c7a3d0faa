"""The threading-layer choice: OpenMP first unless the user has chosen."""

import os

import numba
import numpy as np
import pytest

from pcdem_cli.engine.forces import largest_overlap_fraction
from pcdem_cli.jit import threads


@pytest.fixture
def clean_choice(monkeypatch):
    for name in ("NUMBA_THREADING_LAYER", "NUMBA_THREADING_LAYER_PRIORITY"):
        monkeypatch.delenv(name, raising=False)
    monkeypatch.setattr(numba.config, "THREADING_LAYER_PRIORITY", ["tbb", "omp", "workqueue"])
    return monkeypatch


def test_openmp_goes_first_and_workers_inherit_the_order(clean_choice):
    threads.prefer_openmp()
    assert numba.config.THREADING_LAYER_PRIORITY == ["omp", "tbb", "workqueue"]
    assert os.environ["NUMBA_THREADING_LAYER_PRIORITY"] == "omp tbb workqueue"


@pytest.mark.parametrize("name, value", [("NUMBA_THREADING_LAYER", "tbb"),
                                         ("NUMBA_THREADING_LAYER_PRIORITY", "workqueue omp tbb")])
def test_a_user_choice_is_kept(clean_choice, name, value):
    clean_choice.setenv(name, value)
    threads.prefer_openmp()
    assert numba.config.THREADING_LAYER_PRIORITY == ["tbb", "omp", "workqueue"]


def test_the_layer_in_use_is_reported_once_the_pool_runs():
    one = np.zeros(1, dtype=np.int64)
    largest_overlap_fraction(one, one, np.zeros((1, 3)), np.ones(1))
    assert threads.threading_layer() in ("omp", "tbb", "workqueue")
