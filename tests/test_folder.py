import json

import numpy as np
import pytest

from tamkit.errors import UserError
from tamkit.folder import (
    atomic_folder,
    hatch_set_of,
    is_tam_folder,
    parse_strokes_csv,
    read_tam_folder,
    strokes_csv,
    write_tam_files,
)


@pytest.fixture
def tam_dir(tmp_path, small_tam):
    out = tmp_path / "tam"
    with atomic_folder(out) as tmp:
        write_tam_files(tmp, small_tam)
    return out


def test_round_trip(tam_dir, small_tam):
    assert is_tam_folder(tam_dir)
    hs = read_tam_folder(tam_dir)
    assert hs.targets == list(small_tam.config.ladder)
    assert np.array_equal(hs.strokes, small_tam.strokes)
    for k, levels in enumerate(small_tam.images):
        for j, img in enumerate(levels):
            assert np.array_equal(hs.tones[k][j].image, img)
            assert hs.tones[k][j].file == f"mips/hatch_{k}_{j}.png"


def test_strokes_csv_is_exact(small_tam):
    assert np.array_equal(parse_strokes_csv(strokes_csv(small_tam.strokes), "x"), small_tam.strokes)


def edit_manifest(folder, fn):
    m = json.loads((folder / "tam.json").read_text())
    fn(m)
    (folder / "tam.json").write_text(json.dumps(m))


def test_manifest_pointing_outside_is_refused(tam_dir):
    edit_manifest(tam_dir, lambda m: m["tones"][0]["levels"][0].update(file="../../etc/passwd"))
    with pytest.raises(UserError, match="points outside the folder"):
        read_tam_folder(tam_dir)


def test_size_mismatch_and_missing_file(tam_dir):
    edit_manifest(tam_dir, lambda m: m["tones"][1]["levels"][2].update(size=[7, 7]))
    with pytest.raises(UserError, match="is 32x32 but tam.json says"):
        read_tam_folder(tam_dir)
    edit_manifest(tam_dir, lambda m: m["tones"][1]["levels"][2].update(size=[32, 32]))
    (tam_dir / "mips" / "hatch_3_1.png").unlink()
    with pytest.raises(UserError, match="hatch_3_1.png: no such file"):
        read_tam_folder(tam_dir)


def test_broken_manifests(tam_dir):
    (tam_dir / "tam.json").write_text("{not json")
    with pytest.raises(UserError, match="not valid JSON"):
        read_tam_folder(tam_dir)
    (tam_dir / "tam.json").write_text('{"format": "tamkit-tam", "format_version": 9}')
    with pytest.raises(UserError, match="unsupported format_version"):
        read_tam_folder(tam_dir)


def test_atomic_folder_replaces_only_on_success(tmp_path, small_tam):
    out = tmp_path / "x"
    out.mkdir()
    (out / "old").write_text("old")
    with pytest.raises(RuntimeError), atomic_folder(out) as tmp:
        (tmp / "new").write_text("new")
        raise RuntimeError
    assert [p.name for p in tmp_path.iterdir()] == ["x"] and (out / "old").exists()
    with atomic_folder(out) as tmp:
        (tmp / "new").write_text("new")
    assert [p.name for p in out.iterdir()] == ["new"]
    assert [p.name for p in tmp_path.iterdir()] == ["x"]


def test_hatch_set_of(small_tam):
    hs = hatch_set_of(small_tam)
    assert len(hs.tones) == 6 and hs.tones[2][3].size == (16, 16)
