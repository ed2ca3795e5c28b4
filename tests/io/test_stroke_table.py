"""strokes.csv: exact round trip, refused when malformed."""

import numpy as np
import pytest

from tamkit.errors import InputError
from tamkit.io.stroke_table import csv_to_strokes, strokes_to_csv
from tamkit.names import STROKE_COLUMNS


def test_round_trip_is_exact():
    rng = np.random.default_rng(1)
    table = rng.random((5, len(STROKE_COLUMNS))) * 0.1 + 0.01  # inside every column's range
    table[:, :2] = np.round(table[:, :2] * 50)
    assert np.array_equal(csv_to_strokes(strokes_to_csv(table), "t"), table)
    assert csv_to_strokes(strokes_to_csv(table[:0]), "t").shape == (0, len(STROKE_COLUMNS))


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("a,b\n", "not a tamkit stroke table"),
        (",".join(STROKE_COLUMNS) + "\n" + ",".join(["x"] * len(STROKE_COLUMNS)) + "\n", "not a number"),
        (",".join(STROKE_COLUMNS) + "\n1,2\n", "rows must have"),
        (",".join(STROKE_COLUMNS) + "\n" + ",".join(["nan"] * len(STROKE_COLUMNS)) + "\n", "finite"),
    ],
)
def test_malformed(text, message):
    with pytest.raises(InputError, match=message):
        csv_to_strokes(text, "t")


def one_row(**values):
    row = {c: 0.5 for c in STROKE_COLUMNS}
    row.update({"tone": 0, "level": 0, "bend": 0.0, "wave_amp": 0.0, **values})
    return ",".join(STROKE_COLUMNS) + "\n" + ",".join(str(row[c]) for c in STROKE_COLUMNS) + "\n"


@pytest.mark.parametrize(
    ("values", "message"),
    [
        ({"length": 1e9}, "length = 1e\\+09 is out of range"),
        ({"length": 0}, "length = 0 is out of range"),
        ({"width": 1e-310}, "width = .* is out of range"),
        ({"width": 100}, "width = 100 is out of range"),
        ({"wave_cycles": 1e308}, "wave_cycles = .* is out of range"),
        ({"tone": 0.5}, "tone = 0.5 is out of range \\(whole numbers"),
        ({"tone": 7}, "tone = 7 is out of range"),
    ],
)
def test_values_out_of_range_are_refused(values, message):
    with pytest.raises(InputError, match=message):
        csv_to_strokes(one_row(**values), "t", tones=6, levels=6)
    assert csv_to_strokes(one_row(), "t", tones=6, levels=6).shape == (1, len(STROKE_COLUMNS))


def test_a_table_written_before_the_pressure_shape_columns_reads_with_them_zero():
    from tamkit.io.stroke_table import csv_to_strokes, strokes_to_csv
    from tamkit.names import STROKE_COLUMNS, STROKE_COLUMNS_V1

    row = np.zeros((1, len(STROKE_COLUMNS)))
    row[0, 2:8] = 0.5, 0.5, 0.1, 0.3, 2.0, 0.8
    new = strokes_to_csv(row)
    old_lines = [",".join(line.split(",")[: len(STROKE_COLUMNS_V1)]) for line in new.splitlines()]
    back = csv_to_strokes("\n".join(old_lines) + "\n", "old.csv")
    assert back.shape == (1, len(STROKE_COLUMNS)) and np.array_equal(back, row)
