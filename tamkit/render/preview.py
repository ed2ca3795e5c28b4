"""`tamkit preview` as a library call: shade a mesh with a TAM, on screen or into a PNG."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from tamkit.errors import UserError
from tamkit.images import encode_png
from tamkit.render.meshes import load_mesh
from tamkit.render.options import PreviewOptions
from tamkit.render.scene import HatchScene, frame_camera, make_plotter, render_image


def has_display() -> bool:
    """Whether an interactive window can open (an X or Wayland display, or not Linux)."""
    if os.name == "nt" or os.uname().sysname == "Darwin":
        return True
    return bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))


def render_preview(
    levels: list[list[np.ndarray]],
    mesh: str,
    options: PreviewOptions,
    window_size: tuple[int, int] = (800, 800),
    resolution: int = 64,
) -> np.ndarray:
    """Render one offscreen frame of a mesh shaded with the TAM; returns RGB pixels (top row first)."""
    geometry = load_mesh(mesh, resolution)
    plotter = make_plotter(window_size, off_screen=True)
    try:
        HatchScene(plotter, geometry, levels, options)
        frame_camera(plotter, geometry)
        return render_image(plotter)
    finally:
        plotter.close()


def preview(
    levels: list[list[np.ndarray]],
    mesh: str,
    options: PreviewOptions,
    screenshot: Path | None = None,
    window_size: tuple[int, int] = (800, 800),
    resolution: int = 64,
) -> None:
    """Show the preview in a window (keys: `tamkit.render.interactive.KEYS`) or write a screenshot.

    Raises
    ------
    UserError
        No display for a window, a mesh that cannot be loaded, or an unwritable screenshot path.
    """
    if screenshot is not None:
        if screenshot.is_dir():
            raise UserError(f"{screenshot}: is a folder (--screenshot takes a .png file name)")
        data = encode_png(render_preview(levels, mesh, options, window_size, resolution))
        tmp = screenshot.with_name(f".{screenshot.name}.tmp")
        try:
            tmp.write_bytes(data)
            tmp.replace(screenshot)
        except OSError as e:
            tmp.unlink(missing_ok=True)
            raise UserError(f"{screenshot}: cannot write ({e.strerror})") from None
        return
    if not has_display():
        raise UserError("no display for an interactive window: use --screenshot FILE.png to render offscreen")
    from tamkit.render.interactive import run

    geometry = load_mesh(mesh, resolution)
    plotter = make_plotter(window_size, off_screen=False)
    scene = HatchScene(plotter, geometry, levels, options)
    frame_camera(plotter, geometry)
    run(scene, options.outline_width)
