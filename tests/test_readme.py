"""Every `tamkit` example in README.md, run exactly as written (in a scratch folder holding a copy of
assets/). The window example runs on a virtual X display (Xvfb) and is closed with its `q` key."""

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
#: README lines that are not tamkit examples: setting up (make, the venv, installing the command).
SETUP = re.compile(r"^(make |source \.venv/bin/activate|pipx |python3 -m pip )")


def readme_lines() -> list[str]:
    blocks = re.findall(r"```sh\n(.*?)```", (REPO / "README.md").read_text(), re.S)
    return [line for block in blocks for line in block.splitlines() if line.strip()]


def test_readme_has_only_tamkit_examples_and_setup_lines():
    lines = readme_lines()
    assert all(line.startswith("tamkit") or SETUP.match(line) for line in lines), lines
    assert any(line.startswith("source .venv/bin/activate") for line in lines)  # how to run tamkit after make


def opens_a_window(line: str) -> bool:
    return line.startswith(("tamkit preview", "tamkit studio")) and "--screenshot" not in line


def test_every_readme_example_runs_as_written(tmp_path, display, x_window):
    shutil.copytree(REPO / "assets", tmp_path / "assets")
    env = dict(os.environ, PATH=f"{Path(sys.executable).parent}:{os.environ['PATH']}", DISPLAY=display)
    env.pop("VTK_DEFAULT_OPENGL_WINDOW", None)  # set in this process by an offscreen test: a user has not set it
    examples = [line for line in readme_lines() if line.startswith("tamkit")]
    assert len(examples) >= 10
    for line in examples:
        if opens_a_window(line):
            title = "tamkit studio" if line.startswith("tamkit studio") else "tamkit preview"
            assert x_window(["bash", "-c", line], tmp_path, title).close() == 0, line
            continue
        r = subprocess.run(["bash", "-c", line], cwd=tmp_path, env=env, capture_output=True, text=True, timeout=300)
        assert r.returncode == 0, f"{line}\n{r.stderr}"
    assert (tmp_path / "soft" / "tam.json").exists() and (tmp_path / "shot.png").exists()
    import json

    assert json.loads((tmp_path / "soft" / "tam.json").read_text())["parameters"]["tones"] == 8
    assert json.loads((tmp_path / "soft6" / "tam.json").read_text())["parameters"]["tones"] == 6
    assert (tmp_path / "ink_engines" / "dds" / "hatch_5.dds").exists()
