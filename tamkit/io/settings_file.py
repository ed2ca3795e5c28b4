"""Reading and writing TOML settings files (their keys are checked by the settings types, not here)."""

from __future__ import annotations

import json
import math
import tomllib
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from tamkit.errors import InputError
from tamkit.io import limits
from tamkit.io.files import describe, read_text
from tamkit.io.jsonfile import nesting_depth


def read_toml(path: Path) -> dict[str, Any]:
    """A TOML file as a dict.

    Raises
    ------
    InputError
        Missing, not a regular file, larger than `tamkit.io.limits.MAX_CONFIG_BYTES`, not UTF-8,
        not valid TOML, or nested deeper than `tamkit.io.limits.MAX_NESTING`.
    """
    name = describe(path)
    text = read_text(path, limits.MAX_CONFIG_BYTES, "config file")
    try:
        values = tomllib.loads(text)
    except RecursionError:
        raise InputError(f"{name}: config file nested too deeply") from None
    except tomllib.TOMLDecodeError as e:
        raise InputError(f"{name}: not valid TOML ({e})") from None
    if nesting_depth(values, limits.MAX_NESTING) > limits.MAX_NESTING:
        raise InputError(f"{name}: config file nested more than {limits.MAX_NESTING} levels deep")
    return values


def _toml_value(value: Any) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int | float):
        if isinstance(value, float) and not math.isfinite(value):
            raise ValueError(f"TOML settings hold finite numbers only, got {value!r}")
        return repr(value)
    if isinstance(value, str):
        return json.dumps(value, ensure_ascii=False)  # a JSON string is a TOML basic string
    if isinstance(value, list | tuple):
        return "[" + ", ".join(_toml_value(v) for v in value) + "]"
    raise TypeError(f"no TOML form for {type(value).__name__}")


def to_toml(values: Mapping[str, Any], header: str = "") -> str:
    """Settings as TOML text: plain keys first, then one ``[table]`` per mapping value, then one
    ``[[table]]`` per mapping in a list of mappings (one level each).

    Examples
    --------
    >>> print(to_toml({"seed": 1, "ladder": [90.0, 60.5], "stroke": {"width": 2.5}}), end="")
    seed = 1
    ladder = [90.0, 60.5]
    <BLANKLINE>
    [stroke]
    width = 2.5
    >>> print(to_toml({"tone_stroke": [{"L": 80.0}, {"L": 40.0, "width": 3}]}), end="")
    <BLANKLINE>
    [[tone_stroke]]
    L = 80.0
    <BLANKLINE>
    [[tone_stroke]]
    L = 40.0
    width = 3
    >>> tomllib.loads(to_toml({"style": 'say "hi"'}))
    {'style': 'say "hi"'}
    """
    lines = [f"# {line}".rstrip() for line in header.splitlines()]
    tables = {k: v for k, v in values.items() if isinstance(v, Mapping)}
    arrays = {
        k: v for k, v in values.items() if isinstance(v, list | tuple) and v and all(isinstance(t, Mapping) for t in v)
    }
    lines += [f"{k} = {_toml_value(v)}" for k, v in values.items() if k not in tables and k not in arrays]
    for name, table in tables.items():
        lines += ["", f"[{name}]"] + [f"{k} = {_toml_value(v)}" for k, v in table.items()]
    for name, array in arrays.items():
        for table in array:
            lines += ["", f"[[{name}]]"] + [f"{k} = {_toml_value(v)}" for k, v in table.items()]
    return "\n".join(lines) + "\n"
