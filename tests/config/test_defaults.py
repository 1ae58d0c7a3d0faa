"""The schema's defaults are the values configs/base/paper.yaml writes out (with their sources),
and ``protocol.specimens`` is the number of specimens ``pcdem run`` simulates."""

import pytest

from pcdem_cli.commands.run import specimen_seeds
from pcdem_cli.config import load_config
from pcdem_cli.config.mix import MixConfig
from pcdem_cli.config.yaml_source import read_yaml
from tests.conftest import CONFIGS

PAPER = CONFIGS / "base" / "paper.yaml"


def _leaves(data: dict, path=()):
    for key, value in data.items():
        if isinstance(value, dict):
            yield from _leaves(value, (*path, key))
        else:
            yield (*path, key), value


def _default(path):
    """The schema's default at a dotted path of MixConfig, walking the section models."""
    model = MixConfig
    for key in path[:-1]:
        model = model.model_fields[key].annotation
    field = model.model_fields[path[-1]]
    return field.get_default(call_default_factory=True)


#: what paper.yaml adds to the law: its effects (the schema's bare contact is the law alone,
#: what the two-sphere calibration and the law tests use)
SHIPPED_EFFECTS = {"paste_yield"}


def test_every_value_of_paper_yaml_is_the_schema_default():
    data = read_yaml(PAPER).data  # pcdem's reader: 1.0e5 is a number
    assert set(data["contact"].pop("effects")) == SHIPPED_EFFECTS
    leaves = list(_leaves(data))
    assert len(leaves) > 20  # contact, geometry and protocol values
    for path, value in leaves:
        expected = value if isinstance(value, str) else pytest.approx(value, rel=1e-15)
        assert _default(path) == expected, ".".join(path)


@pytest.mark.parametrize("mix, count", [("G022", 5), ("G015", 5), ("Ca029", 3), ("Cb029", 3)])
def test_protocol_specimens_is_the_default_of_seeds(mix, count):
    cfg = load_config(CONFIGS / f"{mix}.yaml")
    first = cfg.numerics.seed
    assert specimen_seeds(cfg, None) == list(range(first, first + count))
    assert specimen_seeds(cfg, 2) == [first, first + 1]  # --seeds wins
