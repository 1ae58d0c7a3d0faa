"""``pcdem paper`` on a tiny configuration: the six mixes as the protocol tests' small specimen
(a 60 × 60 mm mould, each specimen a few seconds) and a thinned two-sphere record.

Ca029 is run with Cb029's coarser grading: its own 5-12 mm in the small mould are 285
particles whose pour takes a minute at their small step."""

import csv

import pytest
import yaml

from tests.conftest import CONFIGS, MIXES
from tests.protocols.conftest import SMALL

THIN = 12  # every 12th sample of the shipped two-sphere reference
COARSER = {"Ca029": "Cb029"}


@pytest.fixture(scope="session")
def tiny_configs(tmp_path_factory):
    """A folder of the six mixes, each its shipped config in the small mould, one specimen."""
    folder = tmp_path_factory.mktemp("configs")
    for mix in MIXES:
        small = {**SMALL, "name": f"{mix} small"}
        base = CONFIGS / f"{COARSER.get(mix, mix)}.yaml"
        (folder / f"{mix}.yaml").write_text(yaml.safe_dump(
            {"extends": base.resolve().as_posix(), **small}, sort_keys=False), encoding="utf-8")
    return folder


@pytest.fixture(scope="session")
def thin_two_sphere(tmp_path_factory):
    from pcdem_cli.data import shyshko_reference_csv

    with shyshko_reference_csv().open(encoding="utf-8") as fh:
        rows = list(csv.reader(fh))
    path = tmp_path_factory.mktemp("two_sphere") / "thin.csv"
    with path.open("w", newline="", encoding="utf-8") as fh:
        csv.writer(fh).writerows([rows[0], *rows[1::THIN]])
    return path
