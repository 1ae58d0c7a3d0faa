"""Every mix the project ships loads and validates: the six mixes and their variants (the base,
model and contact files are parts, completed by the mixes that extend them)."""

from pathlib import Path

import pytest

from pcdem_cli.config import load_config

CONFIGS = Path(__file__).resolve().parents[2] / "configs"
MIXES = sorted(CONFIGS.glob("*.yaml")) + sorted((CONFIGS / "variants").glob("*.yaml"))


@pytest.mark.parametrize("path", MIXES, ids=lambda p: p.name)
def test_every_shipped_mix_validates(path):
    assert load_config(path).name


def test_the_per_area_paste_variants_take_the_films_in_their_own_units():
    """film_paste.yaml: K = 1000 on Table 2, no volume yield, the layers' Mohr-Coulomb shear."""
    for name in ("G015_film.yaml", "G017_film.yaml", "G020_film.yaml", "G022_film.yaml",
                 "Ca029_film.yaml", "Cb029_film.yaml"):
        contact = load_config(CONFIGS / "variants" / name).contact
        assert contact.scaling_K == 1000
        assert "paste_yield" not in contact.effects
        bearing = contact.effects["layer_bearing"]
        assert (bearing.yield_stress_Pa, bearing.friction_coefficient) == (5000.0, 0.3)
