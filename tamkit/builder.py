"""Tonal art map builder (Praun, Hoppe, Webb and Finkelstein, "Real-Time Hatching", 2001).

Tones are filled light → dark, each starting as a copy of the previous one (tone nesting); within a
tone, levels are filled coarse → fine, and every stroke accepted at a level is drawn into that level
and every finer level of the tone (resolution nesting). Each stroke is the best of a set of random
candidates by a goodness that rewards the tone it would add — at every level it is drawn into and
at several blur scales of each — per unit length, so strokes spread evenly.

A level stops as soon as its mean linear luminance reaches the target: a stroke that would overshoot
is shortened to land on the target and is the level's last, so a level can neither run away to black
nor take one stroke too many. Levels smaller than ``min_stroke_size`` are area averages of the next
finer level in linear light, which keeps their mean luminance exactly.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from tamkit.config import TamConfig
from tamkit.strokes import STROKE_FIELDS, apply_stroke, centre_line, rasterize, sample_strokes
from tamkit.tone import lightness_from_luminance, luminance_from_lightness, quantize

_COL = {name: i for i, name in enumerate(STROKE_FIELDS)}

#: Cells per side of the goodness's pyramid levels (the first ``goodness_scales`` are used):
#: box averages over 1/64, 1/32, 1/16 and 1/8 of the width.
_PYRAMID = (64, 32, 16, 8)
#: Weight of the pyramid terms against the pixel term.
_SCALE_WEIGHT = 4.0
#: Points sampled along a candidate's centre line to score it.
_SAMPLES = 16
#: A level is done when it is within this many L* of its target (the shortened last stroke
#: normally lands far closer).
_DONE_L = 0.02

#: A level taking more strokes than would cover it this many times over is declared unreachable.
_MAX_LAYERS = 64

ProgressCallback = Callable[[int, int, int], None]
FootprintCallback = Callable[[int, np.ndarray, np.ndarray], None]


class ToneUnreachableError(Exception):
    """The ink cannot reach a tone's target at some level (e.g. a target below the ink's black)."""


@dataclass
class Tam:
    """A built tonal art map.

    Attributes
    ----------
    config : TamConfig
        The settings it was built from.
    images : list of list of numpy.ndarray
        ``images[tone][level]``: ``uint8`` sRGB code values, ``size >> level`` square.
    strokes : numpy.ndarray
        ``(S, len(STROKE_FIELDS))`` stroke table in the order the strokes were accepted.
    stroke_levels : int
        Levels ``0 .. stroke_levels - 1`` carry strokes; the rest are area averages.
    """

    config: TamConfig
    images: list[list[np.ndarray]]
    strokes: np.ndarray
    stroke_levels: int


def stroke_level_count(config: TamConfig) -> int:
    """Number of levels, from full size down, that receive strokes."""
    return sum(1 for j in range(config.levels) if config.level_size(j) >= config.min_stroke_size)


def candidate_count(config: TamConfig, tone: int) -> int:
    """Candidates per stroke for a tone: geometric from ``candidates[0]`` (lightest) to ``[1]``."""
    light, dark = config.candidates
    f = tone / max(config.tones - 1, 1)
    return max(1, int(round(light * (dark / light) ** f)))


class _Level:
    """One level of the tone column being built: its image and its box pyramid of cell sums."""

    def __init__(self, image: np.ndarray, size: int, scales: int):
        self.size = size
        self.image = image  # flat float32, linear reflectance, drawn into in place
        self.total = float(image.sum(dtype=np.float64))
        # (pixels per cell, cells per side, cell sums) for each pyramid level used
        self.pyramid = []
        for cells in sorted({min(size, c) for c in _PYRAMID[:scales]}, reverse=True):
            px = size // cells
            sums = image.reshape(cells, px, cells, px).sum(axis=(1, 3), dtype=np.float64).ravel()
            self.pyramid.append((px, cells, sums))

    @property
    def mean(self) -> float:
        return self.total / (self.size * self.size)

    def add(self, index: np.ndarray, factor: np.ndarray) -> None:
        """Draw a rasterized stroke into the image and its pyramid."""
        before = self.image[index]
        apply_stroke(self.image, index, factor)
        removed = before.astype(np.float64) - self.image[index]
        self.total -= float(removed.sum())
        if self.pyramid:
            row, col = np.divmod(index, self.size)
            for px, cells, sums in self.pyramid:
                cell = (row // px) * cells + col // px
                sums -= np.bincount(cell, weights=removed, minlength=cells * cells)


def _score(levels: list[_Level], candidates: np.ndarray) -> np.ndarray:
    """Goodness of candidates: how much tone they would add, per unit length.

    Sampled along each centre line at every level the stroke would be drawn into: the reflectance
    under it (drawing over ink adds nothing) plus, with weight ``_SCALE_WEIGHT``, the local mean
    reflectance at each pyramid scale (a stroke beside existing ones adds less where the tone is
    measured coarsely). Averaging over a fixed number of points makes it per unit length.
    """
    x, y = centre_line(candidates, _SAMPLES)
    acc = np.zeros(x.shape)
    for lv in levels:
        xi = np.floor(x * lv.size).astype(np.int64) % lv.size
        yi = np.floor(y * lv.size).astype(np.int64) % lv.size
        acc += lv.image[yi * lv.size + xi]
        for px, cells, sums in lv.pyramid:
            acc += (_SCALE_WEIGHT / (px * px)) * sums[(yi // px) * cells + xi // px]
    return acc.sum(axis=1)


def _land(stroke: np.ndarray, level: _Level, gap: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Shorten a stroke so that the luminance it removes at ``level`` equals ``gap``.

    Returns the shortened stroke and its rasterization. Secant steps on the length; the removed
    luminance grows monotonically with length, so this converges in a few steps.
    """
    n2 = level.size * level.size
    image = level.image
    full = stroke[_COL["length"]]

    def removed(length: float) -> tuple[float, np.ndarray, np.ndarray, np.ndarray]:
        s = stroke.copy()
        s[_COL["length"]] = length
        idx, fac = rasterize(s, level.size)
        return float((image[idx] * (1.0 - fac.astype(np.float64))).sum()) / n2, s, idx, fac

    lo, d_lo = 0.0, 0.0
    hi, (d_hi, s, idx, fac) = full, removed(full)
    best = (abs(d_hi - gap), s, idx, fac)
    for _ in range(8):
        length = lo + (hi - lo) * (gap - d_lo) / max(d_hi - d_lo, 1e-30)
        length = min(max(length, lo + 1e-4 * (hi - lo)), hi)
        d, s, idx, fac = removed(length)
        if abs(d - gap) < best[0]:
            best = (abs(d - gap), s, idx, fac)
        if abs(d - gap) <= 1e-4 * gap:
            break
        if d > gap:
            hi, d_hi = length, d
        else:
            lo, d_lo = length, d
    return best[1], best[2], best[3]


def area_average(image: np.ndarray) -> np.ndarray:
    """Halve a square image by 2×2 box averaging (in whatever space the values are: use linear)."""
    n = image.shape[0] // 2
    return image.reshape(n, 2, n, 2).mean(axis=(1, 3), dtype=np.float64).astype(np.float32)


def build_tam(
    config: TamConfig, progress: ProgressCallback | None = None, on_full_size: FootprintCallback | None = None
) -> Tam:
    """Build a tonal art map.

    Parameters
    ----------
    config : TamConfig
        Validated settings (see `tamkit.config.make_config`).
    progress : callable, optional
        Called as ``progress(tone, level, done)`` after each level is filled, where ``done`` counts
        filled levels so far out of ``config.tones * stroke_level_count(config)``.
    on_full_size : callable, optional
        Called as ``on_full_size(tone, index, factor)`` with each stroke's rasterized footprint
        as it is drawn into level 0, in stroke-table order (e.g. `tamkit.analysis.RandomPlacement.add`).

    Returns
    -------
    Tam

    Raises
    ------
    ToneUnreachableError
        If the ink cannot darken a level to its target.

    Examples
    --------
    >>> from tamkit.config import make_config
    >>> tam = build_tam(make_config(size=32, tones=2, ladder="90,70"))
    >>> [img.shape for img in tam.images[1]]
    [(32, 32), (16, 16), (8, 8), (4, 4), (2, 2), (1, 1)]
    """
    rng = np.random.default_rng(config.seed)
    n_stroke = stroke_level_count(config)
    sizes = [config.level_size(j) for j in range(config.levels)]
    column = [np.ones(s * s, dtype=np.float32) for s in sizes[:n_stroke]]
    strokes: list[np.ndarray] = []
    images: list[list[np.ndarray]] = []
    done = 0
    for tone in range(config.tones):
        target = float(luminance_from_lightness(config.ladder[tone]))
        tol = float(luminance_from_lightness(config.ladder[tone] + _DONE_L)) - target
        count = candidate_count(config, tone)
        levels = [_Level(img, s, config.goodness_scales) for img, s in zip(column, sizes, strict=False)]
        for m in reversed(range(n_stroke)):
            lv = levels[m]
            scored = levels[: m + 1]
            accepted = 0
            # more strokes than would cover the level _MAX_LAYERS times over: the ink can't get there
            max_strokes = int(np.ceil(_MAX_LAYERS * lv.size / (config.style.width * config.style.length_min)))
            while lv.mean - target > tol:
                cand = sample_strokes(rng, config.style, list(config.directions[tone]), count)
                best = cand[int(np.argmax(_score(scored, cand)))]
                idx, fac = rasterize(best, lv.size)
                gap = lv.mean - target
                gain = float((lv.image[idx] * (1.0 - fac.astype(np.float64))).sum()) / (lv.size * lv.size)
                last = gain > gap
                if last:
                    best, idx, fac = _land(best, lv, gap)
                accepted += 1
                if accepted > max_strokes:
                    raise ToneUnreachableError(
                        f"tone {tone} (L* {config.ladder[tone]:g}) not reached at level {m} ({lv.size}px) after "
                        f"{max_strokes} strokes (L* {float(lightness_from_luminance(lv.mean)):.2f}): the ink is too "
                        "light for this target; raise stroke.darkness or lighten the ladder"
                    )
                best = best.copy()
                best[_COL["tone"]], best[_COL["level"]] = tone, m
                strokes.append(best)
                lv.add(idx, fac)
                for j in reversed(range(m)):
                    idx, fac = rasterize(best, sizes[j])
                    levels[j].add(idx, fac)
                if on_full_size is not None:
                    on_full_size(tone, idx, fac)
                if last:
                    break
            done += 1
            if progress is not None:
                progress(tone, m, done)
        # copy: the next tone starts from this one and draws over its own arrays
        linear = [img.reshape(s, s).copy() for img, s in zip(column, sizes, strict=False)]
        while len(linear) < len(sizes):
            linear.append(area_average(linear[-1]))
        images.append([quantize(img) for img in linear])
    table = np.array(strokes) if strokes else np.zeros((0, len(STROKE_FIELDS)))
    return Tam(config=config, images=images, strokes=table, stroke_levels=n_stroke)
