"""Stroke model and anti-aliased toroidal rasterizer.

A stroke is a gently bent, optionally wavy, tapered band of ink. Its geometry (centre, angle,
length, bend, waviness) is given in texture units — fractions of the texture's width — so the same
stroke lands in the same place at every mip level; its width is given in **pixels** and is the
same at every level (Praun et al. 2001: finer levels reach a tone with more strokes, not wider
ones).

Ink is multiplicative: a pixel under a stroke keeps ``1 - darkness * coverage`` of its reflectance,
so overlapping strokes only ever darken. Coverage is the exact overlap of the pixel's unit square
with the band measured across and along the stroke's axis (a box-filtered, sub-pixel accurate
edge), and everything wraps around the texture's edges, so every texture tiles without a seam.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass, fields

import numpy as np

#: Columns of a stroke table, in order. Geometry in texture units unless noted.
STROKE_FIELDS: tuple[str, ...] = (
    "tone",  # tone index where the stroke was introduced (0 = lightest)
    "level",  # mip level where it was introduced (0 = full size); drawn into it and every finer one
    "cx",  # centre x, fraction of width, [0, 1)
    "cy",  # centre y, fraction of height, [0, 1)
    "angle",  # radians, counter-clockwise from +x in image coordinates (y down)
    "length",  # fraction of width
    "width",  # pixels, the same at every level
    "darkness",  # ink opacity in (0, 1]
    "bend",  # sagitta of the bend, fraction of the stroke's length (signed)
    "wave_amp",  # amplitude of the waviness, fraction of the stroke's length
    "wave_cycles",  # number of waves along the stroke
    "wave_phase",  # radians
    "taper_start",  # fraction of the length over which the start narrows to the tip width
    "taper_end",  # the same at the end
    "tip",  # width at the very ends, as a fraction of the full width
    "pressure",  # how much lighter the ink is at the very ends (0 = even darkness, 1 = fades to nothing)
)
_COL = {name: i for i, name in enumerate(STROKE_FIELDS)}


@dataclass(frozen=True)
class StrokeStyle:
    """Parameters from which candidate strokes are drawn.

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

    @classmethod
    def field_names(cls) -> list[str]:
        """Names of the style's numeric parameters (everything but ``name``)."""
        return [f.name for f in fields(cls) if f.name != "name"]


#: Built-in styles.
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
}


def sample_strokes(rng: np.random.Generator, style: StrokeStyle, directions_deg: list[float], count: int) -> np.ndarray:
    """Draw ``count`` random candidate strokes of a style.

    Parameters
    ----------
    rng : numpy.random.Generator
        Source of randomness (the only one; the same state gives the same strokes).
    style : StrokeStyle
        Stroke parameters.
    directions_deg : list of float
        Directions to choose from, degrees; each candidate takes one at random plus jitter.
    count : int
        Number of candidates.

    Returns
    -------
    numpy.ndarray
        ``(count, len(STROKE_FIELDS))`` float64 stroke table; ``tone`` and ``level`` are 0.
    """
    u = rng.random((count, 10))
    s = np.zeros((count, len(STROKE_FIELDS)))
    dirs = np.radians(np.asarray(directions_deg, dtype=np.float64))
    pick = np.minimum((u[:, 0] * len(dirs)).astype(np.int64), len(dirs) - 1)
    s[:, _COL["cx"]] = u[:, 1]
    s[:, _COL["cy"]] = u[:, 2]
    s[:, _COL["angle"]] = dirs[pick] + np.radians(style.angle_jitter) * (2 * u[:, 3] - 1)
    s[:, _COL["length"]] = style.length_min + (style.length_max - style.length_min) * u[:, 4]
    s[:, _COL["width"]] = style.width * (1 + style.width_jitter * (2 * u[:, 5] - 1))
    s[:, _COL["darkness"]] = np.clip(style.darkness + style.darkness_jitter * (2 * u[:, 6] - 1), 0.01, 1.0)
    s[:, _COL["bend"]] = style.curvature * (2 * u[:, 7] - 1)
    s[:, _COL["wave_amp"]] = style.waviness * u[:, 8]
    s[:, _COL["wave_cycles"]] = style.wave_cycles
    s[:, _COL["wave_phase"]] = 2 * np.pi * u[:, 9]
    s[:, _COL["taper_start"]] = style.taper_start
    s[:, _COL["taper_end"]] = style.taper_end
    s[:, _COL["tip"]] = style.tip
    s[:, _COL["pressure"]] = style.pressure
    return s


def _offset(stroke: np.ndarray, t: np.ndarray, length_px: float | np.ndarray) -> np.ndarray:
    """Sideways offset of the centre line (pixels) at axis parameter ``t`` in [-1, 1]."""
    bend = stroke[..., _COL["bend"]]
    amp = stroke[..., _COL["wave_amp"]]
    cycles = stroke[..., _COL["wave_cycles"]]
    phase = stroke[..., _COL["wave_phase"]]
    off = bend * (1 - t * t)
    if np.any(amp):
        off = off + amp * np.sin(np.pi * cycles * (t + 1) + phase)
    return length_px * off


@functools.cache
def _axis_points(points: int) -> np.ndarray:
    t = np.linspace(-1.0, 1.0, points)[None, :]
    t.flags.writeable = False
    return t


def centre_line(strokes: np.ndarray, points: int) -> tuple[np.ndarray, np.ndarray]:
    """Points along the centre lines of strokes, in texture units (not wrapped).

    Parameters
    ----------
    strokes : numpy.ndarray
        ``(K, F)`` stroke table.
    points : int
        Points per stroke, evenly spaced from end to end.

    Returns
    -------
    x, y : numpy.ndarray
        ``(K, points)`` coordinates in texture units.
    """
    t = _axis_points(points)
    ang = strokes[:, _COL["angle"], None]
    half = 0.5 * strokes[:, _COL["length"], None]
    off = _offset(strokes[:, None, :], t, 2 * half)
    ux, uy = np.cos(ang), np.sin(ang)
    x = strokes[:, _COL["cx"], None] + t * half * ux - off * uy
    y = strokes[:, _COL["cy"], None] + t * half * uy + off * ux
    return x, y


def rasterize(stroke: np.ndarray, size: int) -> tuple[np.ndarray, np.ndarray]:
    """Rasterize one stroke into a ``size`` × ``size`` toroidal image.

    Parameters
    ----------
    stroke : numpy.ndarray
        One row of a stroke table (see `STROKE_FIELDS`).
    size : int
        Image width and height in pixels.

    Returns
    -------
    index : numpy.ndarray
        Flat pixel indices (row-major) the stroke touches, each once (a stroke longer than the
        image that overlaps itself has its factors multiplied together).
    factor : numpy.ndarray
        ``float32`` reflectance factor ``1 - darkness * coverage`` for each index, in [0, 1).
    """
    n = size
    (_, _, cx, cy, ang, length, width, darkness, bend, amp, cycles, phase, taper_start, taper_end, tip, pressure) = (
        stroke.tolist()
    )
    ux, uy = math.cos(ang), math.sin(ang)
    nx, ny = -uy, ux
    px, py = cx * n, cy * n
    length_px = length * n
    half = 0.5 * length_px
    swap = abs(uy) > abs(ux)  # walk the major axis: columns (x) or, swapped, rows (y)
    if swap:  # swapping both points and vectors leaves every dot product unchanged
        px, py, ux, uy, nx, ny = py, px, uy, ux, ny, nx
    reach = (abs(bend) + abs(amp)) * length_px + 0.5 * width + 1.0
    extent = half * abs(ux) + reach * abs(nx)
    xs = np.arange(math.floor(px - extent), math.ceil(px + extent) + 1)
    # Per column: where the centre line crosses it, its sideways offset, the tapered half-width
    # and the anti-aliased end caps. These vary slowly, so they are evaluated once per column.
    dx = xs + (0.5 - px)
    a = dx * (1.0 / ux)
    t = np.minimum(np.maximum(a * (1.0 / half), -1.0), 1.0)
    off = (bend * length_px) * (1.0 - t * t)
    if amp:
        off += (amp * length_px) * np.sin((math.pi * cycles) * (t + 1.0) + phase)
    yc = (a * uy + py) + off * ny
    q = np.minimum((1.0 + t) * (0.5 / max(taper_start, 1e-6)), (1.0 - t) * (0.5 / max(taper_end, 1e-6)))
    np.minimum(q, 1.0, out=q)
    q *= 2.0 - q  # ease: 0 at the very end, 1 once past the taper
    half_w = (0.5 * width * tip) + (0.5 * width * (1.0 - tip)) * q
    along = np.minimum(a + 0.5, half) - np.maximum(a - 0.5, -half)
    np.maximum(np.minimum(along, 1.0, out=along), 0.0, out=along)
    # Per pixel: signed distance across the (locally straight) band, and its overlap with the
    # pixel's footprint: a box as wide as the unit square's projection on the normal
    # (|nx| + |ny|), exact for axis-aligned strokes and free of the aliasing a unit box has on
    # thin diagonal ones.
    slope = math.atan(4 * abs(bend) + 2 * math.pi * cycles * abs(amp))
    cos_eff = max(math.cos(math.acos(min(abs(ux), 1.0)) + slope), 0.2)
    rows = math.ceil((0.5 * width + 0.75) / cos_eff)
    base = np.floor(yc)
    ys = base + np.arange(-rows, rows + 1.0)[:, None]
    foot = 0.5 * (abs(nx) + abs(ny))
    s = ys * ny
    s += (dx * nx - off) + (0.5 - py) * ny
    cov = np.minimum(s + foot, half_w)
    cov -= np.maximum(s - foot, -half_w)
    cov *= 1.0 / (2 * foot)
    np.minimum(cov, 1.0, out=cov)
    along *= darkness * (1.0 - pressure) + (darkness * pressure) * q  # ink per column: caps x pressure
    cov *= along  # negative only where `cov` is, and those are dropped here
    flat = np.flatnonzero(cov > 0)
    c = flat % len(xs)
    factor = (1.0 - cov.ravel()[flat]).astype(np.float32)
    row = (base[c] + (flat // len(xs) - rows)).astype(np.int64) % n
    col = (xs % n)[c]
    index = col * n + row if swap else row * n + col
    if ys.shape[1] > n or ys.shape[0] > n:  # longer than the image: it wraps onto itself
        order = np.argsort(index, kind="stable")
        index, factor = index[order], factor[order]
        first = np.flatnonzero(np.r_[True, index[1:] != index[:-1]])
        index, factor = index[first], np.multiply.reduceat(factor, first)
    return index, factor


def apply_stroke(image: np.ndarray, index: np.ndarray, factor: np.ndarray) -> None:
    """Multiply a stroke's reflectance factors into a flat float32 image, in place."""
    image[index] *= factor


def render_strokes(strokes: np.ndarray, size: int) -> np.ndarray:
    """Render strokes, in table order, onto white paper.

    Parameters
    ----------
    strokes : numpy.ndarray
        ``(S, F)`` stroke table.
    size : int
        Output width and height.

    Returns
    -------
    numpy.ndarray
        ``(size, size)`` float32 linear reflectance.
    """
    image = np.ones(size * size, dtype=np.float32)
    for stroke in strokes:
        index, factor = rasterize(stroke, size)
        apply_stroke(image, index, factor)
    return image.reshape(size, size)
