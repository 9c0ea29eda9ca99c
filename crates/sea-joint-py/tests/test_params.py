import copy
import pickle
import pytest

try:
    import tomllib
except ImportError:  # Python < 3.11
    tomllib = pytest.importorskip("tomli")

import sea_joint as sj


def test_preset_names_and_lookup(preset):
    assert "williamson1995" in sj.PRESET_NAMES
    assert preset.name == "williamson1995"
    assert preset.seed == 1995
    assert preset.gear_ratio == 66.0
    assert preset.reflected_inertia_kg_m2 == pytest.approx(0.03)
    assert "williamson1995" in repr(preset)


def test_unknown_preset_raises_value_error_listing_names():
    with pytest.raises(ValueError, match="williamson1995") as e:
        sj.ActuatorParams.preset("no-such-actuator")
    assert isinstance(e.value, sj.SeaError)
    assert "no-such-actuator" in str(e.value)


def test_toml_round_trip_is_exact(preset):
    text = preset.to_toml()
    back = sj.ActuatorParams.from_toml(text)
    assert back == preset
    assert back.to_toml() == text
    assert tomllib.loads(text)["gearbox"]["ratio"] == 66.0


def test_bad_toml_raises():
    with pytest.raises(ValueError):
        sj.ActuatorParams.from_toml("this is = = not toml")
    with pytest.raises(ValueError):
        sj.ActuatorParams.from_toml('name = "x"\n')  # missing every block


def test_out_of_range_parameter_names_the_field(preset):
    text = preset.to_toml().replace("ratio = 66.0", "ratio = -66.0")
    assert text != preset.to_toml()
    with pytest.raises(ValueError, match="gearbox.ratio"):
        sj.ActuatorParams.from_toml(text)


def test_without_losses_and_passive(preset):
    lossless = preset.without_losses()
    assert lossless != preset
    d = tomllib.loads(lossless.to_toml())
    assert d["gearbox"]["forward_efficiency"] == 1.0
    assert d["friction"]["viscous_nm_s_per_rad"] == 0.0
    assert d["gearbox"]["backlash_rad"] == tomllib.loads(preset.to_toml())["gearbox"]["backlash_rad"]
    passive = lossless.passive()
    dp = tomllib.loads(passive.to_toml())
    assert dp["sensors"]["enabled"] is False and dp["controller"]["enabled"] is False


def test_params_pickle_and_copy(preset):
    for protocol in range(pickle.HIGHEST_PROTOCOL + 1):
        assert pickle.loads(pickle.dumps(preset, protocol)) == preset
    assert copy.copy(preset) == preset
    assert copy.deepcopy(preset) == preset


def test_params_are_immutable(preset):
    with pytest.raises(AttributeError):
        preset.name = "x"
