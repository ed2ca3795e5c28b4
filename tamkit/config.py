"""Generator settings: the `TamConfig` record, tone ladders, and validation of user input.

Everything a user can get wrong is checked here, at the boundary, with one clear message that
names the key; the builder trusts what it is given.
"""

from __future__ import annotations

import dataclasses
import math
import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from tamkit.errors import UserError
from tamkit.strokes import STYLES, StrokeStyle

#: L* of the six reference textures (``shared/reference/unity-book-hatch``), lightest first.
REFERENCE_LADDER: tuple[float, ...] = (93.0, 83.2, 71.9, 59.7, 44.1, 23.9)

#: Ends of the evenly spaced ladder, L*.
EVEN_LADDER_RANGE: tuple[float, float] = (92.0, 22.0)

LADDER_NAMES = ("reference", "even")


def ladder_values(name: str, tones: int) -> tuple[float, ...]:
    """Target lightness (L*) of each tone for a named ladder.

    Parameters
    ----------
    name : {"reference", "even"}
        ``reference``: the measured tones of the Unity book's hatch set, resampled linearly
        over the tone index when ``tones`` is not 6. ``even``: evenly spaced from L* 92 to 22.
    tones : int
        Number of tones.

    Returns
    -------
    tuple of float
        Lightest first.
    """
    pos = np.linspace(0.0, 1.0, tones)
    if name == "reference":
        ref = np.asarray(REFERENCE_LADDER)
        values = np.interp(pos, np.linspace(0.0, 1.0, len(ref)), ref)
    else:
        values = EVEN_LADDER_RANGE[0] + (EVEN_LADDER_RANGE[1] - EVEN_LADDER_RANGE[0]) * pos
    return tuple(round(float(v), 6) for v in values)


def default_directions(tones: int, angle: float = 0.0, cross: float = 90.0) -> tuple[tuple[float, ...], ...]:
    """Direction schedule: the lighter half hatches at ``angle``, the darker half adds ``angle + cross``.

    The first darker tone draws only crossing strokes, so the cross-hatching reads at once; later
    tones draw from both directions.
    """
    light = (tones + 1) // 2
    return tuple(
        (angle,) if k < light else (angle + cross,) if k == light else (angle, angle + cross) for k in range(tones)
    )


@dataclass(frozen=True)
class TamConfig:
    """Everything that determines a generated TAM (the same config and seed give the same bytes).

    Attributes
    ----------
    size : int
        Width and height of level 0, a power of two in [8, 8192].
    tones : int
        Number of tones, 2–16.
    seed : int
        Random seed.
    ladder : tuple of float
        Target L* per tone, strictly decreasing, in (0, 100].
    ladder_name : str
        ``reference``, ``even`` or ``custom``.
    style : StrokeStyle
        Stroke parameters.
    directions : tuple of tuple of float
        Per tone, the stroke directions (degrees) its new strokes are drawn from.
    candidates : tuple of int
        Candidates per stroke for the lightest and the darkest tone (geometric in between).
    goodness_scales : int
        Pyramid scales in the goodness (0 = pixel term only; 1–4 add box means over 1/64, 1/32,
        1/16 and 1/8 of the width).
    min_stroke_size : int
        Smallest level that receives strokes; smaller levels are area averages in linear light.
    """

    size: int = 512
    tones: int = 6
    seed: int = 0
    ladder: tuple[float, ...] = REFERENCE_LADDER
    ladder_name: str = "reference"
    style: StrokeStyle = field(default_factory=StrokeStyle)
    directions: tuple[tuple[float, ...], ...] = default_directions(6)
    candidates: tuple[int, int] = (48, 16)
    goodness_scales: int = 4
    min_stroke_size: int = 16

    @property
    def levels(self) -> int:
        """Number of mip levels, full size down to 1×1."""
        return int(self.size).bit_length()

    def level_size(self, level: int) -> int:
        """Width of a level (level 0 is full size)."""
        return self.size >> level

    def to_dict(self) -> dict[str, Any]:
        """Plain, JSON-ready form (the style expanded to its parameters)."""
        d = dataclasses.asdict(self)
        d["ladder"] = list(self.ladder)
        d["directions"] = [list(x) for x in self.directions]
        d["candidates"] = list(self.candidates)
        return d


# ---------------------------------------------------------------------------- validation

_TOP_KEYS = {
    "size",
    "tones",
    "seed",
    "ladder",
    "style",
    "directions",
    "candidates",
    "goodness_scales",
    "min_stroke_size",
    "stroke",
}
_STYLE_KEYS = set(StrokeStyle.field_names())


def parse_ladder(text: str) -> tuple[str, list[float] | None]:
    """Parse ``--ladder``: a ladder name, or comma-separated L* values."""
    text = text.strip()
    if text in LADDER_NAMES:
        return text, None
    try:
        return "custom", [float(v) for v in text.split(",")]
    except ValueError:
        raise UserError(
            f"--ladder: expected one of {', '.join(LADDER_NAMES)} or comma-separated L* values, got {text!r}"
        ) from None


def _require_int(key: str, value: Any, lo: int, hi: int) -> int:
    if isinstance(value, bool) or not isinstance(value, int | np.integer):
        raise UserError(f"{key}: expected an integer, got {value!r}")
    if not lo <= value <= hi:
        raise UserError(f"{key}: must be between {lo} and {hi}, got {value}")
    return int(value)


def _require_number(key: str, value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise UserError(f"{key}: expected a number, got {value!r}")
    if not math.isfinite(value):
        raise UserError(f"{key}: must be finite, got {value!r}")
    return float(value)


def _check_size(key: str, size: int) -> int:
    size = _require_int(key, size, 8, 8192)
    if size & (size - 1):
        raise UserError(f"{key}: must be a power of two between 8 and 8192, got {size}")
    return size


def _check_ladder(ladder: list[float]) -> tuple[float, ...]:
    values = [_require_number("ladder", v) for v in ladder]
    for v in values:
        if not 0.0 < v <= 100.0:
            raise UserError(f"ladder: L* values must lie in (0, 100], got {v:g}")
    for a, b in zip(values, values[1:], strict=False):
        if not b < a:
            raise UserError(f"ladder: must darken strictly from tone to tone (L* decreasing), got {a:g} then {b:g}")
    return tuple(values)


def _check_style(base: StrokeStyle, overrides: dict[str, Any]) -> StrokeStyle:
    values = {}
    for key, value in overrides.items():
        if key not in _STYLE_KEYS:
            raise UserError(f"stroke.{key}: unknown key (known: {', '.join(sorted(_STYLE_KEYS))})")
        values[key] = _require_number(f"stroke.{key}", value)
    style = dataclasses.replace(base, **values)
    positive = ("width", "length_min", "length_max", "wave_cycles")
    for key in positive:
        if getattr(style, key) <= 0:
            raise UserError(f"stroke.{key}: must be positive, got {getattr(style, key):g}")
    unit = ("darkness", "tip")
    for key in unit:
        if not 0 < getattr(style, key) <= 1:
            raise UserError(f"stroke.{key}: must lie in (0, 1], got {getattr(style, key):g}")
    nonneg = (
        "width_jitter",
        "angle_jitter",
        "darkness_jitter",
        "curvature",
        "waviness",
        "taper_start",
        "taper_end",
        "pressure",
    )
    for key in nonneg:
        if getattr(style, key) < 0:
            raise UserError(f"stroke.{key}: must not be negative, got {getattr(style, key):g}")
    if style.pressure > 1:
        raise UserError(f"stroke.pressure: must lie in [0, 1], got {style.pressure:g}")
    if style.width_jitter >= 1:
        raise UserError(f"stroke.width_jitter: must be below 1, got {style.width_jitter:g}")
    if style.length_min > style.length_max:
        raise UserError(f"stroke.length_min ({style.length_min:g}) exceeds stroke.length_max ({style.length_max:g})")
    if style.length_max > 1.0:
        raise UserError(f"stroke.length_max: at most 1.0 (the texture's width), got {style.length_max:g}")
    if style.curvature > 0.25 or style.waviness > 0.1:
        raise UserError("stroke.curvature must be ≤ 0.25 and stroke.waviness ≤ 0.1 (fractions of the length)")
    return style


def load_config_file(path: Path) -> dict[str, Any]:
    """Read a TOML config file into a dict (syntax and readability checked, keys not yet)."""
    try:
        with open(path, "rb") as f:
            return tomllib.load(f)
    except FileNotFoundError:
        raise UserError(f"{path}: config file not found") from None
    except (OSError, UnicodeDecodeError) as e:
        raise UserError(f"{path}: cannot read config file ({e})") from None
    except tomllib.TOMLDecodeError as e:
        raise UserError(f"{path}: not valid TOML ({e})") from None


def make_config(file_values: dict[str, Any] | None = None, **cli: Any) -> TamConfig:
    """Build a validated `TamConfig` from config-file values overlaid with command-line values.

    Parameters
    ----------
    file_values : dict, optional
        Contents of a TOML config file (see ``docs/config.md``).
    **cli
        ``size``, ``tones``, ``seed``, ``ladder`` (str), ``style`` (str); ``None`` means "not given".

    Returns
    -------
    TamConfig

    Raises
    ------
    UserError
        On any invalid or unknown setting, naming the key.
    """
    values = dict(file_values or {})
    for key in values:
        if key not in _TOP_KEYS:
            raise UserError(f"{key}: unknown config key (known: {', '.join(sorted(_TOP_KEYS))})")
    ladder_cli = cli.get("ladder")
    for key, value in cli.items():
        if value is not None and key != "ladder":
            values[key] = value

    size = _check_size("size", values.get("size", 512))
    seed = _require_int("seed", values.get("seed", 0), 0, 2**63 - 1)

    ladder_name, ladder = "reference", None
    if ladder_cli is not None:
        ladder_name, ladder = parse_ladder(ladder_cli)
    elif "ladder" in values:
        raw = values["ladder"]
        if isinstance(raw, str):
            ladder_name, ladder = parse_ladder(raw)
        elif isinstance(raw, list):
            ladder_name, ladder = "custom", raw
        else:
            raise UserError(f"ladder: expected a name or a list of L* values, got {raw!r}")
    if ladder is not None:
        ladder_t = _check_ladder(ladder)
        if "tones" in values and _require_int("tones", values["tones"], 2, 16) != len(ladder_t):
            raise UserError(f"ladder: has {len(ladder_t)} values but tones is {values['tones']}")
        tones = _require_int("tones (length of the ladder)", len(ladder_t), 2, 16)
    else:
        tones = _require_int("tones", values.get("tones", 6), 2, 16)
        ladder_t = ladder_values(ladder_name, tones)

    style_name = values.get("style", "pencil")
    if style_name not in STYLES:
        raise UserError(f"style: unknown style {style_name!r} (known: {', '.join(STYLES)})")
    stroke = values.get("stroke", {})
    if not isinstance(stroke, dict):
        raise UserError("stroke: expected a table of stroke parameters")
    style = _check_style(STYLES[style_name], stroke)

    if "directions" in values:
        raw = values["directions"]
        if not isinstance(raw, list) or len(raw) != tones:
            raise UserError(f"directions: expected a list of {tones} lists of angles (one per tone)")
        directions = []
        for k, entry in enumerate(raw):
            if not isinstance(entry, list) or not entry:
                raise UserError(f"directions[{k}]: expected a non-empty list of angles in degrees")
            directions.append(tuple(_require_number(f"directions[{k}]", a) for a in entry))
        directions_t = tuple(directions)
    else:
        directions_t = default_directions(tones)

    candidates = values.get("candidates", [48, 16])
    if isinstance(candidates, int) and not isinstance(candidates, bool):
        candidates = [candidates, candidates]
    if not isinstance(candidates, list) or len(candidates) != 2:
        raise UserError("candidates: expected an integer or [lightest, darkest]")
    candidates_t = (
        _require_int("candidates", candidates[0], 1, 100000),
        _require_int("candidates", candidates[1], 1, 100000),
    )
    scales = _require_int("goodness_scales", values.get("goodness_scales", 4), 0, 4)
    # the default, 16 px, is lowered to the texture's own size for textures smaller than that
    min_stroke = _check_size("min_stroke_size", values.get("min_stroke_size", min(16, size)))
    if min_stroke > size:
        raise UserError(f"min_stroke_size: {min_stroke} exceeds size {size}")

    return TamConfig(
        size=size,
        tones=tones,
        seed=seed,
        ladder=ladder_t,
        ladder_name=ladder_name,
        style=style,
        directions=directions_t,
        candidates=candidates_t,
        goodness_scales=scales,
        min_stroke_size=min_stroke,
    )
