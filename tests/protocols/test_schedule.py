"""The schedule of several specimens on the cores (protocols.specimen.ensemble.schedule): no
core idles while work remains, every seed runs once, in order."""

import pytest

from pcdem_cli.protocols.specimen.ensemble import schedule


@pytest.mark.parametrize("cores", [1, 2, 3, 4, 16])
@pytest.mark.parametrize("n", [1, 2, 3, 5, 6, 7])
def test_every_round_uses_every_core_and_every_seed_runs_once(n, cores):
    seeds = list(range(10, 10 + n))
    rounds = schedule(seeds, cores)
    assert [s for r in rounds for s, _ in r] == seeds
    for r in rounds:
        threads = [t for _, t in r]
        assert min(threads) >= 1
        assert sum(threads) == max(cores, len(r))  # every core busy (one thread per core)
        assert max(threads) - min(threads) <= 1  # shared evenly


def test_three_limestone_specimens_on_two_cores_end_with_the_third_on_both():
    assert schedule([1, 2, 3], 2) == [[(1, 1), (2, 1)], [(3, 2)]]
    assert schedule([1, 2, 3, 4], 2) == [[(1, 1), (2, 1)], [(3, 1), (4, 1)]]
    assert schedule([1, 2, 3], 8) == [[(1, 3), (2, 3), (3, 2)]]
