"""Stroke styles: the parameters from which candidate strokes are drawn, and the built-in ones.

Each parameter has a range the builder can honour in bounded time and memory; `StrokeStyle`
checks them itself (``docs/config.md`` lists them).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import Any

from tamkit import _checks
from tamkit.errors import SettingError

#: Allowed range of each numeric parameter (inclusive).
RANGES: dict[str, tuple[float, float]] = {
    "width": (0.25, 32.0),
    "width_jitter": (0.0, 0.9),
    "length_min": (0.001, 1.0),
    "length_max": (0.001, 1.0),
    "angle_jitter": (0.0, 90.0),
    "darkness": (0.05, 1.0),
    "darkness_jitter": (0.0, 1.0),
    "curvature": (0.0, 0.25),
    "waviness": (0.0, 0.1),
    "wave_cycles": (0.0, 32.0),
    "taper_start": (0.0, 1.0),
    "taper_end": (0.0, 1.0),
    "tip": (0.01, 1.0),
    "pressure": (0.0, 1.0),
    "pressure_shape": (-1.0, 1.0),
    "blob": (0.0, 1.0),
    "width_wobble": (0.0, 0.9),
    "grain": (0.0, 1.0),
    "grain_scale": (0.5, 16.0),
    "patch_size": (0.0, 0.5),
    "patch_spread": (0.0, 90.0),
    "cross_weight": (0.0, 100.0),
    "batch": (1, 64),
}

#: Smallest patch (a fraction of the texture's width) other than 0 (no patches).
MIN_PATCH = 0.02

#: Parameters that take whole numbers.
INTEGER_PARAMETERS = ("batch",)


#: How much wider a blob makes the stroke where the pen lands, at full strength.
BLOB_WIDEN = 0.6


@dataclass(frozen=True)
class StrokeStyle:
    """Parameters from which candidate strokes are drawn.

    Every numeric field is checked against `RANGES` on construction; a bad one raises
    `tamkit.errors.SettingError` naming it (``stroke.width`` and so on, as in the config file).

    Attributes
    ----------
    name : str
        Style name.
    width : float
        Stroke width in pixels (every level).
    width_jitter : float
        Relative random variation of the width (0.1 = ±10 %).
    length_min, length_max : float
        Stroke length range, fractions of the texture width.
    angle_jitter : float
        Random deviation from the scheduled direction, degrees (±).
    darkness : float
        Ink opacity in (0, 1].
    darkness_jitter : float
        Random variation of the darkness (absolute, ±).
    curvature : float
        Largest bend sagitta as a fraction of length (random sign and size up to this).
    waviness : float
        Largest wave amplitude as a fraction of length.
    wave_cycles : float
        Waves along one stroke.
    taper_start, taper_end : float
        Fractions of the length over which each end narrows.
    tip : float
        Width at the very ends as a fraction of the full width.
    pressure : float
        Pen pressure falling off towards the ends, over the same taper lengths: the ink at the very
        ends is this fraction lighter (0 = even darkness along the stroke).
    pressure_shape : float
        Asymmetric pressure, −1 to 1: 1 is a stroke that starts light and ends heavy (the ink
        rises linearly to full along it), −1 one that starts heavy and lifts off; 0 is even.
    blob : float
        A heavier spot where the pen lands, 0 to 1: up to twice the ink and 1.6 times the width
        over about one stroke width from the start.
    width_wobble : float
        How much the width varies along the stroke, 0 to 0.9 (a fraction of the width, as the
        pen's pressure changes).
    grain : float
        Paper tooth, 0 to 1: how much less ink the paper's valleys take than its peaks
        (`tamkit.generate.paper`; the same paper under every tone and level).
    grain_scale : float
        Size of the paper's tooth at full size, pixels (0.5 to 16).
    patch_size : float
        Hand hatching's patches: the texture is split into patches about this wide (a fraction of
        its width; 0 = no patches), and each direction family's strokes in a patch share one
        angle, offset from the family's by up to ±``patch_spread`` degrees.
    patch_spread : float
        Largest turn of a patch from its family's direction, degrees.
    cross_weight : float
        Where a tone draws its new strokes from several direction layers (the schedule's
        crossing and diagonal layers, once open), each later layer's weight against the first's
        in the candidates: 1 draws them evenly, 0 only the first (the hatching direction), 9 nine
        crossing candidates to one hatching candidate. The best of each round is kept, so the
        kept strokes' mix follows but is not the same. The first tone of a layer draws that layer
        alone either way, unless the config's ``layer_alone`` is off.
    batch : int
        Strokes taken from each round of candidates, best first, 1 to 64 (1 = one per round, as
        Praun et al.). Styles of many small strokes (stipple, sketchy patches) draw several per
        round of ``batch`` times the candidates, which keeps them fast.

    Examples
    --------
    >>> StrokeStyle(width=3.0).width
    3.0
    >>> StrokeStyle(width=0.0)
    Traceback (most recent call last):
    ...
    tamkit.errors.SettingError: stroke.width: must lie in [0.25, 32], got 0
    """

    name: str = "pencil"
    width: float = 2.0
    width_jitter: float = 0.15
    length_min: float = 0.3
    length_max: float = 0.8
    angle_jitter: float = 3.0
    darkness: float = 0.8
    darkness_jitter: float = 0.1
    curvature: float = 0.01
    waviness: float = 0.002
    wave_cycles: float = 2.0
    taper_start: float = 0.15
    taper_end: float = 0.25
    tip: float = 0.3
    pressure: float = 0.4
    pressure_shape: float = 0.0
    blob: float = 0.0
    width_wobble: float = 0.0
    grain: float = 0.0
    grain_scale: float = 1.5
    patch_size: float = 0.0
    patch_spread: float = 0.0
    cross_weight: float = 1.0
    batch: int = 1

    def __post_init__(self) -> None:
        if not isinstance(self.name, str) or not self.name:
            raise SettingError("style", f"a style's name must be a non-empty string, got {_checks.short(self.name)}")
        for key, (lo, hi) in RANGES.items():
            check = _checks.integer if key in INTEGER_PARAMETERS else _checks.number
            object.__setattr__(self, key, check(f"stroke.{key}", getattr(self, key), lo, hi))
        if 0.0 < self.patch_size < MIN_PATCH:  # at most 50 x 50 patches
            raise SettingError(
                "stroke.patch_size", f"must be 0 (no patches) or {MIN_PATCH:g} to 0.5, got {self.patch_size:g}"
            )
        if self.length_min > self.length_max:
            raise SettingError(
                "stroke.length_min", f"{self.length_min:g} exceeds stroke.length_max ({self.length_max:g})"
            )

    @property
    def widest(self) -> float:
        """The widest a stroke of this style gets, px: the width at its jitter's top, widened by
        the wobble and a full blob."""
        return self.width * (1 + self.width_jitter) * (1 + self.width_wobble) * (1 + BLOB_WIDEN * self.blob)

    @classmethod
    def field_names(cls) -> list[str]:
        """Names of the style's numeric parameters (everything but ``name``)."""
        return [f.name for f in dataclasses.fields(cls) if f.name != "name"]

    def with_overrides(self, overrides: dict[str, Any]) -> StrokeStyle:
        """This style with some parameters changed (a config file's ``[stroke]`` table).

        Raises
        ------
        SettingError
            An unknown key or a value out of range.
        """
        known = self.field_names()
        for key in overrides:
            if key not in known:
                raise SettingError(f"stroke.{key}", f"unknown key (known: {', '.join(sorted(known))})")
        return dataclasses.replace(self, **overrides)

    def to_dict(self) -> dict[str, Any]:
        """Plain, JSON-ready form."""
        return dataclasses.asdict(self)


#: Built-in styles, by name.
STYLES: dict[str, StrokeStyle] = {
    "pencil": StrokeStyle(),
    "ink": StrokeStyle(
        name="ink",
        width=1.6,
        width_jitter=0.05,
        length_min=0.35,
        length_max=0.9,
        angle_jitter=2.0,
        darkness=0.97,
        darkness_jitter=0.02,
        curvature=0.02,
        waviness=0.0,
        wave_cycles=1.0,
        taper_start=0.05,
        taper_end=0.35,
        tip=0.15,
        pressure=0.0,
    ),
    "soft-pencil": StrokeStyle(
        name="soft-pencil",
        width=3.0,
        width_jitter=0.3,
        length_min=0.25,
        length_max=0.6,
        angle_jitter=5.0,
        darkness=0.55,
        darkness_jitter=0.2,
        curvature=0.02,
        waviness=0.004,
        taper_start=0.25,
        taper_end=0.3,
        pressure=0.5,
        width_wobble=0.25,
        grain=0.45,
        grain_scale=0.8,
    ),
    "hard-pencil": StrokeStyle(
        name="hard-pencil",
        width=1.2,
        width_jitter=0.1,
        length_min=0.4,
        length_max=0.9,
        angle_jitter=2.0,
        darkness=0.5,
        darkness_jitter=0.1,
        curvature=0.005,
        waviness=0.001,
        taper_start=0.1,
        taper_end=0.2,
        tip=0.5,
        pressure=0.3,
        grain=0.25,
        grain_scale=0.6,
    ),
    "ink-pen": StrokeStyle(
        name="ink-pen",
        width=1.4,
        width_jitter=0.05,
        length_min=0.3,
        length_max=0.7,
        angle_jitter=2.0,
        darkness=1.0,
        darkness_jitter=0.0,
        curvature=0.01,
        waviness=0.0,
        taper_start=0.02,
        taper_end=0.3,
        tip=0.2,
        pressure=0.0,
        pressure_shape=-0.1,
        blob=0.4,
    ),
    "ballpoint": StrokeStyle(
        name="ballpoint",
        width=1.0,
        width_jitter=0.1,
        length_min=0.15,
        length_max=0.4,
        angle_jitter=6.0,
        darkness=0.85,
        darkness_jitter=0.1,
        curvature=0.04,
        waviness=0.01,
        wave_cycles=1.5,
        taper_start=0.1,
        taper_end=0.1,
        tip=0.6,
        pressure=0.2,
        blob=0.8,
        width_wobble=0.15,
    ),
    "charcoal": StrokeStyle(
        name="charcoal",
        width=5.0,
        width_jitter=0.3,
        length_min=0.2,
        length_max=0.5,
        angle_jitter=8.0,
        darkness=0.7,
        darkness_jitter=0.2,
        curvature=0.03,
        taper_start=0.3,
        taper_end=0.3,
        tip=0.4,
        pressure=0.6,
        width_wobble=0.3,
        grain=0.6,
        grain_scale=0.7,
    ),
    "sketchy": StrokeStyle(
        name="sketchy",
        width=1.6,
        width_jitter=0.2,
        length_min=0.06,
        length_max=0.14,
        angle_jitter=4.0,
        darkness=0.9,
        darkness_jitter=0.1,
        curvature=0.03,
        taper_start=0.2,
        taper_end=0.35,
        pressure=0.3,
        pressure_shape=-0.3,
        patch_size=0.18,
        patch_spread=40.0,
        batch=8,
    ),
    "stipple": StrokeStyle(
        name="stipple",
        width=4.5,
        width_jitter=0.25,
        length_min=0.009,
        length_max=0.011,
        angle_jitter=90.0,
        darkness=0.95,
        darkness_jitter=0.05,
        curvature=0.0,
        waviness=0.0,
        taper_start=0.5,
        taper_end=0.5,
        tip=0.7,
        pressure=0.0,
        batch=48,
    ),
}


def style_named(name: Any) -> StrokeStyle:
    """A built-in style by name.

    Raises
    ------
    SettingError
        Not a string, or no such style.
    """
    if not isinstance(name, str):
        raise SettingError("style", f"expected a style name, got {_checks.short(name)}")
    if name not in STYLES:
        raise SettingError("style", f"unknown style {_checks.short(name)} (known: {', '.join(STYLES)})")
    return STYLES[name]
