"""The TAM folder format: writing a built TAM atomically and reading one back.

Layout::

    DIR/hatch_0.png … hatch_{T-1}.png   level 0 of each tone, 8-bit grey, 0 = lightest
    DIR/mips/hatch_{tone}_{level}.png    every level of every tone (level 0 = full size)
    DIR/strokes.csv                      every stroke, in the order it was accepted
    DIR/tam.json                         format version, seed, parameters, per-level tone
    DIR/report.html, report.json, contact_sheet.png

The folder is built in a hidden temporary folder beside ``DIR`` and renamed into place, so an
interrupted run leaves nothing behind and an existing set is replaced only once the new one is
complete.
"""

from __future__ import annotations

import contextlib
import csv
import io
import json
import os
import shutil
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np

from tamkit import __version__
from tamkit.builder import Tam
from tamkit.errors import UserError
from tamkit.hatchset import HatchSet, LevelImage
from tamkit.images import encode_png, read_image
from tamkit.strokes import STROKE_FIELDS
from tamkit.tone import measure_tone

FORMAT = "tamkit-tam"
FORMAT_VERSION = 1
MANIFEST = "tam.json"
STROKES = "strokes.csv"


def tone_file(tone: int) -> str:
    """Relative path of a tone's full-size image."""
    return f"hatch_{tone}.png"


def level_file(tone: int, level: int) -> str:
    """Relative path of one level of one tone."""
    return f"mips/hatch_{tone}_{level}.png"


def is_tam_folder(path: Path) -> bool:
    """Whether a folder holds a tamkit set (a ``tam.json`` of our format)."""
    try:
        with open(Path(path) / MANIFEST, encoding="utf-8") as f:
            return json.load(f).get("format") == FORMAT
    except (OSError, ValueError, AttributeError):
        return False


def check_output_folder(out: Path, force: bool, is_ours=is_tam_folder, what: str = "a tamkit set") -> None:
    """Refuse an output path that is a file, or a non-empty folder that is not ours to replace.

    Called before any work, so a refused run has written nothing. ``is_ours`` tells a folder this
    kind of run may replace (by default: a tamkit set).
    """
    out = Path(out)
    if out.exists() or out.is_symlink():
        if not out.is_dir():
            raise UserError(f"{out}: exists and is not a folder")
        if not force and any(out.iterdir()) and not is_ours(out):
            raise UserError(f"{out}: folder exists and is not {what} (use --force to replace it)")


@contextlib.contextmanager
def atomic_folder(out: Path) -> Iterator[Path]:
    """Yield a temporary folder beside ``out``; on success it replaces ``out``, on any error it is removed."""
    out = Path(out).absolute()
    created = []
    parent = out.parent
    while not parent.exists():
        created.append(parent)
        parent = parent.parent
    for p in reversed(created):
        p.mkdir()
    tmp = out.parent / f".{out.name}.tmp-{os.getpid()}"
    try:
        tmp.mkdir()
        yield tmp
        if out.exists():
            old = out.parent / f".{out.name}.old-{os.getpid()}"
            out.rename(old)
            tmp.rename(out)
            shutil.rmtree(old)
        else:
            tmp.rename(out)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        for p in created:
            with contextlib.suppress(OSError):
                p.rmdir()
        raise


def strokes_csv(strokes: np.ndarray) -> str:
    """The stroke table as CSV; floats written with ``repr`` so they read back exactly."""
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(STROKE_FIELDS)
    for row in strokes:
        w.writerow([int(row[0]), int(row[1])] + [repr(float(v)) for v in row[2:]])
    return buf.getvalue()


def parse_strokes_csv(text: str, source: str) -> np.ndarray:
    """Read a stroke table written by `strokes_csv`."""
    rows = list(csv.reader(io.StringIO(text)))
    if not rows or tuple(rows[0]) != STROKE_FIELDS:
        raise UserError(f"{source}: not a tamkit stroke table (header must be {','.join(STROKE_FIELDS)})")
    try:
        data = np.array([[float(v) for v in r] for r in rows[1:]], dtype=np.float64)
    except ValueError:
        raise UserError(f"{source}: stroke table holds a value that is not a number") from None
    if data.size == 0:
        return np.zeros((0, len(STROKE_FIELDS)))
    if data.ndim != 2 or data.shape[1] != len(STROKE_FIELDS) or not np.isfinite(data).all():
        raise UserError(f"{source}: stroke table rows must have {len(STROKE_FIELDS)} finite numbers")
    return data


def manifest(tam: Tam) -> dict[str, Any]:
    """The ``tam.json`` content of a built TAM (measured from its 8-bit images)."""
    cfg = tam.config
    tones = []
    for k, levels in enumerate(tam.images):
        entries = []
        for level, img in enumerate(levels):
            t = measure_tone(img)
            entries.append(
                {
                    "level": level,
                    "size": [img.shape[1], img.shape[0]],
                    "file": level_file(k, level),
                    "L": round(t.L, 6),
                    "mean_Y": round(t.mean_Y, 8),
                    "mean_code": round(t.mean_code, 8),
                    "strokes": level < tam.stroke_levels,
                }
            )
        tones.append({"tone": k, "file": tone_file(k), "target_L": cfg.ladder[k], "levels": entries})
    return {
        "format": FORMAT,
        "format_version": FORMAT_VERSION,
        "generator": f"tamkit {__version__}",
        "seed": cfg.seed,
        "parameters": cfg.to_dict(),
        "size": [cfg.size, cfg.size],
        "levels": cfg.levels,
        "stroke_levels": tam.stroke_levels,
        "small_levels": "area average of the next finer level in linear light",
        "encoding": "8-bit grey, sRGB transfer; tone = CIE 1976 L* of the mean linear luminance",
        "order": "tone 0 is the lightest (the seed shader's _Hatch0)",
        "strokes": {"file": STROKES, "count": int(len(tam.strokes)), "columns": list(STROKE_FIELDS)},
        "tones": tones,
    }


def write_tam_files(folder: Path, tam: Tam) -> dict[str, Any]:
    """Write a TAM's images, strokes and manifest into an (empty, temporary) folder; return the manifest."""
    folder = Path(folder)
    (folder / "mips").mkdir()
    for k, levels in enumerate(tam.images):
        for level, img in enumerate(levels):
            data = encode_png(img)
            (folder / level_file(k, level)).write_bytes(data)
            if level == 0:
                (folder / tone_file(k)).write_bytes(data)
    (folder / STROKES).write_text(strokes_csv(tam.strokes), encoding="utf-8")
    data = manifest(tam)
    (folder / MANIFEST).write_text(json.dumps(data, indent=2) + "\n", encoding="utf-8")
    return data


def _inside(folder: Path, rel: Any, key: str) -> Path:
    if not isinstance(rel, str) or not rel:
        raise UserError(f"{folder / MANIFEST}: {key} must be a relative file path")
    path = (folder / rel).resolve()
    if not path.is_relative_to(folder.resolve()):
        raise UserError(f"{folder / MANIFEST}: {key} {rel!r} points outside the folder (refused)")
    return path


def read_tam_folder(folder: Path) -> HatchSet:
    """Load a tamkit folder as a `HatchSet`, checking the manifest against the files.

    Raises
    ------
    UserError
        Malformed manifest, a file it names missing or unreadable, or an image whose size differs
        from the manifest's.
    """
    folder = Path(folder)
    src = folder / MANIFEST
    try:
        data = json.loads(src.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError) as e:
        raise UserError(f"{src}: cannot read ({e})") from None
    except ValueError as e:
        raise UserError(f"{src}: not valid JSON ({e})") from None
    if not isinstance(data, dict) or data.get("format") != FORMAT:
        raise UserError(f"{src}: not a tamkit manifest (format must be {FORMAT!r})")
    if data.get("format_version") != FORMAT_VERSION:
        raise UserError(f"{src}: unsupported format_version {data.get('format_version')!r} (this tamkit reads 1)")
    tones_data = data.get("tones")
    if not isinstance(tones_data, list) or not tones_data:
        raise UserError(f"{src}: 'tones' must be a non-empty list")
    tones, targets = [], []
    for k, t in enumerate(tones_data):
        levels = t.get("levels") if isinstance(t, dict) else None
        if not isinstance(levels, list) or not levels:
            raise UserError(f"{src}: tones[{k}].levels must be a non-empty list")
        target = t.get("target_L")
        if isinstance(target, int | float) and not isinstance(target, bool):
            targets.append(float(target))
        out = []
        for j, lv in enumerate(levels):
            if not isinstance(lv, dict):
                raise UserError(f"{src}: tones[{k}].levels[{j}] must be an object")
            path = _inside(folder, lv.get("file"), f"tones[{k}].levels[{j}].file")
            img = read_image(path)
            size = lv.get("size")
            if size != [img.shape[1], img.shape[0]]:
                raise UserError(f"{path}: is {img.shape[1]}x{img.shape[0]} but {MANIFEST} says {size}")
            out.append(LevelImage(file=str(Path(lv["file"])), image=img))
        tones.append(out)
    strokes = None
    stroke_info = data.get("strokes")
    if isinstance(stroke_info, dict) and "file" in stroke_info:
        path = _inside(folder, stroke_info["file"], "strokes.file")
        if not path.is_file():
            raise UserError(f"{path}: stroke table named in {MANIFEST} is missing")
        strokes = parse_strokes_csv(path.read_text(encoding="utf-8"), str(path))
    return HatchSet(
        tones=tones,
        targets=targets if len(targets) == len(tones) else None,
        strokes=strokes,
        meta={"seed": data.get("seed"), "parameters": data.get("parameters")},
    )


def hatch_set_of(tam: Tam) -> HatchSet:
    """A built TAM as a `HatchSet`, with the file names it has in its folder."""
    return HatchSet(
        tones=[
            [LevelImage(file=level_file(k, j), image=img) for j, img in enumerate(levels)]
            for k, levels in enumerate(tam.images)
        ],
        targets=list(tam.config.ladder),
        strokes=tam.strokes,
        meta={"seed": tam.config.seed, "parameters": tam.config.to_dict()},
    )
