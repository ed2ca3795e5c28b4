"""Figures of merit of hatch images: evenness, seams, nesting.

All functions take linear luminance (or 8-bit code) arrays and know nothing of how they were made,
so they judge tamkit's output and anyone else's by the same rules.
"""

from __future__ import annotations

import numpy as np

from tamkit.strokes import STROKE_FIELDS, rasterize

_COL = {name: i for i, name in enumerate(STROKE_FIELDS)}

#: Gaussian blur of the uniformity figure, as a fraction of the image width.
UNIFORMITY_SIGMA = 1 / 16


def toroidal_blur(image: np.ndarray, sigma: float) -> np.ndarray:
    """Gaussian blur with wrap-around edges (the image is a tile), ``sigma`` in pixels."""
    h, w = image.shape
    fy = np.fft.fftfreq(h)[:, None]
    fx = np.fft.rfftfreq(w)[None, :]
    spectrum = np.exp(-2 * np.pi**2 * sigma**2 * (fx**2 + fy**2))
    return np.fft.irfft2(np.fft.rfft2(image) * spectrum, s=image.shape)


def uniformity(luminance: np.ndarray) -> float:
    """Coefficient of variation of the local mean luminance (lower is more even).

    The local mean is a toroidal Gaussian blur with sigma = width / 16 of the linear luminance;
    the figure is its standard deviation over its mean. 0 for a perfectly even tone.
    """
    local = toroidal_blur(np.asarray(luminance, dtype=np.float64), UNIFORMITY_SIGMA * luminance.shape[1])
    mean = local.mean()
    return float(local.std() / mean) if mean > 0 else 0.0


class RandomPlacement:
    """Each tone's full-size level redrawn with the same strokes at random places.

    The baseline that tamkit's placement must beat on `uniformity`. Strokes are fed in the order
    they were drawn into level 0, as rasterized footprints; each footprint is moved by a random
    whole-pixel offset (the image is a torus, so a moved footprint is exactly the same stroke drawn
    elsewhere). The builder can feed the footprints it draws anyway (see
    `tamkit.builder.build_tam`'s ``on_full_size``); `random_placement` rasterizes them afresh and
    gives the same images bit for bit.
    """

    def __init__(self, size: int, tones: int, seed: int = 0):
        self.size, self.tones = size, tones
        self._rng = np.random.default_rng(seed)
        self._image = np.ones(size * size, dtype=np.float32)
        self._done: list[np.ndarray] = []

    def add(self, tone: int, index: np.ndarray, factor: np.ndarray) -> None:
        """Draw one footprint (flat ``index``, ``factor`` as from `tamkit.strokes.rasterize`) of a tone."""
        while len(self._done) < tone:
            self._done.append(self._image.reshape(self.size, self.size).copy())
        dy, dx = self._rng.integers(0, self.size, 2).tolist()
        row, col = np.divmod(index, self.size)
        moved = ((row + dy) % self.size) * self.size + (col + dx) % self.size
        self._image[moved] *= factor

    def images(self) -> list[np.ndarray]:
        """Per tone, the float32 linear reflectance of its randomly placed strokes."""
        out = list(self._done)
        while len(out) < self.tones:
            out.append(self._image.reshape(self.size, self.size).copy())
        return out


def random_placement(strokes: np.ndarray, size: int, tones: int, seed: int = 0) -> list[np.ndarray]:
    """`RandomPlacement` images of a stroke table (rows in the order they were drawn)."""
    rp = RandomPlacement(size, tones, seed)
    for stroke in strokes:
        rp.add(int(stroke[_COL["tone"]]), *rasterize(stroke, size))
    return rp.images()


def seam_ratio(code: np.ndarray) -> float:
    """How much the wrap-around edges stand out: about 1 for a seamless tile.

    For each axis, the mean absolute step across the wrap edge (last column → first, last row →
    first) over the median of the same step taken between every pair of neighbouring lines; the
    larger of the two axes. A tile cut from a larger image without care cuts its strokes at the edge
    and scores far above 1 (30–50 for crops of horizontal hatching); seamless tiles of 64 px and
    more stay below about 2.5. Dense cross-hatching can hide a seam from this figure.
    """
    v = np.asarray(code, dtype=np.float64)
    cols = np.abs(v - np.roll(v, 1, axis=1)).mean(axis=0)  # cols[c]: step from column c-1 to c
    rows = np.abs(v - np.roll(v, 1, axis=0)).mean(axis=1)
    out = 0.0
    for steps in (cols, rows):
        typical = float(np.median(steps))
        if typical > 0:
            out = max(out, float(steps[0]) / typical)
        elif steps[0] > 0:
            return float("inf")
    return out if out > 0 else 1.0


def nesting_violations(lighter: np.ndarray, darker: np.ndarray, tolerance: float = 0.0) -> float:
    """Fraction of pixels where the darker tone is lighter than the lighter tone by more than ``tolerance``.

    0 for a nested pair. Inputs are code values on the same scale (e.g. 0–255); a small tolerance
    absorbs lossy-compression noise.
    """
    return float(np.mean(np.asarray(darker, dtype=np.float64) > np.asarray(lighter, dtype=np.float64) + tolerance))
