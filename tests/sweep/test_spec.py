"""The sweep file and its points: modes, ranges, sampling, and one-line errors for every
mistake, all found before anything runs."""

import numpy as np
import pytest

from pcdem_cli.config import load_config
from pcdem_cli.config.loader import load_model
from pcdem_cli.errors import ConfigError
from pcdem_cli.sweep.spec import SweepSpec
from pcdem_cli.sweep.variants import build_variants, expand_points
from tests.conftest import CONFIGS
from tests.sweep.conftest import write_sweep

K = "contact.scaling_K"
MU = "contact.tangential.layer_friction"


def spec_of(**fields) -> SweepSpec:
    return SweepSpec.model_validate({"base": "base.yaml", **fields})


def test_grid_is_the_cartesian_product_in_order():
    spec = spec_of(axes={K: [1e4, 1e5], MU: [0.4, 0.5, 0.6]})
    points = expand_points(spec)
    assert len(points) == 6
    assert points[0] == {K: 1e4, MU: 0.4} and points[1] == {K: 1e4, MU: 0.5}
    assert points[-1] == {K: 1e5, MU: 0.6}


def test_zip_pairs_the_axes():
    spec = spec_of(axes={K: [1e4, 1e5], MU: [0.4, 0.6]}, mode="zip")
    assert expand_points(spec) == [{K: 1e4, MU: 0.4}, {K: 1e5, MU: 0.6}]


def test_ranges_linear_and_log():
    linear = spec_of(axes={MU: {"range": {"start": 0.2, "stop": 0.8, "num": 4}}})
    assert np.allclose([p[MU] for p in expand_points(linear)], [0.2, 0.4, 0.6, 0.8])
    log = spec_of(axes={K: {"range": {"start": 1e3, "stop": 1e6, "num": 4, "scale": "log"}}})
    assert np.allclose([p[K] for p in expand_points(log)], [1e3, 1e4, 1e5, 1e6])


@pytest.mark.parametrize("mode", ["lhs", "sobol"])
def test_sampled_points_lie_in_their_bounds_and_repeat_with_the_seed(mode):
    axes = {K: {"sample": {"low": 1e4, "high": 1e6, "scale": "log"}},
            MU: {"sample": {"low": 0.3, "high": 0.9}}, "contact.law": ["burger", "kelvin_voigt"]}
    spec = spec_of(axes=axes, mode=mode, samples=16, sample_seed=3)
    points = expand_points(spec)
    assert len(points) == 16
    assert all(1e4 <= p[K] <= 1e6 and 0.3 <= p[MU] <= 0.9 for p in points)
    assert {p["contact.law"] for p in points} == {"burger", "kelvin_voigt"}
    assert expand_points(spec) == points
    assert expand_points(spec.model_copy(update={"sample_seed": 4})) != points


def test_latin_hypercube_puts_one_point_in_each_stratum():
    n = 10
    spec = spec_of(axes={MU: {"sample": {"low": 0.0, "high": 1.0}},
                         K: {"sample": {"low": 1.0, "high": 1e10, "scale": "log"}}},
                   mode="lhs", samples=n)
    points = expand_points(spec)
    for values in ([p[MU] for p in points], [np.log10(p[K]) / 10.0 for p in points]):
        assert sorted(int(v * n) for v in values) == list(range(n))


def test_integer_samples_are_whole_numbers():
    spec = spec_of(axes={"numerics.seed": {"sample": {"low": 1, "high": 100, "integer": True}}},
                   mode="lhs", samples=5)
    assert all(isinstance(p["numerics.seed"], int) for p in expand_points(spec))


@pytest.mark.parametrize("fields, message", [
    ({"axes": {}}, "axes: no axis: give at least one config path with its values"),
    ({"axes": {K: []}}, f"axes.{K}.values = []: List should have at least 1 item"),
    ({"axes": {K: [1.0], MU: [0.1, 0.2]}, "mode": "zip"}, "equal length"),
    ({"axes": {K: {"sample": {"low": 1, "high": 2}}}}, "mode grid needs values or a range"),
    ({"axes": {K: [1.0]}, "mode": "lhs"}, "needs samples"),
    ({"axes": {K: {"range": {"start": 1, "stop": 2, "num": 2}}}, "mode": "sobol",
      "samples": 4}, "give contact.scaling_K a sample spec"),
    ({"axes": {K: {"range": {"start": 0, "stop": 2, "num": 2, "scale": "log"}}}},
     "a log range needs start and stop > 0"),
    ({"axes": {K: {"values": [1.0], "range": {"start": 1, "stop": 2, "num": 2}}}},
     "give exactly one of values"),
    ({"axes": {K: [1.0]}, "metrics": ["porosity"]}, "unknown metric porosity; allowed:"),
    ({"axes": {K: [1.0]}, "seeds": 0}, "seeds = 0: Input should be greater than 0"),
])
def test_bad_sweep_files_get_one_line_each(tmp_path, fields, message):
    path = write_sweep(tmp_path, {"base": "base.yaml", **fields})
    with pytest.raises(ConfigError) as err:
        load_model(path, SweepSpec)
    assert len(err.value.lines) == 1
    assert str(path) in err.value.lines[0]
    assert message in err.value.lines[0], err.value.lines


def variants_of(tmp_path, small_base, axes, **fields):
    path = write_sweep(tmp_path, {"base": str(small_base), "axes": axes, **fields})
    return path, build_variants(load_model(path, SweepSpec), path)


def test_unknown_axis_path_is_reported_once_with_what_is_allowed(tmp_path, small_base):
    with pytest.raises(ConfigError) as err:
        variants_of(tmp_path, small_base, {"contact.scalng_K": [1e4, 1e5, 1e6]})
    (line,) = err.value.lines
    assert "axes: contact.scalng_K: unknown config path; allowed at contact: law, scaling_K" \
        in line


def test_a_path_through_a_value_is_reported(tmp_path, small_base):
    with pytest.raises(ConfigError) as err:
        variants_of(tmp_path, small_base, {f"{K}.value": [1.0]})
    assert f"{K} is a value, not a section" in err.value.lines[0]


def test_a_bad_value_names_its_point_and_nothing_else(tmp_path, small_base):
    with pytest.raises(ConfigError) as err:
        variants_of(tmp_path, small_base, {K: [1e4, 1e5, -1.0, 1e6]})
    (line,) = err.value.lines
    assert "point 3 (contact.scaling_K = -1)" in line
    assert "contact.scaling_K = -1.0: Input should be greater than 0" in line


def test_every_bad_point_is_listed_before_anything_runs(tmp_path, small_base):
    values = [1e4 * (k + 1) for k in range(40)]
    values[36] = -5.0
    with pytest.raises(ConfigError) as err:
        variants_of(tmp_path, small_base, {K: values, MU: [0.5, 0.6]})
    assert [line.split(": point ")[1].split(" (")[0] for line in err.value.lines] == ["73", "74"]


def test_a_long_list_of_bad_points_is_capped(tmp_path, small_base):
    with pytest.raises(ConfigError) as err:
        variants_of(tmp_path, small_base, {MU: [-0.1 * (k + 1) for k in range(30)]})
    assert len(err.value.lines) == 21
    assert err.value.lines[-1] == "... and 10 more"


def test_points_giving_the_same_config_are_refused(tmp_path, small_base):
    with pytest.raises(ConfigError) as err:
        variants_of(tmp_path, small_base, {K: [1e5, 100000]})
    assert "point 2 (contact.scaling_K = 100000) gives the same config as point 1" \
        in err.value.lines[0]


def test_a_mapping_value_merges_into_its_section(tmp_path, small_base):
    _, (auto, fixed) = variants_of(tmp_path, small_base, {"numerics.time_step": [
        {"policy": "auto"}, {"policy": "fixed", "fixed_s": 1e-5}]})
    assert auto.config.numerics.time_step.policy == "auto"
    assert fixed.config.numerics.time_step.fixed_s == 1e-5
    assert fixed.config.numerics.time_step.safety_factor == 0.2  # kept from the base


def test_the_base_axis_runs_over_mix_files(tmp_path):
    path = write_sweep(tmp_path, {"axes": {
        "base": [str(CONFIGS / "G015.yaml"), str(CONFIGS / "G022.yaml")], K: [1e4, 1e5]}})
    variants = build_variants(load_model(path, SweepSpec), path)
    assert [v.config.name for v in variants] == ["G0.15", "G0.15", "G0.22", "G0.22"]
    assert variants[3].config.contact.scaling_K == 1e5
    g015 = load_config(CONFIGS / "G015.yaml")
    assert variants[0].config.paste == g015.paste


def test_a_missing_mix_file_names_the_sweep_field(tmp_path):
    path = write_sweep(tmp_path, {"axes": {"base": ["nowhere.yaml"]}})
    with pytest.raises(ConfigError) as err:
        build_variants(load_model(path, SweepSpec), path)
    assert err.value.lines == [f"{path}: axes: base: 'nowhere.yaml' not found (looked for "
                               f"{tmp_path / 'nowhere.yaml'})"]


def test_shipped_example_sweeps_are_valid():
    for path in sorted((CONFIGS / "sweeps").glob("*.yaml")):
        spec = load_model(path, SweepSpec)
        assert build_variants(spec, path), path


def test_a_variant_is_named_by_its_config_not_by_how_it_was_written(tmp_path, small_base):
    """1e5 written as 100000 in the sweep, or set in a mix file that the sweep extends, is the
    same config: the same hash, the same folder (so a rerun finds it)."""
    _, (direct,) = variants_of(tmp_path, small_base, {K: [1e5]})
    other = tmp_path / "other"
    other.mkdir()
    mix = other / "mix.yaml"
    mix.write_text(f"extends: {small_base}\ncontact:\n  scaling_K: 100000\n", encoding="utf-8")
    _, (via_file,) = variants_of(other, mix, {MU: [0.6]})  # 0.6 is the base's value too
    assert via_file.sha256 == direct.sha256 and via_file.name == direct.sha256[:12]
    _, (changed,) = variants_of(tmp_path, small_base, {K: [1.0001e5]})
    assert changed.sha256 != direct.sha256
