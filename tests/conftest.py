"""Shared fixtures: paths to the shipped configs, a helper to write small YAML files, the
command line run through its console entry point, and a registration's cache undone."""

import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
CONFIGS = ROOT / "configs"
MIXES = ["G015", "G017", "G020", "G022", "Ca029", "Cb029"]


def pytest_sessionstart(session):
    """The suite is one long run: prepare Numba once before any kernel, as a command does."""
    from pcdem_cli import jit

    jit.prepare()


@pytest.fixture
def registration_cache(monkeypatch):
    """For a test that registers a law or an effect in this process: the cache folder a
    registration gives the process (``jit.cache_guard.use_own_cache``) is undone after it."""
    import numba

    from pcdem_cli.jit import cache_guard

    monkeypatch.setattr(cache_guard, "_registered", [])
    monkeypatch.setattr(cache_guard, "_own_cache", {})
    monkeypatch.setattr(numba.config, "CACHE_DIR", numba.config.CACHE_DIR)


@pytest.fixture
def write_yaml(tmp_path):
    """Write ``text`` to ``tmp_path/name`` and return the path."""

    def _write(name: str, text: str) -> Path:
        path = tmp_path / name
        path.write_text(text, encoding="utf-8")
        return path

    return _write


def pcdem_main(monkeypatch, capsys, *args):
    """(exit code, stdout, stderr lines) of ``pcdem ARGS`` through the console entry point,
    which turns user mistakes into exit code 2 and one line each on stderr."""
    from pcdem_cli import cli

    monkeypatch.setattr(sys, "argv", ["pcdem", *map(str, args)])
    with pytest.raises(SystemExit) as exit_:
        cli.main()
    captured = capsys.readouterr()
    return exit_.value.code, captured.out, captured.err.strip().splitlines()
