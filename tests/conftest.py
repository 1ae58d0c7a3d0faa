"""Shared fixtures: paths to the shipped configs, a helper to write small YAML files, and the
command line run through its console entry point."""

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
