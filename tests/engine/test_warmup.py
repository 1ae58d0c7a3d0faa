"""The cold start split over two processes: the child is started only where it can help, it is
handed the per-particle kernel's argument types and stopped when this process is interrupted,
and (slow) a cold run with the split loads that kernel from the cache the child wrote and
moves the particles bit for bit as a cold run without it."""

import json
import os
import pickle
import subprocess
import sys
from pathlib import Path

import numba
import numpy as np
import pytest

from pcdem_cli.engine import warmup

ROOT = Path(__file__).resolve().parents[2]


class _Child:
    """Stands in for the compiling child: records its command and the types it was handed."""

    started: list = []
    killed: list = []

    def __init__(self, command, **kwargs):
        with open(command[-1], "rb") as f:
            _Child.started.append((command, pickle.load(f), kwargs["env"]))

    def poll(self):
        return 0

    def wait(self):
        return 0

    def kill(self):
        _Child.killed.append(self)


@pytest.fixture
def fake(monkeypatch):
    _Child.started, _Child.killed = [], []
    compiled = []
    monkeypatch.setattr(warmup, "_tried", False)
    monkeypatch.setattr(warmup.subprocess, "Popen", _Child)
    monkeypatch.setattr(warmup.pair_forces, "compile", compiled.append)
    monkeypatch.delenv(warmup.SWITCH, raising=False)
    return compiled


ARGS = ((np.zeros((2, 3)), np.zeros(2, dtype=np.int64)), 3, np.zeros(4), 1e-6)


@pytest.mark.parametrize("cold, cores, switch", [(False, 2, None), (True, 1, None),
                                                 (True, 2, "0")])
def test_no_child_where_it_cannot_help(fake, monkeypatch, cold, cores, switch):
    monkeypatch.setattr(warmup, "_cold", lambda: cold)
    monkeypatch.setattr(warmup, "_cores", lambda: cores)
    if switch is not None:
        monkeypatch.setenv(warmup.SWITCH, switch)
    warmup.compile_split(ARGS, ARGS)
    assert _Child.started == [] and fake == []


def test_no_child_when_a_law_or_effect_was_registered_at_run_time(fake, monkeypatch):
    # the child registers nothing: it would compile the package's own laws under the same
    # cache index, and this process would load a kernel without the registered one
    monkeypatch.setattr(warmup, "_cold", lambda: True)
    monkeypatch.setattr(warmup, "_cores", lambda: 2)
    for table, name in ((warmup.registry, "LAWS"), (warmup.effect_registry, "EFFECTS")):
        with monkeypatch.context() as m:
            m.setattr(table, name, (*getattr(table, name), object()))
            warmup._tried = False
            warmup.compile_split(ARGS, ARGS)
    assert _Child.started == [] and fake == []


def test_a_cold_cache_hands_the_child_the_particle_kernels_types_once(fake, monkeypatch):
    monkeypatch.setattr(warmup, "_cold", lambda: True)
    monkeypatch.setattr(warmup, "_cores", lambda: 2)
    particle_args = ARGS + (np.zeros(3),)
    warmup.compile_split(ARGS, particle_args)
    warmup.compile_split(ARGS, particle_args)  # once per process
    assert len(_Child.started) == 1
    command, signature, env = _Child.started[0]
    assert command[1:3] == ["-m", "pcdem_cli.engine.warmup"]
    assert signature == tuple(numba.typeof(a) for a in particle_args)
    package_root = Path(warmup.__file__).resolve().parents[2]  # wherever pcdem is imported from
    assert env["PYTHONPATH"].split(os.pathsep)[0] == str(package_root)
    assert fake == [tuple(numba.typeof(a) for a in ARGS)]
    assert not os.path.exists(command[-1])  # the types' file is removed


def test_an_interruption_while_compiling_stops_the_child(fake, monkeypatch):
    monkeypatch.setattr(warmup, "_cold", lambda: True)
    monkeypatch.setattr(warmup, "_cores", lambda: 2)

    def interrupted(signature):
        raise KeyboardInterrupt

    monkeypatch.setattr(warmup.pair_forces, "compile", interrupted)
    with pytest.raises(KeyboardInterrupt):
        warmup.compile_split(ARGS, ARGS)
    assert len(_Child.killed) == 1


_COLD_RUN = """
import hashlib, json
from pcdem_cli.engine.integrate import advance_particles
from pcdem_cli.protocols import pour_benchmark
sim = pour_benchmark.build(pour_benchmark.STANDARD, "hooke", None)
sim.run(200)
p = sim.particles
print(json.dumps({"hits": sum(advance_particles.stats.cache_hits.values()),
                  "state": hashlib.sha256(p.position.tobytes() + p.velocity.tobytes())
                  .hexdigest()}))
"""


def _cold_run(tmp_path: Path, split: str) -> dict:
    env = {**os.environ, "NUMBA_CACHE_DIR": str(tmp_path / split), warmup.SWITCH: split,
           "PYTHONPATH": str(ROOT)}
    out = subprocess.run([sys.executable, "-c", _COLD_RUN], env=env, capture_output=True,
                         text=True, check=True, cwd=ROOT)
    return json.loads(out.stdout.splitlines()[-1])


@pytest.mark.slow
@pytest.mark.skipif(warmup._cores() < 2, reason="the split needs a second core")
def test_a_cold_start_with_the_split_loads_the_child_s_kernel_and_moves_the_same(tmp_path):
    split, alone = _cold_run(tmp_path, "1"), _cold_run(tmp_path, "0")
    assert split["hits"] == 1 and alone["hits"] == 0
    assert split["state"] == alone["state"]
