"""Preview settings and their validation (no VTK here, so the command line can check them cheaply)."""

from __future__ import annotations

import math
from dataclasses import dataclass

from tamkit.errors import UserError
from tamkit.weights import MODES

WEIGHTS_AT = ("fragment", "vertex")
MIPS = ("authored", "auto")


@dataclass(frozen=True)
class PreviewOptions:
    """How the preview shades a mesh.

    Attributes
    ----------
    light_dir : tuple of float
        Direction *towards* the light in world coordinates (normalized on use), fixed in the world.
    tile_factor : float
        Texture coordinates are multiplied by this (the seed's ``_TileFactor``).
    color : tuple of float
        Tint, RGB in [0, 1] (the seed's ``_Color``).
    outline_width : float
        Outline offset as a fraction of the mesh's size (meshes are scaled to extent 1); 0 = no outline.
    outline_color : tuple of float
        Outline RGB in [0, 1].
    weights : {"continuous", "seed"}
        Weight table: the continuous fix, or the published table with its jump in (5, 6].
    weights_at : {"fragment", "vertex"}
        Evaluate the weights per pixel from the interpolated normal, or per vertex as the seed does.
    mips : {"authored", "auto"}
        Sample the TAM's own levels, or mipmaps the GPU generates from level 0.
    mip_view : bool
        Tint each level with its own colour, to show which level the screen samples.
    """

    light_dir: tuple[float, float, float] = (0.5, 0.6, 1.0)
    tile_factor: float = 1.0
    color: tuple[float, float, float] = (1.0, 1.0, 1.0)
    outline_width: float = 0.01
    outline_color: tuple[float, float, float] = (0.0, 0.0, 0.0)
    weights: str = "continuous"
    weights_at: str = "fragment"
    mips: str = "authored"
    mip_view: bool = False

    @property
    def light_unit(self) -> tuple[float, float, float]:
        """The light direction normalized to unit length."""
        n = math.sqrt(sum(c * c for c in self.light_dir))
        return tuple(c / n for c in self.light_dir)  # type: ignore[return-value]


def parse_vector(key: str, text: str, length: int = 3) -> tuple[float, ...]:
    """Parse ``'x,y,z'`` into finite floats; one clear error naming the option otherwise."""
    try:
        values = tuple(float(v) for v in text.split(","))
    except ValueError:
        raise UserError(f"{key}: expected {length} comma-separated numbers, got {text!r}") from None
    if len(values) != length or not all(math.isfinite(v) for v in values):
        raise UserError(f"{key}: expected {length} comma-separated finite numbers, got {text!r}")
    return values


def parse_color(key: str, text: str) -> tuple[float, float, float]:
    """An RGB colour: three numbers in [0, 1], or 0–255 integers, or ``#rrggbb``."""
    text = text.strip()
    if text.startswith("#") and len(text) == 7:
        try:
            return tuple(int(text[i : i + 2], 16) / 255 for i in (1, 3, 5))  # type: ignore[return-value]
        except ValueError:
            pass
        raise UserError(f"{key}: not a colour: {text!r}")
    rgb = parse_vector(key, text)
    if all(0 <= c <= 1 for c in rgb):
        return rgb  # type: ignore[return-value]
    if all(0 <= c <= 255 for c in rgb):
        return tuple(c / 255 for c in rgb)  # type: ignore[return-value]
    raise UserError(f"{key}: colour components must lie in 0..1 (or 0..255), got {text!r}")


def parse_window_size(text: str) -> tuple[int, int]:
    """``WxH`` → (W, H), each 16–8192."""
    try:
        w, h = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise UserError(f"--window-size: expected WIDTHxHEIGHT such as 800x600, got {text!r}") from None
    if not (16 <= w <= 8192 and 16 <= h <= 8192):
        raise UserError(f"--window-size: each side must be 16-8192 pixels, got {text!r}")
    return w, h


def make_options(
    light_dir: str | None = None,
    tile_factor: float | None = None,
    color: str | None = None,
    outline_width: float | None = None,
    outline_color: str | None = None,
    weights: str | None = None,
    weights_at: str | None = None,
    mips: str | None = None,
    mip_view: bool = False,
) -> PreviewOptions:
    """Validated `PreviewOptions` from command-line strings (``None`` = default)."""
    d = PreviewOptions()
    light = d.light_dir if light_dir is None else parse_vector("--light-dir", light_dir)
    if math.sqrt(sum(c * c for c in light)) < 1e-12:
        raise UserError("--light-dir: the light direction must not be zero")
    tile = d.tile_factor if tile_factor is None else tile_factor
    if not (math.isfinite(tile) and 1e-6 <= tile <= 1e6):
        raise UserError(f"--tile-factor: must lie in [1e-6, 1e6], got {tile:g}")
    width = d.outline_width if outline_width is None else outline_width
    if not (math.isfinite(width) and 0 <= width <= 1):
        raise UserError(f"--outline-width: must lie in [0, 1] (a fraction of the mesh's size), got {width:g}")
    for key, value, allowed in (
        ("--weights", weights, MODES),
        ("--weights-at", weights_at, WEIGHTS_AT),
        ("--mips", mips, MIPS),
    ):
        if value is not None and value not in allowed:
            raise UserError(f"{key}: expected one of {', '.join(allowed)}, got {value!r}")
    return PreviewOptions(
        light_dir=light,  # type: ignore[arg-type]
        tile_factor=float(tile),
        color=d.color if color is None else parse_color("--color", color),
        outline_width=float(width),
        outline_color=d.outline_color if outline_color is None else parse_color("--outline-color", outline_color),
        weights=weights or d.weights,
        weights_at=weights_at or d.weights_at,
        mips=mips or d.mips,
        mip_view=mip_view,
    )
