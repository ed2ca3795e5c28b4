"""The command line under hostile input and interruption: one clean line and exit 2 for every
refusal, 128 + n for a signal, no debris, no lost files (issue reproductions and their kin)."""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

EXE = str(Path(sys.executable).with_name("tamkit"))


def tamkit(*args, cwd=None, timeout=120, **kw):
    return subprocess.run([EXE, *map(str, args)], capture_output=True, text=True, cwd=cwd, timeout=timeout, **kw)


def one_clean_line(r) -> bool:
    return r.returncode == 2 and r.stderr.count("\n") == 1 and r.stderr.startswith("tamkit: error: ")


@pytest.fixture(scope="module")
def tam(tmp_path_factory):
    out = tmp_path_factory.mktemp("sets") / "tam"
    assert tamkit("generate", "--out", out, "--size", "32", "-q").returncode == 0
    return out


def debris(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.rglob("*") if ".tamkit-" in p.name)


def test_bare_tamkit_prints_help_and_succeeds():
    r = tamkit()
    assert r.returncode == 0 and "Commands:" in r.stdout and r.stderr == ""


def test_closed_and_full_stdout_give_one_line(tam):
    p = subprocess.Popen([EXE, "measure", tam], stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    p.stdout.close()
    assert p.wait(timeout=60) == 2
    assert p.stderr.read().decode() == "tamkit: error: standard output was closed before tamkit finished writing\n"
    with open("/dev/full", "w") as full:
        r = subprocess.run([EXE, "measure", tam], stdout=full, stderr=subprocess.PIPE, text=True, timeout=60)
    assert (
        r.returncode == 2 and r.stderr == "tamkit: error: cannot write to standard output (No space left on device)\n"
    )


def test_names_with_newlines_and_bad_bytes_are_escaped(tmp_path):
    r = tamkit("measure", "a\nb.png", cwd=tmp_path)
    assert one_clean_line(r) and "a\\nb.png" in r.stderr
    out = os.fsdecode(b"\xff")
    r = tamkit("generate", "--out", out, "--size", "8", "-q", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    page = (tmp_path / out / "report.html").read_text()
    assert "\\xff" in page  # the title names the folder, escaped: the page stays valid UTF-8


def test_user_files_survive_regeneration(tmp_path):
    s = tmp_path / "s"
    assert tamkit("generate", "--out", s, "--size", "8", "-q").returncode == 0
    (s / "notes.txt").write_text("x")
    assert tamkit("generate", "--out", s, "--size", "16", "--seed", "2", "-q").returncode == 0
    assert (s / "notes.txt").read_text() == "x" and json.loads((s / "tam.json").read_text())["seed"] == 2
    assert len(list((s / "mips").glob("*.png"))) == 6 * 5 and debris(tmp_path) == []
    e = tmp_path / "e"
    assert tamkit("export", s, "--out", e, "--format", "dds", "-q").returncode == 0
    (e / "readme.txt").write_text("mine")
    assert tamkit("export", s, "--out", e, "--format", "png", "-q").returncode == 0
    assert (e / "readme.txt").read_text() == "mine" and not (e / "dds").exists() and (e / "png").is_dir()


def test_export_into_its_own_input_is_refused(tam, tmp_path):
    for out in (tam, tam.parent):
        r = tamkit("export", tam, "--out", out, "--force", "--format", "dds")
        assert one_clean_line(r) and "input" in r.stderr
    assert (tam / "tam.json").exists()


def test_reports_do_not_overwrite_others_files(tam, tmp_path):
    mine = tmp_path / "mine.json"
    mine.write_text("mine")
    r = tamkit("measure", tam, "--json", mine)
    assert one_clean_line(r) and "use --force" in r.stderr and mine.read_text() == "mine"
    ours = tmp_path / "ours.json"
    assert tamkit("measure", tam, "--json", ours).returncode == 0
    assert tamkit("measure", tam, "--json", ours).returncode == 0  # tamkit's own report is replaced
    r = tamkit("measure", tam, "--json", tam / "tam.json", "--force")
    assert one_clean_line(r) and "files being read" in r.stderr
    json.loads((tam / "tam.json").read_text())
    assert tamkit("measure", tam, "--json", mine, "--force").returncode == 0


def test_screenshots_do_not_overwrite_others_files(tam, tmp_path):
    import numpy as np

    from tamkit.errors import OutputError
    from tamkit.render.screenshots import write_screenshot

    pixels = np.zeros((4, 4, 3), np.uint8)
    mine = tmp_path / "mine.png"
    mine.write_bytes((tam / "hatch_0.png").read_bytes())  # a PNG, but not a screenshot of tamkit's
    with pytest.raises(OutputError, match="use --force"):
        write_screenshot(mine, pixels)
    write_screenshot(tmp_path / "ours.png", pixels)
    write_screenshot(tmp_path / "ours.png", pixels)  # tamkit's own screenshot is replaced
    with pytest.raises(OutputError, match="files being read"):
        write_screenshot(tam / "hatch_0.png", pixels, force=True, inputs=(tam / "hatch_0.png",))
    write_screenshot(mine, pixels, force=True)
    r = tamkit("preview", tam, "--screenshot", tam / "hatch_0.png", "--window-size", "32x32", "--force")
    assert one_clean_line(r) and "files being read" in r.stderr  # the command protects the set's files


def test_a_special_file_as_output_stays_special(tam, tmp_path):
    r = tamkit("measure", tam, "--json", os.devnull)
    assert r.returncode == 0 and Path(os.devnull).is_char_device()
    fifo = tmp_path / "fifo"
    os.mkfifo(fifo)
    r = tamkit("measure", tam, "--json", fifo, timeout=30)
    assert one_clean_line(r) and "no reader" in r.stderr


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["measure", "{tam}", "--pattern", "{tone}{tone}"], "must contain {tone} once"),
        (["preview", "{tam}", "--light-dir", "0,0,0", "--screenshot", "x.png"], "--light-dir"),
        (["preview", "{tam}", "--resolution", "2048"], "2048 is not in the range"),
        (["generate", "--out", "/", "--force", "--size", "8"], "root of the file system"),
        (["generate", "--out", "/proc/tamkit", "--size", "8"], "system file system"),
        (["generate", "--out", "a" * 256, "--size", "8"], "longer than 255 bytes"),
    ],
)
def test_bad_paths_and_values(tam, tmp_path, args, message):
    r = tamkit(*(a.replace("{tam}", str(tam)) for a in args), cwd=tmp_path)
    assert one_clean_line(r) and message in r.stderr, r.stderr
    assert debris(tmp_path) == [] and not (tmp_path / "x.png").exists()


def test_huge_light_direction_still_lights(tam):
    from tamkit.render.options import PreviewOptions
    from tamkit.render.preview import render_preview
    from tamkit.tam import load_tam

    t = load_tam(tam)
    big = render_preview(t, "sphere", PreviewOptions(light_dir=(1e200, 0, 1e200)), (48, 48), resolution=12)
    unit = render_preview(t, "sphere", PreviewOptions(light_dir=(1, 0, 1)), (48, 48), resolution=12)
    assert (big == unit).all() and big.min() < 200


@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGHUP, signal.SIGINT])
def test_signals_clean_up_and_exit_128_plus_n(tmp_path, sig):
    (tmp_path / "s").mkdir()
    p = subprocess.Popen(
        [EXE, "generate", "--out", tmp_path / "s" / "tam", "--size", "2048", "-q"],  # long enough to be stopped mid-run
        stderr=subprocess.PIPE,
        text=True,
    )
    deadline = time.time() + 60
    while not any(".tamkit-tmp-" in n for n in os.listdir(tmp_path / "s")) and time.time() < deadline:
        time.sleep(0.02)  # wait until the temporary folder exists: the interesting moment
    p.send_signal(sig)
    code = p.wait(timeout=60)
    assert code == (130 if sig == signal.SIGINT else 128 + sig)
    assert p.stderr.read().count("\n") == 1
    assert os.listdir(tmp_path / "s") == []  # nothing left, not even the parent's contents


SLOW_IMPORT = """
import sys, time
from pathlib import Path
class Slow:  # stands for numpy, OpenCV and VTK taking their time to import
    def find_spec(self, name, path=None, target=None):
        if name == "tamkit_cli.main":
            Path(sys.argv[1]).write_text("importing")
            time.sleep(60)
sys.meta_path.insert(0, Slow())
from tamkit_cli.entry import main
main()
"""


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM])
def test_a_signal_while_importing_gives_one_line_not_a_traceback(tmp_path, sig):
    marker = tmp_path / "marker"
    p = subprocess.Popen([sys.executable, "-c", SLOW_IMPORT, marker], stderr=subprocess.PIPE, text=True)
    deadline = time.time() + 60
    while not marker.exists() and time.time() < deadline:
        time.sleep(0.01)
    p.send_signal(sig)
    code = p.wait(timeout=30)
    assert code == 128 + sig
    assert p.stderr.read() == ("tamkit: interrupted\n" if sig == signal.SIGINT else "tamkit: stopped by SIGTERM\n")


def test_sigkill_debris_is_cleaned_by_the_next_run(tmp_path):
    out = tmp_path / "tam"
    assert tamkit("generate", "--out", out, "--size", "16", "-q").returncode == 0
    (out / "notes.txt").write_text("keep")
    p = subprocess.Popen([EXE, "generate", "--out", out, "--size", "512", "-q"])
    deadline = time.time() + 60
    while not any(".tamkit-tmp-" in n for n in os.listdir(tmp_path)) and time.time() < deadline:
        time.sleep(0.02)
    p.kill()
    p.wait(timeout=60)
    assert debris(tmp_path)  # a kill leaves its temporary folder ...
    assert tamkit("generate", "--out", out, "--size", "16", "-q").returncode == 0
    assert debris(tmp_path) == [] and (out / "notes.txt").read_text() == "keep"  # ... the next run removes it
