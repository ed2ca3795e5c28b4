import numpy as np
import pytest

from tamkit.config import REFERENCE_LADDER, default_directions, ladder_values, load_config_file, make_config
from tamkit.errors import UserError


def test_defaults():
    cfg = make_config()
    assert (cfg.size, cfg.tones, cfg.seed, cfg.levels) == (512, 6, 0, 10)
    assert cfg.ladder == REFERENCE_LADDER and cfg.style.name == "pencil"
    assert cfg.directions == ((0.0,), (0.0,), (0.0,), (90.0,), (0.0, 90.0), (0.0, 90.0))


def test_ladders():
    assert ladder_values("reference", 6) == REFERENCE_LADDER
    even = ladder_values("even", 8)
    assert even[0] == 92 and even[-1] == 22
    np.testing.assert_allclose(np.diff(even), -10.0)
    ref3 = ladder_values("reference", 3)
    assert ref3[0] == 93.0 and ref3[-1] == 23.9
    cfg = make_config(ladder="90,70,50")
    assert cfg.tones == 3 and cfg.ladder == (90, 70, 50) and cfg.ladder_name == "custom"
    assert make_config({"ladder": [80, 40]}).tones == 2
    assert len(default_directions(16)) == 16


def test_command_line_overrides_file():
    cfg = make_config({"size": 64, "seed": 3, "stroke": {"width": 3}}, size=32)
    assert cfg.size == 32 and cfg.seed == 3 and cfg.style.width == 3


BAD = [
    ({}, {"size": 48}, "size: must be a power of two"),
    ({}, {"size": 4}, "size: must be between 8 and 8192"),
    ({}, {"size": 16384}, "size: must be between 8 and 8192"),
    ({}, {"tones": 1}, "tones: must be between 2 and 16"),
    ({}, {"tones": 17}, "tones: must be between 2 and 16"),
    ({}, {"ladder": "90,90,80"}, "ladder: must darken strictly"),
    ({}, {"ladder": "80,90"}, "ladder: must darken strictly"),
    ({}, {"ladder": "120,50"}, r"ladder: L\* values must lie in \(0, 100\]"),
    ({}, {"ladder": "50,-1"}, r"ladder: L\* values must lie in \(0, 100\]"),
    ({}, {"ladder": "90,x"}, "--ladder: expected one of"),
    ({}, {"ladder": "90,80", "tones": 3}, "ladder: has 2 values but tones is 3"),
    ({}, {"style": "crayon"}, "style: unknown style 'crayon'"),
    ({"stroke": {"width": 0}}, {}, "stroke.width: must be positive"),
    ({"stroke": {"width": -2}}, {}, "stroke.width: must be positive"),
    ({"stroke": {"length_min": 0}}, {}, "stroke.length_min: must be positive"),
    ({"stroke": {"length_max": -0.5}}, {}, "stroke.length_max: must be positive"),
    ({"stroke": {"length_min": 0.9, "length_max": 0.5}}, {}, "exceeds stroke.length_max"),
    ({"stroke": {"darkness": 1.5}}, {}, r"stroke.darkness: must lie in \(0, 1\]"),
    ({"stroke": {"wobble": 1}}, {}, "stroke.wobble: unknown key"),
    ({"colour": 1}, {}, "colour: unknown config key"),
    ({"size": "big"}, {}, "size: expected an integer"),
    ({"size": True}, {}, "size: expected an integer"),
    ({"directions": [[0]]}, {}, "directions: expected a list of 6"),
    ({"candidates": [0, 5]}, {}, "candidates: must be between 1"),
    ({"min_stroke_size": 1024}, {"size": 64}, "min_stroke_size: 1024 exceeds size 64"),
    ({}, {"seed": -1}, "seed: must be between 0"),
]


@pytest.mark.parametrize(("file_values", "cli", "message"), BAD)
def test_bad_settings_name_the_key(file_values, cli, message):
    with pytest.raises(UserError, match=message):
        make_config(file_values, **cli)


def test_config_file_errors(tmp_path):
    with pytest.raises(UserError, match="config file not found"):
        load_config_file(tmp_path / "nope.toml")
    bad = tmp_path / "bad.toml"
    bad.write_text("size = = 3\n")
    with pytest.raises(UserError, match="not valid TOML"):
        load_config_file(bad)
    good = tmp_path / "good.toml"
    good.write_text('size = 64\nstyle = "ink"\n[stroke]\nwidth = 2.5\n')
    cfg = make_config(load_config_file(good))
    assert cfg.size == 64 and cfg.style.name == "ink" and cfg.style.width == 2.5


def test_small_sizes_lower_the_default_min_stroke_size():
    assert make_config(size=8).min_stroke_size == 8
    assert make_config(size=1024).min_stroke_size == 16
