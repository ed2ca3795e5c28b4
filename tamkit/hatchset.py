"""Hatch sets as `tamkit measure` sees them: tones × levels of images, from any source.

A set comes from a tamkit folder (``tam.json``), a folder of images (one per tone, in natural name
order), image files given in tone order, or files matched by a ``--pattern`` such as
``'name{tone}_{level}.png'`` that groups tone × level files made by other tools.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from tamkit.errors import UserError
from tamkit.images import read_image
from tamkit.tone import code_of_image

IMAGE_SUFFIXES = (".png", ".jpg", ".jpeg", ".tif", ".tiff", ".bmp", ".tga", ".webp")


@dataclass
class LevelImage:
    """One image of a set: where it came from and its pixels."""

    file: str
    image: np.ndarray

    @property
    def size(self) -> tuple[int, int]:
        """(width, height)."""
        return int(self.image.shape[1]), int(self.image.shape[0])


@dataclass
class HatchSet:
    """Images of a hatch set, ``tones[k][level]``, lightest tone first, level 0 full size.

    Attributes
    ----------
    tones : list of list of LevelImage
        Each tone's levels, largest first.
    targets : list of float, optional
        Target L* per tone, when the set says (tamkit sets do).
    strokes : numpy.ndarray, optional
        The stroke table of a tamkit set.
    random_baseline : list of numpy.ndarray, optional
        Per tone, level 0 with the same strokes placed at random
        (`tamkit.analysis.RandomPlacement`); computed from ``strokes`` when needed if absent.
    """

    tones: list[list[LevelImage]]
    targets: list[float] | None = None
    strokes: np.ndarray | None = None
    random_baseline: list[np.ndarray] | None = None
    meta: dict = field(default_factory=dict)


def natural_key(name: str) -> list:
    """Sort key that orders ``hatch_2`` before ``hatch_10``."""
    return [int(p) if p.isdigit() else p.lower() for p in re.split(r"(\d+)", name)]


def _pattern_regex(pattern: str) -> re.Pattern:
    if "{tone}" not in pattern:
        raise UserError(f"--pattern: must contain {{tone}} (and optionally {{level}}), got {pattern!r}")
    parts = re.split(r"(\{tone\}|\{level\})", pattern)
    out = []
    for p in parts:
        if p == "{tone}":
            out.append(r"(?P<tone>\d+)")
        elif p == "{level}":
            out.append(r"(?P<level>\d+)")
        else:
            out.append(re.escape(p))
    return re.compile("".join(out) + r"\Z")


def _group_by_pattern(files: list[Path], pattern: str) -> list[list[Path]]:
    """Group files into tones × levels by a pattern; levels ordered by image size, largest first."""
    rx = _pattern_regex(pattern)
    groups: dict[int, list[tuple[int, Path]]] = {}
    for f in files:
        m = rx.match(f.name)
        if m:
            level = int(m.group("level")) if "level" in rx.groupindex else 0
            groups.setdefault(int(m.group("tone")), []).append((level, f))
    if not groups:
        raise UserError(f"--pattern {pattern!r}: no file matches")
    return [[f for _, f in sorted(groups[t])] for t in sorted(groups)]


def load_hatch_set(paths: list[Path], pattern: str | None = None) -> HatchSet:
    """Load a hatch set from command-line paths.

    Parameters
    ----------
    paths : list of Path
        One tamkit folder, one folder of images, or image files in tone order.
    pattern : str, optional
        File-name pattern with ``{tone}`` and optionally ``{level}`` (see module docs). Level
        numbers may grow or shrink with size: levels are ordered by image size, largest first.

    Returns
    -------
    HatchSet

    Raises
    ------
    UserError
        Missing or unreadable paths, a folder with no images, a pattern that matches nothing.
    """
    from tamkit.folder import is_tam_folder, read_tam_folder

    if not paths:
        raise UserError("no input given")
    for p in paths:
        if not p.exists():
            raise UserError(f"{p}: no such file or folder")
    if len(paths) == 1 and paths[0].is_dir() and is_tam_folder(paths[0]) and pattern is None:
        return read_tam_folder(paths[0])
    files: list[Path] = []
    for p in paths:
        if p.is_dir():
            found = sorted(
                (f for f in p.iterdir() if f.is_file() and f.suffix.lower() in IMAGE_SUFFIXES),
                key=lambda f: natural_key(f.name),
            )
            if not found:
                raise UserError(f"{p}: folder holds no images ({', '.join(IMAGE_SUFFIXES)})")
            files.extend(found)
        else:
            files.append(p)
    grouped = _group_by_pattern(files, pattern) if pattern is not None else [[f] for f in files]
    tones = []
    for group in grouped:
        levels = [LevelImage(file=str(f), image=read_image(f)) for f in group]
        levels.sort(key=lambda li: -li.image.shape[0] * li.image.shape[1])
        tones.append(levels)
    return HatchSet(tones=tones)


def grey_levels(hatch_set: HatchSet, tones: int, need_chain: bool) -> list[list[np.ndarray]]:
    """8-bit grey levels of a set, checked for use as textures.

    Parameters
    ----------
    hatch_set : HatchSet
        The set.
    tones : int
        How many tones the consumer needs (the ×7 shader needs 6).
    need_chain : bool
        Require every tone to have its full mip chain: square, power-of-two, halving down to 1×1.
        Otherwise only level 0 is returned for each tone.

    Raises
    ------
    UserError
        Wrong tone count, sizes that differ between tones, a non-square or non-power-of-two level,
        or a missing level.
    """
    if len(hatch_set.tones) != tones:
        raise UserError(f"the set has {len(hatch_set.tones)} tones; this needs exactly {tones}")
    out = []
    size = hatch_set.tones[0][0].image.shape[:2]
    for k, levels in enumerate(hatch_set.tones):
        imgs = []
        for j, li in enumerate(levels if need_chain else levels[:1]):
            img = li.image
            if img.ndim == 3:  # colour: use the luma code, as measured
                img = np.clip(np.round(code_of_image(img) * 255), 0, 255).astype(np.uint8)
            elif img.dtype != np.uint8:
                img = (img.astype(np.uint32) * 255 // np.iinfo(img.dtype).max).astype(np.uint8)
            h, w = img.shape
            if j == 0 and (h, w) != size:
                raise UserError(f"{li.file}: is {w}x{h} but tone 0 is {size[1]}x{size[0]}")
            if h != w or w & (w - 1):
                raise UserError(f"{li.file}: is {w}x{h}; levels must be square with a power-of-two size")
            expected = size[0] >> j
            if need_chain and w != expected:
                raise UserError(f"{li.file}: level {j} of tone {k} is {w}x{h}, expected {expected}x{expected}")
            imgs.append(img)
        if need_chain and imgs[-1].shape[0] != 1:
            raise UserError(
                f"tone {k} has no level below {imgs[-1].shape[0]}x{imgs[-1].shape[0]} (its mip chain must "
                "go down to 1x1; use --mips auto for a set without authored levels)"
            )
        out.append(imgs)
    return out
