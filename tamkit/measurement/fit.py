"""`tamkit fit`: estimate a stroke style from drawn or scanned samples.

The estimator reads a sample (luminance relative to its paper, `tamkit.measurement.samples`)
with its own tools, none shared with the style distance that judges it
(`tamkit.measurement.style`):

- **stroke families**: OpenCV's line segment detector; segment angles weighted by length, the
  strongest direction, and a second one (a crossing family) when it holds at least 35 % of the
  first's weight 30° or more away; the spread around them;
- **patches**: the same per block of a 4 × 4 grid — when blocks turn against each other by
  more than they spread inside, the sample is drawn in patches: their size and turn;
- **length**: the runs of ink along the main family (the image turned by OpenCV; crossings do
  not cut them short), 40th and 90th length-weighted percentiles, of the width;
- **width and darkness**: the ink (a black-hat of the image, OpenCV, thresholded with Otsu's
  method, scikit-image: strokes darker than the paper around them), its skeleton and OpenCV's
  distance transform: the ink's area over the skeleton's length is the width, the spread of twice
  the distance at the skeleton the jitter;
  the luminance on the skeleton gives the ink's darkness and its variation;
- **many strokes**: when the ink would take more than 6,000 strokes of that size, ``batch``.

The rule for darker tones: the sample's main family is the direction schedule's hatching
direction (``angle``), its second family, if any, the crossing one (``cross``, else 90°); the
schedule is then the default one — tones up to the sample's use its families, darker tones add
the crossing family and the diagonal layers (`tamkit.generate.config.default_directions`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from tamkit.errors import InputError
from tamkit.generate.styles import StrokeStyle
from tamkit.measurement.samples import Sample

#: Orientation bins (degrees over [0, 180)) for the families.
_BINS = 36
#: A second family needs this share of the first's weight, this far from it.
SECOND_FAMILY_SHARE = 0.35
SECOND_FAMILY_GAP = 30.0
#: Over this many strokes, a fitted style draws several per round.
MANY_STROKES = 6000


@dataclass(frozen=True)
class FitResult:
    """A style estimated from one or more samples."""

    style: StrokeStyle
    angle: float  # main family, degrees (0 = along +x, y down)
    cross: float  # the crossing family's turn from it, degrees
    samples: list[Sample] = field(default_factory=list)
    estimates: list[dict[str, float]] = field(default_factory=list)  # per sample

    def settings(self) -> dict[str, Any]:
        """The settings file's keys: the style in ``[stroke]``, the schedule's two angles, and for
        several samples their tones as the ladder (a command line's ``--ladder``/``--tones`` win)."""
        stroke = self.style.to_dict()
        stroke.pop("name")
        values: dict[str, Any] = {"angle": round(self.angle, 2), "cross": round(self.cross, 2)}
        if len(self.samples) > 1:
            values["ladder"] = sorted((round(s.L, 2) for s in self.samples), reverse=True)
        values["stroke"] = {k: (round(v, 4) if isinstance(v, float) else v) for k, v in stroke.items()}
        return values


def _circ_mean(angles: np.ndarray, weights: np.ndarray) -> float:
    a = np.radians(angles) * 2
    return (math.degrees(math.atan2(float(weights @ np.sin(a)), float(weights @ np.cos(a)))) / 2) % 180.0


def _circ_diff(a: np.ndarray | float, b: float) -> np.ndarray:
    return (np.asarray(a) - b + 90.0) % 180.0 - 90.0


def _segments(code: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Line segments (OpenCV LSD): angle (degrees, [0, 180)), length (px), midpoint (x, y)."""
    import cv2

    lsd = cv2.createLineSegmentDetector()
    lines = lsd.detect(code)[0]
    if lines is None or len(lines) == 0:
        return np.zeros(0), np.zeros(0), np.zeros((0, 2))
    x0, y0, x1, y1 = np.asarray(lines, dtype=np.float64).reshape(-1, 4).T
    angle = np.degrees(np.arctan2(y1 - y0, x1 - x0)) % 180.0
    return angle, np.hypot(x1 - x0, y1 - y0), np.stack([(x0 + x1) / 2, (y0 + y1) / 2], axis=1)


def _families(angle: np.ndarray, weight: np.ndarray) -> list[float]:
    hist, _ = np.histogram(angle, bins=_BINS, range=(0, 180), weights=weight)
    smooth = hist + 0.5 * (np.roll(hist, 1) + np.roll(hist, -1))
    first = int(np.argmax(smooth))
    centre = (first + 0.5) * 180 / _BINS
    near = np.abs(_circ_diff(angle, centre)) < 15
    main = _circ_mean(angle[near], weight[near]) if near.any() else centre
    fams = [main]
    far = np.abs(_circ_diff((np.arange(_BINS) + 0.5) * 180 / _BINS, main)) >= SECOND_FAMILY_GAP
    if far.any():
        second = int(np.argmax(np.where(far, smooth, -1)))
        if smooth[second] >= SECOND_FAMILY_SHARE * smooth[first]:
            c2 = (second + 0.5) * 180 / _BINS
            near2 = np.abs(_circ_diff(angle, c2)) < 15
            fams.append(_circ_mean(angle[near2], weight[near2]) if near2.any() else c2)
    return fams


def _run_lengths(ink: np.ndarray, direction: float) -> tuple[float, float]:
    """Stroke length: the ink turned so the main family runs along the rows (OpenCV), and the
    runs of ink along them (crossing strokes are ink too, so they do not cut a stroke short, as
    they cut its detected segments); the 40th and 90th percentiles, weighted by length."""
    import cv2

    h, w = ink.shape
    turn = cv2.getRotationMatrix2D((w / 2, h / 2), direction, 1.0)  # counter-clockwise on screen
    rows = cv2.warpAffine(ink.astype(np.uint8), turn, (w, h), flags=cv2.INTER_NEAREST, borderValue=0) > 0
    # only the middle of the turned image, where no corner of the original was cut away
    m0, m1 = int(0.15 * h), int(0.85 * h)
    runs = []
    for row in rows[m0:m1, int(0.15 * w) : int(0.85 * w)]:
        edges = np.flatnonzero(np.diff(np.r_[0, row.astype(np.int8), 0]))
        runs.extend((edges[1::2] - edges[::2]).tolist())
    runs = np.array([r for r in runs if r >= 3], dtype=np.float64)
    if len(runs) == 0:
        return 0.05 * w, 0.2 * w
    order = np.argsort(runs)
    cum = np.cumsum(runs[order]) / runs.sum()
    return float(runs[order][np.searchsorted(cum, 0.4)]), float(
        runs[order][min(np.searchsorted(cum, 0.9), len(runs) - 1)]
    )


def estimate(sample: Sample) -> dict[str, float]:
    """The estimated statistics of one sample (see the module notes): the style's parameters in
    their units, plus ``families``, ``patch_turn`` and ``ink``."""
    import cv2
    from skimage.filters import threshold_otsu
    from skimage.morphology import skeletonize

    lum = sample.luminance
    n = min(lum.shape)
    code = np.round(sample.code).astype(np.uint8)
    angle, length, mid = _segments(code)
    if len(angle) < 8:
        raise InputError(f"{sample.name}: no strokes found (fewer than 8 line segments)")
    fams = _families(angle, length)
    dist_to_family = np.min([np.abs(_circ_diff(angle, f)) for f in fams], axis=0)
    mine = dist_to_family < 25
    spread = float(np.sqrt(np.average(dist_to_family[mine] ** 2, weights=length[mine]))) if mine.any() else 0.0
    # patches: each block's own direction against the family's
    turns, inside = [], []
    k = 4
    for by in range(k):
        for bx in range(k):
            sel = mine & (mid[:, 0] // (lum.shape[1] / k) == bx) & (mid[:, 1] // (lum.shape[0] / k) == by)
            sel &= np.abs(_circ_diff(angle, fams[0])) < 45
            if sel.sum() >= 4:
                block = _circ_mean(angle[sel], length[sel])
                turns.append(float(_circ_diff(block, fams[0])))
                inside.append(float(np.sqrt(np.average(_circ_diff(angle[sel], block) ** 2, weights=length[sel]))))
    patch_turn = float(np.std(turns)) if len(turns) >= 4 else 0.0
    patchy = patch_turn > 8.0 and patch_turn > 0.8 * float(np.median(inside))
    if patchy:
        spread = float(np.median(inside))
    # ink: width from the distance transform at the skeleton, darkness on the skeleton
    # strokes are what is darker than the paper left around them: a morphological black-hat
    # (OpenCV; closing minus the image) with a disc wider than a stroke, Otsu's threshold on it,
    # so a dense dark tone is read as its strokes, not as one blot of ink
    disc = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (15, 15))
    hat = cv2.morphologyEx(lum.astype(np.float32), cv2.MORPH_BLACKHAT, disc)
    t = threshold_otsu(hat) if np.ptp(hat) > 0 else 0.5
    ink = (hat > max(t, 0.05)) & (lum < 0.9)
    q1, q3 = _run_lengths(ink, fams[0])
    skel = skeletonize(ink)
    dt = cv2.distanceTransform(ink.astype(np.uint8), cv2.DIST_L2, 5)
    w = 2.0 * dt[skel] if skel.any() else np.array([2.0])
    # the width: the ink's area over its skeleton's pixels (exact for separate straight strokes);
    # the distance transform's spread along the skeleton gives the jitter
    width = min(float(ink.sum()) / max(int(skel.sum()), 1), float(np.median(w)))  # crossings merge ink
    core = 1.0 - lum[skel] if skel.any() else np.array([0.8])
    darkness = float(np.percentile(core, 75))
    return {
        "families": len(fams),
        "angle": fams[0],
        "cross": float(_circ_diff(fams[1], fams[0])) if len(fams) > 1 else 90.0,
        "angle_jitter": spread,
        "length_min": float(q1) / n,
        "length_max": float(q3) / n,
        "width": width,
        "width_jitter": float(np.subtract(*np.percentile(w, [75, 25]))) / max(2 * width, 1e-6),
        "darkness": darkness,
        "darkness_jitter": float(np.subtract(*np.percentile(core, [75, 25]))) / 2,
        "patch_turn": patch_turn if patchy else 0.0,
        "patch_size": 1.0 / k if patchy else 0.0,
        "ink": float(ink.mean()),
    }


def _clip(v: float, key: str) -> float:
    from tamkit.generate.styles import RANGES

    lo, hi = RANGES[key]
    return float(min(max(v, lo), hi))


def style_from(estimates: list[dict[str, float]], n: int, L: float) -> StrokeStyle:
    """A style from per-sample estimates (medians across samples)."""
    med = {k: float(np.median([e[k] for e in estimates])) for k in estimates[0]}
    width = _clip(med["width"], "width")
    lmax = _clip(max(med["length_max"], 2.0 * width / n), "length_max")
    lmin = _clip(min(med["length_min"], lmax), "length_min")
    darkness = _clip(med["darkness"], "darkness")
    # the ink the darkest sample needs must be reachable in bounded work: many small strokes batch
    coverage = math.log(1.0 / max(min(0.99, ((L + 16) / 116) ** 3), 1e-3)) / darkness
    strokes = coverage * n * n / (width * max(0.5 * (lmin + lmax) * n, 1.0))
    patchy = med["patch_size"] > 0
    return StrokeStyle(
        name="pencil",
        width=width,
        width_jitter=_clip(med["width_jitter"], "width_jitter"),
        length_min=lmin,
        length_max=lmax,
        angle_jitter=_clip(med["angle_jitter"], "angle_jitter"),
        darkness=darkness,
        darkness_jitter=_clip(med["darkness_jitter"], "darkness_jitter"),
        curvature=0.01,
        waviness=0.0,
        taper_start=0.15,
        taper_end=0.25,
        tip=0.4,
        pressure=0.3,
        patch_size=med["patch_size"] if patchy else 0.0,
        patch_spread=_clip(1.5 * med["patch_turn"], "patch_spread") if patchy else 0.0,
        batch=8 if strokes > MANY_STROKES else 1,
    )


def fit_samples(samples: list[Sample]) -> FitResult:
    """Estimate a style from samples (one, or a drawn set: one per tone)."""
    if not samples:
        raise InputError("fit needs at least one sample")
    estimates = [estimate(s) for s in samples]
    n = min(min(s.luminance.shape) for s in samples)
    style = style_from(estimates, n, min(s.L for s in samples))
    lightest = estimates[int(np.argmax([s.L for s in samples]))]
    return FitResult(style, float(lightest["angle"]), float(lightest["cross"]), list(samples), estimates)


def tone_like(sample: Sample, style: StrokeStyle | str = "pencil", angle: float = 0.0, cross: float = 90.0):
    """A generated tone at the sample's L* and size (the largest power of two that fits in it):
    the reference ladder with its nearest tone moved to that L* (its neighbours kept darkening),
    built with the style; returns ``(luminance, the sample's luminance cropped to the same size)``."""
    from tamkit.colour import srgb_to_linear
    from tamkit.generate.builder import build_tam
    from tamkit.generate.config import TamConfig
    from tamkit.generate.ladders import LADDERS

    size = 1 << (min(sample.luminance.shape).bit_length() - 1)
    ladder = list(LADDERS["reference"].values(6))
    k = int(np.argmin([abs(v - sample.L) for v in ladder]))
    ladder[k] = round(min(99.9, max(0.5, sample.L)), 3)
    for j in range(k + 1, 6):
        ladder[j] = max(0.1, min(ladder[j], ladder[j - 1] - 0.5))
    for j in range(k - 1, -1, -1):
        ladder[j] = max(ladder[j], min(99.95, ladder[j + 1] + 0.01))
    tam = build_tam(TamConfig(size=size, ladder=ladder, style=style, angle=angle, cross=cross))
    return srgb_to_linear(tam.tones[k].levels[0].image / 255.0), sample.luminance[:size, :size]
