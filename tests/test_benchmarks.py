"""The benchmarks the docs cite (scripts under benchmarks/, not tests): each still imports
against today's package and has its ``main``, and the cheap ones run end to end at a small size
in the slow suite, so that none rots unseen. What they measure is the docs' business; here
only that they run."""

import importlib.util
import re
import subprocess
import sys

import pytest

from tests.conftest import ROOT

BENCHMARKS = ROOT / "benchmarks"
DOCS = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]


def cited() -> list[str]:
    """Every benchmarks/<name>.py that README.md or docs/*.md names."""
    text = "\n".join(p.read_text(encoding="utf-8") for p in DOCS)
    names = set(re.findall(r"benchmarks/([a-z_]+)\.py", text))
    names |= {n for n in re.findall(r"`([a-z_]+)\.py`", text) if (BENCHMARKS / f"{n}.py").is_file()}
    return sorted(n for n in names if (BENCHMARKS / f"{n}.py").is_file())


def test_the_docs_cite_benchmarks_that_exist():
    text = "\n".join(p.read_text(encoding="utf-8") for p in DOCS)
    missing = sorted({n for n in re.findall(r"benchmarks/([a-z_]+)\.py", text)
                      if not (BENCHMARKS / f"{n}.py").is_file()})
    assert missing == [] and len(cited()) >= 10


@pytest.mark.parametrize("name", cited())
def test_a_cited_benchmark_imports_and_has_its_main(name, monkeypatch):
    monkeypatch.syspath_prepend(str(BENCHMARKS))  # they share pour_common.py
    spec = importlib.util.spec_from_file_location(f"benchmark_{name}", BENCHMARKS / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)  # the main guard keeps it from running
    assert callable(getattr(module, "main", None))


#: the cited benchmarks cheap enough to run whole at a small size (arguments), and the seconds
#: each may take on 2 cores. The others only import here: their smallest runs cost minutes
#: (measured in the slow suite: size_cost over 600 s at one round of 20 steps, its pours
#: settling first; meniscus_closed_form over 120 s; law_cost 80 s, history_cost 72 s, step_cost
#: 61 s, each settling the pour benchmark's packing first), and CI's whole run has 45 minutes.
SMALL = {
    "yield_trace": ([], 300),
    "hertz_core": ([], 120),
    "bridge_film_shape": ([], 300),
    "settling_step": ([], 300),
    "threading_layers": (["--rounds", "2"], 300),
    "thread_scaling": (["--steps", "20", "--rounds", "1"], 600),
}


@pytest.mark.slow
@pytest.mark.parametrize("name", sorted(SMALL))
def test_a_cheap_benchmark_runs_at_a_small_size(name, tmp_path):
    args, limit_s = SMALL[name]
    done = subprocess.run([sys.executable, str(BENCHMARKS / f"{name}.py"), *args], cwd=ROOT,
                          capture_output=True, text=True, timeout=limit_s)
    assert done.returncode == 0, done.stderr[-3000:]
    assert done.stdout.strip(), "a benchmark prints what it measured"


def test_the_small_runs_are_of_cited_benchmarks():
    assert set(SMALL) <= set(cited())


def test_the_hertz_overlap_inverts_hertz_s_force_law(monkeypatch):
    """benchmarks/hertz_core.py's overlap against F = (4/3)·E*·√R*·δ^(3/2), equal spheres."""
    monkeypatch.syspath_prepend(str(BENCHMARKS))
    spec = importlib.util.spec_from_file_location("benchmark_hertz", BENCHMARKS / "hertz_core.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    modulus, poisson, radius = 50.0e9, 0.25, 3.5e-3
    e_star = modulus / (2.0 * (1.0 - poisson**2))
    for force in (1.0, 168.8, 1.0e4):
        delta = module.hertz_overlap(force, radius, modulus, poisson)
        assert 4.0 / 3.0 * e_star * (0.5 * radius) ** 0.5 * delta**1.5 == pytest.approx(
            force, rel=1e-12)
