import tomllib

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from tamkit.errors import InputError
from tamkit.generate.config import TamConfig
from tamkit.generate.styles import INTEGER_PARAMETERS, RANGES, STYLES, StrokeStyle
from tamkit.io.settings_file import read_toml, to_toml


@settings(max_examples=40, deadline=None)
@given(
    style=st.sampled_from(list(STYLES)),
    seed=st.integers(0, 2**63 - 1),
    size=st.sampled_from([8, 64, 512]),
    params=st.fixed_dictionaries(
        {
            k: st.integers(lo, hi) if k in INTEGER_PARAMETERS else st.floats(lo, hi)
            for k, (lo, hi) in RANGES.items()
            if "length" not in k
        }
    ),
)
def test_a_config_written_as_toml_reads_back_equal(tmp_path_factory, style, seed, size, params):
    params["patch_size"] = 0.0 if params["patch_size"] < 0.02 else params["patch_size"]  # 0, or 0.02 up
    cfg = TamConfig(size=size, seed=seed, style=StrokeStyle(name=style, **params), ladder="even")
    path = tmp_path_factory.mktemp("t") / "s.toml"
    path.write_text(to_toml(cfg.to_settings(), header="a header\nof two lines"), encoding="utf-8")
    back = TamConfig.from_dict(read_toml(path))
    assert back == cfg
    assert back.to_dict() == cfg.to_dict() | {"ladder_name": "custom"}  # the ladder is written out


def test_strings_are_escaped_and_tables_come_last():
    text = to_toml({"stroke": {"width": 2.0}, "style": 'a "quoted"\nname', "ladder": [90.0, 1e-7]})
    assert tomllib.loads(text) == {"stroke": {"width": 2.0}, "style": 'a "quoted"\nname', "ladder": [90.0, 1e-7]}
    assert text.index("[stroke]") > text.index("style =")


def test_values_toml_cannot_hold_are_refused():
    with pytest.raises(ValueError):
        to_toml({"x": float("nan")})
    with pytest.raises(TypeError):
        to_toml({"x": object()})


def test_a_bad_file_is_one_input_error(tmp_path):
    p = tmp_path / "bad.toml"
    p.write_text("size = = 3\n")
    with pytest.raises(InputError, match="not valid TOML"):
        read_toml(p)


def test_default_directions_are_left_out_so_the_file_takes_other_tone_counts():
    plain = TamConfig(size=32, angle=30.0).to_settings()
    assert "directions" not in plain
    assert TamConfig.from_dict({**plain, "tones": 8, "ladder": "even"}).directions[0] == (30.0,)
    custom = TamConfig(size=32, tones=2, ladder="even", directions=[[10.0], [20.0]]).to_settings()
    assert custom["directions"] == [[10.0], [20.0]]
