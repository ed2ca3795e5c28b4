"""Keys of the interactive preview window."""

from __future__ import annotations

import contextlib
import math
import signal
import time
from collections.abc import Callable, Iterator
from pathlib import Path

import numpy as np

from tamkit.errors import TamkitError
from tamkit.render.camera import VIEWS
from tamkit.render.keys import KEYS
from tamkit.render.scene import HatchScene, frame_camera
from tamkit.render.screenshots import write_screenshot


def _rotate(v: tuple[float, float, float], yaw: float, pitch: float) -> tuple[float, float, float]:
    x, y, z = v
    r = math.hypot(x, z)
    az, el = math.atan2(x, z) + yaw, math.atan2(y, r) + pitch
    el = max(-math.pi / 2 + 1e-3, min(math.pi / 2 - 1e-3, el))
    return (math.cos(el) * math.sin(az), math.sin(el), math.cos(el) * math.cos(az))


#: How often the window looks at the set's folder for changes, milliseconds.
WATCH_MS = 400


def run(scene: HatchScene, outline_width: float, source: Path | None = None) -> None:
    """Open the window and handle keys until it is closed; with ``source``, show that folder
    again whenever it changes (see `watch_folder`)."""
    bind_keys(scene, outline_width, source)
    with closed_by_signals(scene.plotter):
        scene.plotter.show(title="tamkit preview")


#: How often a window lets Python look at signals that arrived (Ctrl-C, kill), milliseconds.
SIGNAL_POLL_MS = 200


@contextlib.contextmanager
def closed_by_signals(plotter) -> Iterator[None]:
    """While a window's event loop runs: Ctrl-C, SIGTERM or SIGHUP close the window, and once it
    has closed the signal is raised again for the handlers that were there before (the command
    line's: one line, exit 128 + n).

    VTK's loop runs in C++: a Python signal handler runs only when Python code does, and an
    exception raised there is printed by VTK and swallowed. So the handlers here only note the
    signal and end the loop, and a repeating timer gives them a chance to run.
    """
    caught: list[int] = []

    def note(signum: int, frame: object) -> None:
        caught.append(signum)
        plotter.iren.interactor.TerminateApp()

    names = (signal.SIGINT, signal.SIGTERM, signal.SIGHUP)
    before = {sig: signal.signal(sig, note) for sig in names}
    plotter.iren.interactor.AddObserver("TimerEvent", lambda obj, event: None)
    plotter.iren.interactor.CreateRepeatingTimer(SIGNAL_POLL_MS)
    try:
        yield
    finally:
        for sig, handler in before.items():
            signal.signal(sig, handler)
    if caught:
        signal.raise_signal(caught[0])


def bind_keys(
    scene: HatchScene, outline_width: float, source: Path | None = None, extra: tuple = (), shot_name: str = "preview"
) -> Callable[[str | None], None]:
    """Add the `KEYS` handlers, the status line (and the key list, on ``h``) to the scene's plotter;
    with ``source``, watch that folder and show it again when it changes.

    ``scene`` may be anything with a `HatchScene`'s ``plotter``, ``mesh``, ``options``,
    ``has_chain`` and ``set_options`` (the studio passes its pair of scenes); ``extra`` lists
    more ``(key, description)`` pairs for the legend. Returns ``note(text)``, which shows a second
    status line (``None`` keeps the current one) and renders.
    """
    pl = scene.plotter
    status = {"shot": 0, "note": ""}
    legend_text = "\n".join(f"{k:>10}  {v}" for k, v in (*KEYS[:-2], *extra, *KEYS[-2:]))

    def caption() -> str:
        # plain ASCII with commas: VTK's default font draws no '|'
        o = scene.options
        return (
            f"{o.pipeline},  weights {o.weights} per {o.weights_at},  "
            f"mips {o.mips}{' (tinted)' if o.mip_view else ''}\n{'tone colours,  ' if o.tone_view else ''}"
            f"outline {'on' if o.outline_width > 0 else 'off'},  light {np.round(o.light_unit, 2).tolist()};  "
            "h: keys" + (f"\n{status['note']}" if status["note"] else "")
        )

    def refresh() -> None:
        line[0].SetInput(caption())  # the same text actor: no new actor
        pl.render()

    def note(text: str | None) -> None:
        if text is not None:
            status["note"] = text
        refresh()

    def light(yaw: float, pitch: float) -> None:
        scene.set_options(light_dir=_rotate(scene.options.light_unit, yaw, pitch))
        refresh()

    def toggle(field: str, a: object, b: object) -> None:
        scene.set_options(**{field: b if getattr(scene.options, field) == a else a})
        refresh()

    def toggle_mips() -> None:
        if scene.has_chain:
            toggle("mips", "authored", "auto")

    def outline() -> None:
        scene.set_options(outline_width=0.0 if scene.options.outline_width > 0 else (outline_width or 0.01))
        refresh()

    def shot() -> None:
        while Path(f"tamkit-{shot_name}-{status['shot']}.png").exists():
            status["shot"] += 1
        path = Path(f"tamkit-{shot_name}-{status['shot']}.png")
        pl.render()  # the window is live: no show() here, unlike render_image
        try:
            write_screenshot(path, np.asarray(pl.screenshot(return_img=True)))
            print(f"saved {path}")
        except TamkitError as e:  # a key in a live window: say why, keep the window
            print(f"tamkit: could not save a screenshot: {e}")

    def legend() -> None:  # off the mesh unless asked for
        if status.get("legend"):
            pl.remove_actor("keys")
            status["legend"] = False
        else:
            pl.add_text(legend_text, position="upper_left", font_size=8, color="gray", name="keys")
            status["legend"] = True
        pl.render()

    def view(name: str) -> None:
        frame_camera(pl, scene.mesh, view=VIEWS[name])
        pl.render()

    # keys VTK's own interactor style would also act on ('r' resets the camera along the current
    # direction, '3' toggles stereo): handled first, and the style does not see them
    own = {
        "r": lambda: view("front"),
        "1": lambda: view("front"),
        "2": lambda: view("side"),
        "3": lambda: view("top"),
        "t": lambda: toggle("tone_view", False, True),
    }

    def on_char(obj: object, event: str) -> None:
        action = own.get(pl.iren.interactor.GetKeySym())
        if action is not None:
            action()
            pl.iren.interactor.GetCommand(tag).SetAbortFlag(1)

    # a text actor at a fixed pixel size (a corner annotation would shrink it to fit the viewport)
    line = [pl.add_text(caption(), position=(6, 6), font_size=7, color="black", name="status", render=False)]
    if pl.iren is None:  # offscreen: the status line alone
        return note
    tag = pl.iren.interactor.AddObserver("CharEvent", on_char, 10.0)
    pl.add_key_event("h", legend)
    step = math.radians(15)
    pl.add_key_event("Left", lambda: light(-step, 0.0))
    pl.add_key_event("Right", lambda: light(step, 0.0))
    pl.add_key_event("bracketleft", lambda: light(0.0, -step))
    pl.add_key_event("bracketright", lambda: light(0.0, step))
    pl.add_key_event("o", outline)
    pl.add_key_event("k", lambda: toggle("weights", "continuous", "seed"))
    pl.add_key_event("n", lambda: toggle("weights_at", "fragment", "vertex"))
    pl.add_key_event("m", toggle_mips)
    pl.add_key_event("l", lambda: toggle("mip_view", False, True))
    pl.add_key_event("g", lambda: toggle("pipeline", "gamma", "linear"))
    pl.add_key_event("i", shot)
    if source is not None:
        watch_folder(scene, source, status, refresh)
    return note


def watch_folder(scene: HatchScene, folder: Path, status: dict, refresh: Callable[[], None]) -> None:
    """Hot reload: poll ``folder`` every `WATCH_MS`; once a change has settled, load the set again
    and show it with the same camera, light and options. A set that cannot be loaded (a run still
    writing, a level saved half-way) leaves the last good one on screen and says why."""
    from tamkit.io.watch import ChangeWatcher
    from tamkit.tam import load_tam

    watcher = ChangeWatcher(folder)
    interactor = scene.plotter.iren.interactor
    interactor.CreateRepeatingTimer(WATCH_MS)
    last = [0.0]

    def tick(obj: object, event: str) -> None:
        # every timer of the window raises TimerEvent: poll at WATCH_MS whatever else runs
        if time.monotonic() - last[0] < 0.9 * WATCH_MS / 1000:
            return
        last[0] = time.monotonic()
        if not watcher.poll():
            return
        try:
            scene.set_tam(load_tam(folder))
            status["note"] = f"reloaded {folder.name} at {time.strftime('%H:%M:%S')}"
        except TamkitError as e:
            status["note"] = f"not reloaded: {e}; showing the last good set"
        refresh()

    interactor.AddObserver("TimerEvent", tick)
