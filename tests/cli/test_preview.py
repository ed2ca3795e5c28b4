import os
import shutil
import subprocess
import sys

import numpy as np
import pytest

from tamkit.io.images import read_image, write_png

pytest.importorskip("pyvista")


def test_screenshot(run_cli, tam_dir, tmp_path):
    shot = tmp_path / "s.png"
    r = run_cli(
        "preview", tam_dir, "--mesh", "torus", "--screenshot", shot, "--window-size", "96x64", "--resolution", "16"
    )
    assert r.code == 0, r.err
    img = read_image(shot)
    assert img.shape == (64, 96, 3)
    assert img.min() < 100 and img.max() == 255  # something hatched on white


def test_screenshot_of_a_plain_folder_uses_gpu_mips(run_cli, reference_dir, tmp_path):
    shot = tmp_path / "s.png"
    assert run_cli("preview", reference_dir, "--screenshot", shot, "--window-size", "64x64").code == 0
    r = run_cli("preview", reference_dir, "--mips", "authored", "--screenshot", shot)
    assert r.code == 2 and "mip chain must go down to 1x1" in r.err


def test_mesh_files(run_cli, tam_dir, tmp_path):
    import pyvista as pv

    good = tmp_path / "cube.stl"
    pv.Cube().triangulate().save(good)
    shot = tmp_path / "s.png"
    assert run_cli("preview", tam_dir, "--mesh", good, "--screenshot", shot, "--window-size", "48x48").code == 0
    garbage = tmp_path / "bad.ply"
    garbage.write_text("this is not a mesh")
    empty = tmp_path / "empty.obj"
    empty.write_text("# nothing\n")
    for mesh, msg in ((garbage, "no mesh read"), (empty, "no mesh read"), ("dodecahedron", "neither a built-in")):
        r = run_cli("preview", tam_dir, "--mesh", mesh, "--screenshot", tmp_path / "x.png")
        assert r.code == 2 and msg in r.err and r.err.count("\n") == 1, r.err
        assert not (tmp_path / "x.png").exists()


@pytest.mark.parametrize(
    ("args", "msg"),
    [
        (["--light-dir", "0,0,0"], "must not be zero"),
        (["--light-dir", "1,nan,0"], "finite"),
        (["--tile-factor", "0"], "--tile-factor"),
        (["--outline-width", "-1"], "--outline-width"),
        (["--color", "red"], "--color"),
        (["--window-size", "10"], "--window-size"),
        (["--weights", "other"], "Invalid value for '--weights'"),
    ],
)
def test_bad_options(run_cli, tam_dir, tmp_path, args, msg):
    r = run_cli("preview", tam_dir, *args, "--screenshot", tmp_path / "x.png")
    assert r.code == 2 and msg in r.err and r.err.count("\n") == 1, r.err
    assert not (tmp_path / "x.png").exists()


def test_broken_tam_folders(run_cli, tam_dir, tmp_path):
    import shutil

    broken = tmp_path / "broken"
    shutil.copytree(tam_dir, broken)
    (broken / "mips" / "hatch_2_3.png").unlink()
    r = run_cli("preview", broken, "--screenshot", tmp_path / "x.png")
    assert r.code == 2 and "hatch_2_3.png: no such image file" in r.err
    four = tmp_path / "four"
    four.mkdir()
    for k in range(4):
        write_png(four / f"t{k}.png", np.full((8, 8), 200 - 40 * k, np.uint8))
    r = run_cli("preview", four, "--screenshot", tmp_path / "x.png")
    assert r.code == 2 and "has 4 tones; this needs exactly 6" in r.err
    r = run_cli("preview", tmp_path / "nowhere", "--screenshot", tmp_path / "x.png")
    assert r.code == 2 and "no such folder" in r.err


def test_window_needs_a_display(run_cli, tam_dir, monkeypatch):
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    r = run_cli("preview", tam_dir)
    assert r.code == 2 and "use --screenshot" in r.err
    # a DISPLAY no X server answers on: refused in one line (VTK only warns, and exits 0)
    monkeypatch.setenv("DISPLAY", ":987")
    monkeypatch.delenv("VTK_DEFAULT_OPENGL_WINDOW", raising=False)
    r = run_cli("preview", tam_dir)
    assert r.code == 2 and "cannot connect to the X display ':987'" in r.err and r.err.count("\n") == 1
    # a display, but VTK told to render through EGL (offscreen only): refused, not a silent exit 0
    monkeypatch.setenv("DISPLAY", ":0")
    monkeypatch.setenv("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")
    r = run_cli("preview", tam_dir)
    assert r.code == 2 and "renders offscreen only" in r.err and r.err.count("\n") == 1


def test_generate_measure_and_export_never_import_vtk(tmp_path):
    code = (
        "import sys\n"
        "from tamkit_cli.main import main\n"
        "for argv in (['generate', '--out', sys.argv[1], '--size', '16', '-q'], ['measure', sys.argv[1], '-q'],\n"
        "             ['export', sys.argv[1], '--out', sys.argv[1] + 'x', '--format', 'dds,ktx2,unity', '-q']):\n"
        "    sys.argv = ['tamkit', *argv]\n"
        "    try:\n"
        "        main()\n"
        "    except SystemExit as e:\n"
        "        assert e.code == 0, e.code\n"
        "print(sorted(m for m in sys.modules if m.split('.')[0] in ('vtk', 'vtkmodules', 'pyvista', 'colour')))\n"
    )
    r = subprocess.run(
        [sys.executable, "-c", code, str(tmp_path / "t")],
        capture_output=True,
        text=True,
        env={**os.environ, "PYTHONPATH": ""},
    )
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip() == "[]"


def test_help_starts_without_numpy_or_opencv():
    code = (
        "import sys\n"
        "from tamkit_cli.main import main\n"
        "sys.argv = ['tamkit', '--help']\n"
        "try:\n"
        "    main()\n"
        "except SystemExit:\n"
        "    pass\n"
        "print(sorted(m for m in sys.modules if m.split('.')[0] in ('numpy', 'cv2', 'vtk', 'pyvista', 'rich')),"
        " file=sys.stderr)\n"
    )
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert r.returncode == 0 and r.stderr.strip() == "[]", r.stderr


def test_measure_export_and_preview_of_a_folder_never_load_numba(tmp_path, tam_dir):
    """numba (and the LLVM it brings, about 150 MB) is for drawing strokes only: building a TAM, or
    `measure`'s random-placement baseline of a tamkit folder's stroke table."""
    plain = tmp_path / "plain"
    plain.mkdir()
    for k in range(6):
        shutil.copy(tam_dir / f"hatch_{k}.png", plain / f"t{k}.png")
    code = (
        "import sys\n"
        "from tamkit_cli.main import main\n"
        "for argv in (['measure', sys.argv[3], '-q'],\n"
        "             ['export', sys.argv[1], '--out', sys.argv[2], '--format', 'dds', '-q'],\n"
        "             ['preview', sys.argv[1], '--screenshot', sys.argv[2] + '.png', '--window-size', '64x64']):\n"
        "    sys.argv = ['tamkit', *argv]\n"
        "    try:\n"
        "        main()\n"
        "    except SystemExit as e:\n"
        "        assert e.code in (0, None), e.code\n"
        "print(sorted(m for m in sys.modules if m.split('.')[0] in ('numba', 'llvmlite')))\n"
    )
    r = subprocess.run(
        [sys.executable, "-c", code, str(tam_dir), str(tmp_path / "x"), str(plain)],
        capture_output=True,
        text=True,
        env={**os.environ, "PYTHONPATH": ""},
    )
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip().splitlines()[-1] == "[]"
