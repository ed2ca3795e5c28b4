"""The baseline tamkit's stroke placement must beat: the same strokes, placed at random."""

from __future__ import annotations

import numpy as np

from tamkit.names import STROKE_COLUMN


class RandomPlacement:
    """Each tone's full-size level redrawn with the same strokes at random places.

    The baseline that tamkit's placement must beat on `tamkit.measurement.metrics.uniformity`.
    Strokes are fed in the order they were drawn into level 0, as rasterized footprints; each
    footprint is moved by a random whole-pixel offset (the image is a torus, so a moved footprint
    is exactly the same stroke drawn elsewhere). The builder can feed the footprints it draws
    anyway (see `tamkit.generate.builder.build_tam`'s ``on_full_size``); `random_placement`
    rasterizes them afresh and gives the same images bit for bit.
    """

    def __init__(self, size: int, tones: int, seed: int = 0):
        self.size, self.tones = size, tones
        self._rng = np.random.default_rng(seed)
        self._image = np.ones(size * size, dtype=np.float32)
        self._done: list[np.ndarray] = []

    def add(self, tone: int, index: np.ndarray, factor: np.ndarray) -> None:
        """Draw one footprint (flat ``index``, ``factor`` as from `rasterize`) of a tone."""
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
    from tamkit.generate.strokes import rasterize  # numba's kernels: loaded only when there are strokes

    rp = RandomPlacement(size, tones, seed)
    for stroke in strokes:
        rp.add(int(stroke[STROKE_COLUMN["tone"]]), *rasterize(stroke, size))
    return rp.images()
