"""The validation rows of a bed that must stand: settlement at rest, seating, perviousness."""

import pytest

from pcdem_cli.analysis.validation import (
    PERVIOUS_POROSITY,
    SEATING_DIAMETERS,
    SETTLEMENT_AT_REST_MM,
    standing_rows,
)
from pcdem_cli.config import load_config
from pcdem_cli.mix.population import build_population
from tests.conftest import CONFIGS


@pytest.fixture(scope="module")
def g022():
    cfg = load_config(CONFIGS / "G022.yaml")
    return cfg.model_dump(mode="json"), build_population(cfg)


def _specimen(settled, travel, final):
    return {"settlement_at_rest_mm": settled, "plate_travel_to_preload_mm": travel,
            "final_porosity": final}


def test_a_standing_seated_pervious_bed_agrees_on_every_row(g022):
    cfg, pop = g022
    rows = standing_rows(cfg, [_specimen(0.1, 12.0, 0.30), _specimen(0.3, 14.0, 0.28)])
    assert [r["agrees"] for r in rows] == ["yes", "yes", "yes"]
    assert rows[0]["simulated"] == "0.20 ± 0.14"
    design = 1.0 - pop.aggregate_volume_per_m3 - pop.paste_volume_per_m3
    assert f"design void content {design:.3f}" in rows[2]["paper"]


def test_each_fact_fails_on_its_own_and_a_missing_value_is_na(g022):
    cfg, pop = g022
    d_max_mm = max(2.0 * c.outer_radius_m for c in pop.classes) * 1e3
    seat = SEATING_DIAMETERS * d_max_mm
    sinking = standing_rows(cfg, [_specimen(SETTLEMENT_AT_REST_MM + 0.5, 12.0, 0.3)])
    assert [r["agrees"] for r in sinking] == ["no", "yes", "yes"]
    deep = standing_rows(cfg, [_specimen(0.1, seat + 1.0, 0.3)])
    assert [r["agrees"] for r in deep] == ["yes", "no", "yes"]
    dense = standing_rows(cfg, [_specimen(0.1, 12.0, PERVIOUS_POROSITY - 0.01)])
    assert [r["agrees"] for r in dense] == ["yes", "yes", "no"]
    never = standing_rows(cfg, [_specimen(0.1, None, 0.3)])
    assert never[1]["agrees"] == "n/a" and never[1]["simulated"] == "n/a"
