"""A cold start compiled on two cores: the per-particle kernel in a second process while this
one compiles the pair kernel.

With an empty Numba cache (a fresh install, a new version, CI) the engine's two contact
kernels are most of a first run's compile (docs/engine.md, "Cost"), and Numba compiles them
one after the other on one core. Here a child process compiles ``advance_particles`` for the
run's argument types, and writes it to the on-disk cache, while this process compiles
``pair_forces``; the time loop then loads the first from the cache. Only the time changes:
each kernel is the same machine code, compiled by the same Numba from the same source.

Where it cannot help, or could be wrong, it does nothing: a warm cache (the index of
``advance_particles`` exists), no on-disk cache, a single core, a law or effect registered at
run time (the child, which registers nothing, would compile the package's own laws under the
same cache index, and this process would load that kernel), or ``PCDEM_COMPILE_SPLIT=0`` in
the environment (the switch the paired benchmark and the test use). A child that fails costs
nothing but its time: this process then compiles the kernel itself, as without the child.
"""

import os
import pickle
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numba

from .. import jit
from ..laws import registry
from ..laws.effects import registry as effect_registry
from .forces import pair_forces
from .integrate import advance_particles

SWITCH = "PCDEM_COMPILE_SPLIT"
POLL_S = 0.05
_tried = False  # once per process: after the first call the kernels are compiled or cached


def _cold() -> bool:
    cache = getattr(advance_particles, "_cache", None)
    index = getattr(getattr(cache, "_cache_file", None), "_index_path", None)
    return index is not None and not os.path.exists(index)


def _built_in() -> bool:
    """Whether this process compiles only the package's own laws and effects, as the child
    does: a registered toy or research law changes the kernel but not its source file."""
    return (registry.LAWS == registry.BUILT_IN
            and effect_registry.EFFECTS == effect_registry.BUILT_IN)


def _cores() -> int:
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not on Linux
        return os.cpu_count() or 1


def _same_source() -> dict:
    """The environment of the child, with this package first on its path: the child must
    compile this very source file, or Numba files its kernel under another cache index."""
    root = str(Path(__file__).resolve().parents[2])
    path = os.environ.get("PYTHONPATH")
    return {**os.environ, "PYTHONPATH": root if not path else root + os.pathsep + path}


def compile_split(pair_args: tuple, particle_args: tuple) -> None:
    """Compile both contact kernels for these arguments (those of ``pair_forces`` and of
    ``advance_particles``), the second in a child process when the cache is cold and a second
    core is there; returns when both are compiled (or, if the child failed, when the first
    is). The time loop that calls them then compiles around them."""
    global _tried
    if _tried:
        return
    _tried = True
    switched_off = os.environ.get(SWITCH, "1") == "0"
    if switched_off or not (_cold() and _cores() >= 2 and _built_in()):
        return
    signature = tuple(numba.typeof(a) for a in particle_args)
    with tempfile.NamedTemporaryFile(suffix=".pkl", delete=False) as f:
        pickle.dump(signature, f)
    try:
        child = subprocess.Popen([sys.executable, "-m", __name__, f.name], env=_same_source(),
                                 stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        try:
            pair_forces.compile(tuple(numba.typeof(a) for a in pair_args))
            while child.poll() is None:  # polled, not waited on: an interruption gets through
                time.sleep(POLL_S)
        except BaseException:
            child.kill()
            child.wait()
            raise
    finally:
        os.unlink(f.name)


def _main(path: str) -> None:
    jit.prepare()
    with open(path, "rb") as f:
        advance_particles.compile(pickle.load(f))


if __name__ == "__main__":
    _main(sys.argv[1])
