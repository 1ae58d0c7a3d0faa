"""The recipes of docs/engine.md ("Adding a law") and docs/laws.md ("Adding an effect"), followed
once: a toy law and a toy effect (tests/laws/toys/) are registered, selected by a config, run
through the engine (a pair and a wall contact) and the single-contact driver, and give their
closed forms. It happens in a separate process with a Numba cache of the test's own, warmed
first by a plain process, so the package's registries and compiled cache never see the toys
("removed" is the process ending), and the toys' process must not load the plain kernels."""

import json
import os
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from pcdem_cli.laws import registry
from pcdem_cli.laws.effects import registry as effect_registry

ROOT = Path(__file__).resolve().parents[2]
K, STIFFNESS, PULL = 2.0, 100.0, 0.01  # K, the toy spring (N/m), the toy pull (N)
RADIUS, OVERLAP = 0.01, 1e-4  # m

SCRIPT = textwrap.dedent(f"""
    import json
    import numpy as np
    from pcdem_cli.laws import registry
    from pcdem_cli.laws.effects import registry as effect_registry
    from tests.laws.toys import toy_pull, toy_spring

    registry.register(toy_spring)            # the registry line of a new law
    effect_registry.register(toy_pull)       # the registry line of a new effect

    from pcdem_cli.config.contact import ContactConfig
    from pcdem_cli.engine import state, walls
    from pcdem_cli.engine.simulation import Simulation
    from pcdem_cli.laws import contact_force
    from pcdem_cli.laws.driver import Pair, run_overlap_history

    cfg = ContactConfig.model_validate({{
        "law": "toy_spring", "scaling_K": {K},
        "toy_spring": {{"stiffness_N_per_m": {STIFFNESS}}},
        "effects": {{"toy_pull": {{"pull_N": {PULL}}}}}}})
    row = contact_force.packed_params(cfg)

    def engine(positions, wall=()):
        p = state.spheres(np.array(positions), {RADIUS}, 2500.0)
        p.flags[:] = state.FLAG_FIXED
        sim = Simulation(p, wall, law="toy_spring", params=row, dt=1e-6, skin=1e-3,
                         gravity=(0.0, 0.0, 0.0))
        sim.run(3)
        return sim

    pair = engine([[0.0, 0.0, 0.0], [0.0, 0.0, 2 * {RADIUS} - {OVERLAP}]])
    floor = walls.plane((0.0, 0.0, 0.0), (0.0, 0.0, 1.0), record=True)
    on_floor = engine([[0.0, 0.0, {RADIUS} - {OVERLAP}]], [floor])
    t = np.linspace(0.0, 1.0, 5)
    rec = run_overlap_history(cfg, Pair({RADIUS}, 0.0, {RADIUS}, 0.0), t,
                              np.linspace(-{OVERLAP}, {OVERLAP}, 5))
    from pcdem_cli.diagnose.candidates import specimen_candidates
    (toy,) = specimen_candidates(["toy_pull"])  # its fitting ranges came with its module
    print(json.dumps({{
        "candidate": [toy.effect, toy.lower.tolist(), toy.upper.tolist()],
        "laws": registry.names(), "history": contact_force.history_names("toy_spring", row),
        "pair_fn": -pair.force[0, 2], "pair_calls": pair.history[0].tolist(),
        "floor_reaction": on_floor.reaction[0, 2],
        "floor_calls": on_floor.wall_history[0, 0].tolist(),
        "driver_force": rec.force_N.tolist(), "driver_overlap": rec.overlap_m.tolist(),
        "driver_k": rec.coefficients["k_N_per_m"].tolist()}}))
""")


#: the toys compile the whole engine afresh in their own cache: about two minutes on 2 cores
SLOW = pytest.mark.slow


#: a plain process's single-contact run: it leaves the contact force in the shared cache
PLAIN = textwrap.dedent(f"""
    import numpy as np
    from pcdem_cli.config.contact import ContactConfig
    from pcdem_cli.laws.driver import Pair, run_overlap_history
    cfg = ContactConfig.model_validate({{"law": "hooke", "scaling_K": {K}}})
    run_overlap_history(cfg, Pair({RADIUS}, 0.0, {RADIUS}, 0.0), np.linspace(0.0, 1.0, 5),
                        np.linspace(-{OVERLAP}, {OVERLAP}, 5))
""")


def _python(script, env):
    done = subprocess.run([sys.executable, "-c", script], cwd=ROOT, env=env,
                          capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr[-3000:]
    return done.stdout


@pytest.fixture(scope="module")
def toy_run(tmp_path_factory):
    """The toys' process, in a cache that a plain process has warmed first: a registration
    must not load the plain process's kernels (jit/cache_guard.py, ``use_own_cache``)."""
    env = {**os.environ, "NUMBA_CACHE_DIR": str(tmp_path_factory.mktemp("numba_cache")),
           "PYTHONPATH": str(ROOT)}
    _python(PLAIN, env)
    return json.loads(_python(SCRIPT, env).strip().splitlines()[-1])


@SLOW
def test_the_toy_law_and_effect_are_registered_and_configured(toy_run):
    assert toy_run["laws"][-1] == "toy_spring"
    assert toy_run["history"][0] == "state"
    assert toy_run["history"][-1] == "toy_pull.calls"
    # the diagnosis offers it, over the ranges the module declares: no other file was edited
    assert toy_run["candidate"] == ["toy_pull", [-4.0], [-1.0]]


@SLOW
def test_the_engine_applies_the_toy_law_then_the_toy_effect(toy_run):
    expected = K * STIFFNESS * OVERLAP - PULL
    assert toy_run["pair_fn"] == pytest.approx(expected, rel=1e-9)
    # the floor is pushed down by the spring, pulled up by the effect
    assert toy_run["floor_reaction"] == pytest.approx(-expected, rel=1e-9)
    # the effect's own history slot: one call per step, three steps
    assert toy_run["pair_calls"][-1] == 3.0 and toy_run["floor_calls"][-1] == 3.0


@SLOW
def test_the_driver_gives_the_same_closed_form(toy_run):
    for u, f in zip(toy_run["driver_overlap"], toy_run["driver_force"], strict=True):
        # apart (u <= 0) the law keeps no contact and the effect does not act
        assert f == pytest.approx(K * STIFFNESS * u - PULL if u > 0 else 0.0, rel=1e-12,
                                  abs=1e-15)
    # the law's declared coefficient is reported times V_u (no paste here: V_u = 0)
    assert set(toy_run["driver_k"]) == {0.0}


def test_the_toys_never_reach_this_process():
    assert "toy_spring" not in registry.names()
    assert "toy_pull" not in effect_registry.effect_names()
