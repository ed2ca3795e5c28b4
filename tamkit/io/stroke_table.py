"""``strokes.csv``: a TAM's stroke table, one row per stroke, floats written so they read back exactly.

Read back with every value checked against the range the rasterizer honours (`RANGES`), so a
hand-edited table cannot make a later command run out of memory or time.
"""

from __future__ import annotations

import csv
import io

import numpy as np

from tamkit.errors import InputError
from tamkit.io import limits
from tamkit.names import STROKE_COLUMNS, STROKE_COLUMNS_V1

#: Allowed range of each column (inclusive); ``tone`` and ``level`` must also be whole numbers
#: below the set's tone and level counts. ``length`` and ``width`` must be above 0.
RANGES: dict[str, tuple[float, float]] = {
    "tone": (0, limits.MAX_TONES - 1),
    "level": (0, limits.MAX_LEVELS - 1),
    "cx": (-1.0, 2.0),
    "cy": (-1.0, 2.0),
    "angle": (-100.0, 100.0),
    "length": (0.0, 1.0),
    "width": (0.001, 64.0),
    "darkness": (0.0, 1.0),
    "bend": (-0.25, 0.25),
    "wave_amp": (0.0, 0.1),
    "wave_cycles": (0.0, 32.0),
    "wave_phase": (-100.0, 100.0),
    "taper_start": (0.0, 1.0),
    "taper_end": (0.0, 1.0),
    "tip": (0.0, 1.0),
    "pressure": (0.0, 1.0),
    "pressure_shape": (-1.0, 1.0),
    "blob": (0.0, 1.0),
    "width_wobble": (0.0, 0.9),
}
_POSITIVE = ("length", "width")


def strokes_to_csv(strokes: np.ndarray) -> str:
    """The stroke table as CSV; floats written with ``repr`` so they read back exactly.

    Examples
    --------
    >>> print(strokes_to_csv(np.zeros((0, len(STROKE_COLUMNS)))).split(",")[:3])
    ['tone', 'level', 'cx']
    """
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(STROKE_COLUMNS)
    # str of a Python float is its shortest repr, which reads back exactly
    w.writerows([int(row[0]), int(row[1]), *row[2:]] for row in np.asarray(strokes, dtype=np.float64).tolist())
    return buf.getvalue()


def check_strokes(data: np.ndarray, source: str, tones: int | None = None, levels: int | None = None) -> None:
    """Refuse a stroke table with a value out of range (see `RANGES`), naming the row and column."""
    for i, name in enumerate(STROKE_COLUMNS):
        lo, hi = RANGES[name]
        if name == "tone" and tones is not None:
            hi = tones - 1
        if name == "level" and levels is not None:
            hi = levels - 1
        col = data[:, i]
        bad = (col < lo) | (col > hi) | ((col <= 0) if name in _POSITIVE else False)
        if name in ("tone", "level"):
            bad |= col != np.round(col)
        if bad.any():
            r = int(np.argmax(bad))
            raise InputError(
                f"{source}: row {r + 1}, {name} = {col[r]:g} is out of range "
                f"({'whole numbers ' if name in ('tone', 'level') else ''}{lo:g} to {hi:g})"
            )


def csv_to_strokes(text: str, source: str, tones: int | None = None, levels: int | None = None) -> np.ndarray:
    """Read a stroke table written by `strokes_to_csv`, every value checked.

    Raises
    ------
    InputError
        Wrong header, a value that is not a finite number or is out of range, a row of the wrong
        length, more than `tamkit.io.limits.MAX_STROKE_ROWS` rows.
    """
    rows = list(csv.reader(io.StringIO(text)))
    header = tuple(rows[0]) if rows else ()
    if header not in (STROKE_COLUMNS, STROKE_COLUMNS_V1):
        raise InputError(f"{source}: not a tamkit stroke table (header must be {','.join(STROKE_COLUMNS)})")
    if len(rows) - 1 > limits.MAX_STROKE_ROWS:
        raise InputError(f"{source}: {len(rows) - 1} strokes; at most {limits.MAX_STROKE_ROWS}")
    for i, r in enumerate(rows[1:], 2):
        if len(r) != len(header):
            raise InputError(f"{source}: line {i}: stroke table rows must have {len(header)} finite numbers")
    try:
        data = np.array([[float(v) for v in r] for r in rows[1:]], dtype=np.float64)
    except ValueError:
        raise InputError(f"{source}: stroke table holds a value that is not a number") from None
    if data.size == 0:
        return np.zeros((0, len(STROKE_COLUMNS)))
    if not np.isfinite(data).all():
        raise InputError(f"{source}: stroke table rows must have {len(header)} finite numbers")
    if len(header) < len(STROKE_COLUMNS):  # an older table: the later columns are 0 (no effect)
        data = np.hstack([data, np.zeros((len(data), len(STROKE_COLUMNS) - len(header)))])
    check_strokes(data, source, tones, levels)
    return data
