"""Drawn or scanned hatching samples as tamkit measures them: luminance relative to the paper.

A scan is a photograph of paper: its white is neither code 255 nor neutral (a cream sheet, a
warm lamp). `read_sample` estimates the paper's colour from the brightest pixels of the image
(the median of those within 10 % of its 99.9th percentile of luminance),
adapts the image's colours from that white to D65 (colour-science's von Kries transform with
CAT02 cone responses), and gives luminance relative to the paper (paper = 1) and CIE L* relative
to it — the same L* (of the mean linear luminance) tamkit's tone targets use.

Examples
--------
>>> rgb = np.full((160, 160, 3), (235, 225, 200), np.uint8)   # cream paper
>>> rgb[::8] = (60, 55, 50)                                    # a ruled line every 8 rows
>>> s = sample_from_array(rgb, "ruled")
>>> round(float(s.luminance[1:8].mean()), 3), round(float(s.luminance[0].mean()), 3)
(1.0, 0.052)
>>> round(s.L, 1)
95.2
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from tamkit.colour import luminance_to_lightness, srgb_to_linear
from tamkit.errors import InputError
from tamkit.io.files import describe
from tamkit.io.images import read_image

#: Smallest side a sample may have, pixels.
MIN_SAMPLE_SIZE = 128
#: The paper: the pixels within `PAPER_BAND` of the brightest ones (this percentile of luminance,
#: so a few bright specks do not count); their median colour. Dark tones show little paper, so the
#: band is near the top rather than a fixed share of the pixels.
PAPER_PERCENTILE = 99.9
PAPER_BAND = 0.9
#: A sample whose darkest percent is within this of the paper (relative luminance) has no strokes.
MIN_CONTRAST = 0.08


@dataclass(frozen=True)
class Sample:
    """A sample normalised to its paper.

    Attributes
    ----------
    name : str
        Where it came from (for messages and tables).
    luminance : numpy.ndarray
        ``(H, W)`` float64 linear luminance relative to the paper, in [0, 1].
    paper_rgb : tuple of float
        The paper's estimated colour, linear RGB (before adaptation).
    L : float
        CIE L* of the mean luminance, relative to the paper.
    """

    name: str
    luminance: np.ndarray
    paper_rgb: tuple[float, float, float]
    L: float

    @property
    def code(self) -> np.ndarray:
        """8-bit sRGB code values of the normalised luminance (what a grey texture of it would hold)."""
        from tamkit.colour import linear_to_code

        return linear_to_code(self.luminance)


def _linear_rgb(image: np.ndarray) -> np.ndarray:
    """Linear RGB in [0, 1], (H, W, 3); grey is repeated, alpha composited over white paper."""
    v = image.astype(np.float64) / float(np.iinfo(image.dtype).max)
    if v.ndim == 2:
        v = np.repeat(v[..., None], 3, axis=2)
    alpha = v[..., 3:4] if v.shape[2] == 4 else None
    rgb = srgb_to_linear(v[..., :3])
    if alpha is not None:
        rgb = rgb * alpha + (1.0 - alpha)
    return rgb


def sample_from_array(image: np.ndarray, name: str = "sample") -> Sample:
    """Normalise an 8/16-bit grey or RGB(A) image (RGB order) to its paper (see the module notes).

    Raises
    ------
    InputError
        Smaller than `MIN_SAMPLE_SIZE` on a side, blank or solid, or without strokes to find.
    """
    import colour  # colour-science: the chromatic adaptation and CIE conversions

    if image.ndim not in (2, 3) or min(image.shape[:2]) < MIN_SAMPLE_SIZE:
        raise InputError(
            f"{name}: a sample must be at least {MIN_SAMPLE_SIZE} px on each side, "
            f"got {image.shape[1]}x{image.shape[0]}"
        )
    if not np.issubdtype(image.dtype, np.integer):
        raise InputError(f"{name}: expected an 8- or 16-bit image")
    rgb = _linear_rgb(image)
    xyz = colour.RGB_to_XYZ(rgb, colour.RGB_COLOURSPACES["sRGB"], apply_cctf_decoding=False)
    y = xyz[..., 1]
    bright = y >= PAPER_BAND * np.percentile(y, PAPER_PERCENTILE)
    paper_xyz = np.median(xyz[bright], axis=0)
    if not paper_xyz[1] > 1e-3:
        raise InputError(f"{name}: the sample is black: no paper to measure against")
    d65 = colour.xy_to_XYZ(colour.CCS_ILLUMINANTS["CIE 1931 2 Degree Standard Observer"]["D65"])
    adapted = colour.adaptation.chromatic_adaptation(
        xyz / paper_xyz[1], paper_xyz / paper_xyz[1], d65, method="Von Kries", transform="CAT02"
    )
    luminance = np.clip(adapted[..., 1], 0.0, 1.0)
    if np.percentile(luminance, 1.0) > 1.0 - MIN_CONTRAST:
        raise InputError(f"{name}: the sample is blank (nothing darker than the paper): no strokes to find")
    if np.percentile(luminance, 99.0) - np.percentile(luminance, 1.0) < MIN_CONTRAST:
        raise InputError(f"{name}: the sample is a solid tone: no strokes to find")
    paper_rgb = tuple(float(c) for c in np.median(rgb[bright], axis=0))
    return Sample(name, luminance, paper_rgb, float(luminance_to_lightness(luminance.mean())))  # type: ignore[arg-type]


def read_sample(path: str | Path) -> Sample:
    """Read a PNG or JPEG sample (grey or RGB, 8 or 16 bit) and normalise it to its paper.

    Raises
    ------
    InputError
        Unreadable, too small, blank, solid, or without strokes (one line naming the file).
    """
    path = Path(path)
    return sample_from_array(read_image(path), describe(path))
