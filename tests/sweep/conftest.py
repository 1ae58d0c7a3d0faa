"""Sweeps over the small specimen of the protocol tests (a second or two per specimen)."""

import pytest
import yaml

from tests.protocols.conftest import BASE, SMALL


@pytest.fixture(scope="session")
def small_base(tmp_path_factory):
    """The small G0.22 specimen as a mix file (extends the shipped G022.yaml)."""
    path = tmp_path_factory.mktemp("base") / "small.yaml"
    path.write_text(yaml.safe_dump({"extends": BASE.resolve().as_posix(), **SMALL},
                                   sort_keys=False), encoding="utf-8")
    return path


def write_sweep(folder, spec: dict, name: str = "sweep.yaml"):
    path = folder / name
    path.write_text(yaml.safe_dump(spec, sort_keys=False), encoding="utf-8")
    return path
