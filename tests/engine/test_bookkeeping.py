"""Determinism, contact-history carry-over and deletion, health checks, time step."""

import numba
import numpy as np
import pytest

from pcdem_cli.engine import walls
from pcdem_cli.engine.history import carry_over
from pcdem_cli.engine.numerics import (
    FIXED_STEP_FIELD,
    SAFETY_FIELD,
    EngineHealthError,
    HealthLimits,
    stable_time_step,
)

from .helpers import MASS, RADIUS, STIFFNESS, contact_time, hooke_params, simulation

G = (0.0, 0.0, -9.81)


def _pile(n_side=11, layers=10):
    """Jittered lattice above the floor of a box: n_side^2 x layers spheres."""
    rng = np.random.default_rng(11)
    s = 2.1 * RADIUS
    g = (np.arange(n_side) + 0.5) * s
    x, y, z = np.meshgrid(g, g, RADIUS + np.arange(layers) * s, indexing="ij")
    pos = np.column_stack([x.ravel(), y.ravel(), z.ravel()])
    pos[:, :2] += rng.uniform(-0.05, 0.05, (len(pos), 2)) * RADIUS
    size = n_side * s
    box = [walls.plane((0, 0, 0), (0, 0, 1)), walls.plane((0, 0, 0), (1, 0, 0)),
           walls.plane((size, 0, 0), (-1, 0, 0)), walls.plane((0, 0, 0), (0, 1, 0)),
           walls.plane((0, size, 0), (0, -1, 0))]
    return pos, box


def _contacts_by_id(sim):
    ids = sim.particles.ids
    live = sim.history[:, 0] != 0.0
    return {(ids[i], ids[j]): row.copy() for i, j, row in
            zip(sim.owner[live], sim.partner[live], sim.history[live], strict=True)}


def _settled_pile():
    pos, box = _pile()
    dt = contact_time(MASS / 2, 0.5) / 30
    sim = simulation(pos, walls=box, params=hooke_params(0.5, 0.5), dt=dt, gravity=G,
                     damping=0.3)
    sim.run(1500)
    return sim


def test_two_identical_runs_give_identical_arrays():
    threads = numba.get_num_threads()
    numba.set_num_threads(min(2, numba.config.NUMBA_NUM_THREADS))
    try:
        a, b = _settled_pile(), _settled_pile()
    finally:
        numba.set_num_threads(threads)
    assert a.particles.n >= 1000  # big enough to run on all threads
    for name in ("position", "velocity", "angular_velocity", "ids"):
        assert np.array_equal(getattr(a.particles, name), getattr(b.particles, name))
    assert np.array_equal(a.history, b.history)


def test_history_follows_contacts_through_deletion_and_reordering():
    """Deleting particles renumbers every slot and rebuilds the list: each surviving
    contact keeps its history row bit for bit; contacts of deleted particles vanish."""
    sim = _settled_pile()
    before = _contacts_by_id(sim)
    assert len(before) > 500 and any(row[1:].any() for row in before.values())
    doomed_ids = sim.particles.ids[::7]
    sim.remove(np.isin(sim.particles.ids, doomed_ids))
    after = _contacts_by_id(sim)
    expected = {k: v for k, v in before.items()
                if k[0] not in doomed_ids and k[1] not in doomed_ids}
    assert after.keys() == expected.keys()
    for key, row in expected.items():
        assert np.array_equal(after[key], row)
    assert sim.contacts_lost == 0


def test_carry_over_matches_pairs_by_key():
    """Old pairs (0,1), (1,2), (2,3) with slots reversed and slot 1 deleted."""
    old_owner = np.array([0, 1, 2])
    old_partner = np.array([1, 2, 3])
    old_history = np.array([[1.0, 10.0], [1.0, 20.0], [1.0, 30.0]])
    new_slot = np.array([2, -1, 1, 0])  # old slot -> new slot
    # new list: owner rows by new slot; row 1 (old 2) holds partner 0 (old 3) ... and an
    # unrelated pair (1, 2)
    row_start = np.array([0, 0, 2, 2])
    partner = np.array([0, 2])
    history, lost = carry_over(old_owner, old_partner, old_history, new_slot, row_start,
                               partner, 2)
    np.testing.assert_array_equal(history, [[1.0, 30.0], [0.0, 0.0]])
    assert lost == 0


@pytest.mark.parametrize("field", [SAFETY_FIELD, FIXED_STEP_FIELD])
def test_blow_up_stops_with_a_message_naming_the_field(field):
    pos, box = _pile(4, 3)
    dt = 5 * contact_time(MASS / 2, 0.5)  # far beyond the stable step
    sim = simulation(pos, walls=box, params=hooke_params(0.5, 0.5), dt=dt, gravity=G,
                     limits=HealthLimits(max_speed_m_per_s=10.0, step_field=field),
                     check_every=50)
    with pytest.raises(EngineHealthError) as err:
        sim.run(2000)
    assert field in str(err.value)


def test_stable_time_step_bounds():
    undamped = stable_time_step(STIFFNESS, MASS, safety_factor=1.0)
    assert undamped.dt == pytest.approx(2.0 * np.sqrt(MASS / 2 / STIFFNESS))
    c = 0.1  # N s/m
    damped = stable_time_step(STIFFNESS, MASS, safety_factor=0.5, damping_max=c)
    assert damped.viscous_limit_s == pytest.approx(MASS / c)
    assert damped.dt == pytest.approx(0.5 * min(damped.spring_limit_s, MASS / c))
    assert damped.spring_limit_s < undamped.spring_limit_s
