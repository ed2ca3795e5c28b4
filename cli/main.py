"""The ``tamkit`` command: parse arguments, call the library, print.

User errors print one line (``tamkit: error: …``) and exit with status 2; nothing is written.
Heavy modules are imported inside the commands, so ``tamkit --help`` starts quickly.
"""

from __future__ import annotations

import os
import signal
import sys
import time
import warnings
from pathlib import Path

import click
from tamkit_cli import parsing

from tamkit._version import __version__
from tamkit.errors import OutputError, TamkitError
from tamkit.export.formats import FORMATS as EXPORT_FORMATS
from tamkit.generate.styles import STYLES
from tamkit.io.files import describe
from tamkit.names import Ideal, MipSource, Pipeline, Projection, WeightsAt, WeightTable, choices
from tamkit.render.keys import KEYS as PREVIEW_KEYS
from tamkit.render.keys import STUDIO_KEYS


@click.group(context_settings={"help_option_names": ["-h", "--help"], "max_content_width": 100})
@click.version_option(__version__, prog_name="tamkit")
def app() -> None:
    """Author tonal art maps (hatch textures) and measure hatch sets."""


def say(line: str) -> None:
    """Print a line to standard output (a closed or full stdout becomes a `StdoutError`)."""
    try:
        sys.stdout.write(line + "\n")
        sys.stdout.flush()
    except BrokenPipeError:
        raise StdoutError("standard output was closed before tamkit finished writing") from None
    except OSError as e:
        raise StdoutError(f"cannot write to standard output ({e.strerror})") from None


class StdoutError(OutputError):
    """Standard output cannot be written."""


def _progress_enabled(quiet: bool) -> bool:
    return not quiet and sys.stderr.isatty()


def plural(n: int, word: str) -> str:
    return f"{n} {word}{'' if n == 1 else 's'}"


@app.command()
@click.option(
    "--out",
    "-o",
    type=click.Path(path_type=Path),
    required=True,
    help="Output folder (created; replaced if it is a tamkit set).",
)
@click.option(
    "--config", type=click.Path(path_type=Path), help="TOML file of settings; options given here override it."
)
@click.option("--size", type=int, help="Width of level 0: a power of two, 8-8192.  [default: 512]")
@click.option("--tones", type=int, help="Number of tones, 2-16.  [default: 6]")
@click.option("--seed", type=int, help="Random seed; the same seed gives the same bytes.  [default: 0]")
@click.option(
    "--ladder",
    help="Target tones: 'reference' (the Unity book set's L* 93.0 ... 23.9), 'even' "
    "(L* 92 ... 22), L* values light to dark, e.g. 90,75,60,45,30,15, or fit:lambert / fit:linear "
    "(solved so the shaded response follows that curve, for --pipeline and --weights).  [default: reference]",
)
@click.option(
    "--pipeline",
    type=click.Choice(choices(Pipeline)),
    default=Pipeline.GAMMA.value,
    show_default=True,
    help="The shading pipeline a fit: ladder is solved for.",
)
@click.option(
    "--weights",
    type=click.Choice(choices(WeightTable)),
    default=WeightTable.CONTINUOUS.value,
    show_default=True,
    help="The weight table a fit: ladder is solved for.",
)
@click.option(
    "--ambient",
    type=float,
    default=0.0,
    show_default=True,
    help="A fit: ladder's floor: the ideal's luminance at n.l = 0 (0.05 keeps the darkest tone from black).",
)
@click.option("--style", help=f"Stroke style: {', '.join(STYLES)}.  [default: pencil]")
@click.option(
    "--export",
    "export_formats",
    help="Also export for engines into OUT/export/: formats as for 'tamkit export --format', e.g. dds,ktx2,unity.",
)
@click.option(
    "--force",
    is_flag=True,
    help="Write into a non-empty folder that is not a tamkit set (keeps what it does not replace).",
)
@click.option("--quiet", "-q", is_flag=True, help="No progress bar or summary.")
def generate(
    out: Path,
    config: Path | None,
    size: int | None,
    tones: int | None,
    seed: int | None,
    ladder: str | None,
    pipeline: str,
    weights: str,
    ambient: float,
    style: str | None,
    export_formats: str | None,
    force: bool,
    quiet: bool,
) -> None:
    """Draw a tonal art map: every tone at every mip level, nested, tileable, calibrated.

    Writes OUT/hatch_0.png … (level 0, lightest first), OUT/mips/ (every level), OUT/strokes.csv,
    OUT/tam.json and the calibration report OUT/report.html, report.json, contact_sheet.png.
    """
    from tamkit.generate.builder import stroke_level_count
    from tamkit.io.settings_file import read_toml
    from tamkit.jobs import generate_folder

    file_values = read_toml(config) if config is not None else None
    cfg, fit = parsing.generate_config(
        file_values, pipeline, weights, ambient, size=size, tones=tones, seed=seed, ladder=ladder, style=style
    )
    if fit is not None and not quiet:
        say(fit.summary())
    inputs = () if config is None else (config,)
    export = None if export_formats is None else parsing.parse_formats(export_formats, option="--export")
    start = time.perf_counter()
    if _progress_enabled(quiet):
        from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn

        total = cfg.tones * stroke_level_count(cfg)
        with Progress(
            TextColumn("{task.description}"),
            BarColumn(),
            TextColumn("{task.completed}/{task.total}"),
            TimeElapsedColumn(),
            transient=True,
        ) as bar:
            task = bar.add_task("drawing strokes", total=total)

            def progress(tone: int, level: int, done: int) -> None:
                bar.update(task, completed=done, description=f"tone {tone} level {level}")

            result = generate_folder(cfg, out, force, progress, export, inputs)
    else:
        result = generate_folder(cfg, out, force, export=export, inputs=inputs)
    if not quiet:
        s = result.report.summary
        say(
            f"wrote {describe(out)}: {plural(cfg.tones, 'tone')} x {plural(cfg.levels, 'level')} ({cfg.size}px), "
            f"{plural(len(result.tam.strokes), 'stroke')}, max |error| {s.max_error_L:.3f} L*, "
            f"{time.perf_counter() - start:.2f} s"
        )
        flagged = f"  ({plural(s.flags, 'problem')} flagged)" if s.flags else ""
        say(f"report: {describe(out / 'report.html')}{flagged}")


@app.command()
@click.argument("paths", nargs=-1, required=True, type=click.Path(path_type=Path))
@click.option(
    "--pattern",
    help="Group tone x level files by name, e.g. 'name{tone}_{level}.png'. Levels are "
    "ordered by size, so level numbers may count either way.",
)
@click.option("--json", "json_file", type=click.Path(path_type=Path), help="Write the report JSON to this file.")
@click.option(
    "--report",
    type=click.Path(path_type=Path),
    help="Write report.html, report.json and contact_sheet.png into this folder.",
)
@click.option("--force", is_flag=True, help="Replace a --json file or --report folder that tamkit did not write.")
@click.option("--strict", is_flag=True, help="Exit with status 1 when anything is flagged (for build checks).")
@click.option("--quiet", "-q", is_flag=True, help="Print nothing.")
def measure(
    paths: tuple[Path, ...],
    pattern: str | None,
    json_file: Path | None,
    report: Path | None,
    force: bool,
    strict: bool,
    quiet: bool,
) -> int:
    """Measure any hatch set: tone per image in linear light, drift across levels, nesting, seams.

    PATHS: a tamkit folder, a folder of images (one per tone, in name order), or image files in
    tone order.

    Problems (a level whose tone drifts more than 2 L* from full size, a tone not darker than the
    previous one, broken nesting, visible seams, misses of a tamkit set's targets) are listed under
    "flags" in the report.
    """
    from tamkit.jobs import measure_paths

    rep = measure_paths(list(paths), pattern, json_file, report, force)
    code = 1 if strict and rep.flags else 0
    if quiet:
        return code
    for t in rep.tones:
        lv = t.levels
        line = f"tone {t.tone}: L* {lv[0].L:6.2f}  mean code {lv[0].mean_code:.3f}  mean Y {lv[0].mean_Y:.3f}"
        if len(lv) > 1:
            line += f"  {plural(len(lv), 'level')}, max drift {max(abs(e.drift_L) for e in lv):.2f} L*"
        if t.target_L is not None:
            line += f"  target {t.target_L:g}"
        say(line)
    flags = rep.flags
    say(f"{plural(len(flags), 'problem')} flagged")
    for f in flags[:20]:
        say(f"  tone {f.tone} level {f.level} ({f.size[0]}x{f.size[1]}): {f.kind.value}: {f.detail}")
    if len(flags) > 20:
        say(f"  … and {len(flags) - 20} more (see the report)")
    return code


@app.command(epilog="Formats:\n\n\b\n" + "\n".join(f"  {k:<11} {v.description}" for k, v in EXPORT_FORMATS.items()))
@click.argument("paths", nargs=-1, required=True, type=click.Path(path_type=Path))
@click.option(
    "--out",
    "-o",
    type=click.Path(path_type=Path),
    required=True,
    help="Output folder (created; an earlier tamkit export there is replaced, files you added are kept).",
)
@click.option("--format", "formats", required=True, help="Comma-separated formats, e.g. dds,ktx2,unity (below).")
@click.option("--pattern", help="Group tone x level files by name, as for 'tamkit measure'.")
@click.option(
    "--force",
    is_flag=True,
    help="Write into a non-empty folder that is not a tamkit export (keeps what it does not replace).",
)
@click.option("--quiet", "-q", is_flag=True, help="Print nothing.")
def export(paths: tuple[Path, ...], out: Path, formats: str, pattern: str | None, force: bool, quiet: bool) -> None:
    """Export any hatch set for engines with every level intact: DDS, KTX2, packed, PNG, templates.

    PATHS: a tamkit folder, a folder of images (one per tone), or image files in tone order — as
    for 'tamkit measure'. A set without its own mip levels gets them made from level 0 by area
    averages in linear light, so it keeps its tone at a distance (strokes are not re-drawn).

    Writes one folder per format and OUT/export.json (tone order, levels, colour space, per-engine
    import notes). The textures are data for the seed's gamma-space shader: import them without
    sRGB decoding.
    """
    from tamkit.jobs import export_folder

    result = export_folder(list(paths), out, parsing.parse_formats(formats), force, pattern)
    if not quiet:
        n = sum(len(v) for v in result.manifest["files"].values())
        formats = ", ".join(result.manifest["formats"])
        say(f"wrote {describe(out)}: {plural(n, 'file')} ({formats}); see {describe(out / 'export.json')}")
        if result.levels_made:
            say("levels made from full size by area averages in linear light (strokes are not re-drawn)")


#: Options the preview and the response measurement share.
WEIGHTS_OPTION = click.option(
    "--weights",
    type=click.Choice(choices(WeightTable)),
    default=WeightTable.CONTINUOUS.value,
    show_default=True,
    help="Weight table: continuous, or the published one with its jump in the lightest band.",
)
PIPELINE_OPTION = click.option(
    "--pipeline",
    type=click.Choice(choices(Pipeline)),
    default=Pipeline.GAMMA.value,
    show_default=True,
    help="gamma: blend code values as the seed does; linear: decode sRGB before filtering, blend in light.",
)
MIPS_OPTION = click.option(
    "--mips",
    type=click.Choice(choices(MipSource)),
    default=None,
    help="Sample the TAM's own mip levels, or GPU-generated ones.  [default: authored when the set has them]",
)


@app.command(epilog="Keys in the window:\n\n\b\n" + "\n".join(f"  {k:>10}  {v}" for k, v in PREVIEW_KEYS))
@click.argument("tam_dir", type=click.Path(path_type=Path))
@click.option(
    "--mesh",
    default="sphere",
    show_default=True,
    help="Built-in mesh (plane, sphere, torus, knot, airplane, nut) or a mesh file pyvista reads "
    "(.obj .ply .stl .vtp .vtk .glb).",
)
@click.option(
    "--light-dir", help="Direction towards the light, world coordinates, fixed in the world.  [default: 0.5,0.6,1]"
)
@click.option("--tile-factor", type=float, help="Texture coordinates are multiplied by this.  [default: 1]")
@click.option("--color", help="Tint: R,G,B in 0..1 (or 0..255, or #rrggbb).  [default: 1,1,1]")
@click.option(
    "--outline-width",
    type=float,
    help="Outline width as a fraction of the mesh's size; 0 = no outline.  [default: 0.01]",
)
@click.option("--outline-color", help="Outline colour, as --color.  [default: 0,0,0]")
@WEIGHTS_OPTION
@click.option(
    "--weights-at",
    type=click.Choice(choices(WeightsAt)),
    default=WeightsAt.FRAGMENT.value,
    show_default=True,
    help="Evaluate the weights per pixel or per vertex (as the seed does).",
)
@MIPS_OPTION
@click.option("--mip-view", is_flag=True, help="Tint each mip level with its own colour.")
@PIPELINE_OPTION
@click.option(
    "--camera-elevation",
    type=float,
    default=90.0,
    show_default=True,
    help="Angle between the view and the mesh's plane, degrees: 90 = front view, small = grazing.",
)
@click.option("--camera-azimuth", type=float, default=0.0, show_default=True, help="Turn of the view, degrees.")
@click.option("--zoom", type=float, default=1.35, show_default=True, help="Magnification after fitting the mesh.")
@click.option(
    "--projection", type=click.Choice(choices(Projection)), default=Projection.PERSPECTIVE.value, show_default=True
)
@click.option("--screenshot", type=click.Path(path_type=Path), help="Render offscreen into this PNG and exit.")
@click.option("--force", is_flag=True, help="Replace a --screenshot file that tamkit did not write.")
@click.option("--window-size", default="800x800", show_default=True, help="Window or screenshot size, WxH.")
@click.option(
    "--resolution",
    type=click.IntRange(4, 1024),
    default=64,
    show_default=True,
    help="Tessellation of the built-in shapes (at most about 2 million triangles).",
)
def preview(
    tam_dir: Path,
    mesh: str,
    light_dir: str | None,
    tile_factor: float | None,
    color: str | None,
    outline_width: float | None,
    outline_color: str | None,
    weights: str,
    weights_at: str,
    mips: str | None,
    mip_view: bool,
    pipeline: str,
    camera_elevation: float,
    camera_azimuth: float,
    zoom: float,
    projection: str,
    screenshot: Path | None,
    force: bool,
    window_size: str,
    resolution: int,
) -> None:
    """Show a TAM on a mesh with the seed's "diffuse x 7" hatching shader.

    TAM_DIR is a tamkit folder (its own mip levels are sampled), or a folder of six images, lightest
    first (sampled with GPU-generated mipmaps). Opens an interactive window, which shows the folder
    again within about a second whenever it is regenerated or a level in it is saved; or with
    --screenshot renders offscreen (no display needed) and exits.
    """
    from tamkit.errors import InputError, OutputError
    from tamkit.io.manifest import is_tam_folder
    from tamkit.tam import load_tam

    size = parsing.parse_window_size(window_size)
    if not tam_dir.is_dir():
        raise InputError(f"{describe(tam_dir)}: no such folder")
    tam = load_tam(tam_dir)
    if mips is None:
        mips = MipSource.AUTHORED if is_tam_folder(tam_dir) else MipSource.AUTO
    options = parsing.preview_options(
        light_dir, tile_factor, color, outline_width, outline_color, weights, weights_at, mips, mip_view, pipeline
    )
    view = parsing.camera_view(camera_elevation, camera_azimuth, zoom, projection)
    tam.check_textures(tones=6, mip_chain=options.mips == MipSource.AUTHORED)
    from tamkit.render.preview import display_problem
    from tamkit.render.preview import preview as run_preview

    problem = None if screenshot is not None else display_problem()
    if problem is not None:
        raise OutputError(f"{problem}: no window can open; use --screenshot FILE.png to render offscreen")

    run_preview(tam, mesh, options, screenshot, size, resolution, force=force, view=view, source=tam_dir)
    if screenshot is not None:
        say(f"wrote {describe(screenshot)}")


@app.command()
@click.argument("samples", nargs=-1, required=True, type=click.Path(path_type=Path))
@click.option("--out", "-o", type=click.Path(path_type=Path), required=True, help="Settings file to write (TOML).")
@click.option("--force", is_flag=True, help="Replace an --out file (or its .png) that tamkit fit did not write.")
@click.option("--quiet", "-q", is_flag=True, help="Print nothing.")
def fit(samples: tuple[Path, ...], out: Path, force: bool, quiet: bool) -> None:
    """Estimate a stroke style from drawn or scanned swatches, as a settings file for 'tamkit generate --config'.

    SAMPLES: PNG or JPEG swatches (grey or RGB, at least 128 px), read against their paper; one,
    or a drawn set (one per tone: their L* become the ladder, each its own [[tone_stroke]]).
    Writes OUT and, beside it, OUT with .png: each sample next to a tone generated like it at
    the same L* and size.
    """
    from tamkit.jobs import fit_files

    rep = fit_files(list(samples), out, force)
    if quiet:
        return
    keys = (
        "angle",
        "cross",
        "second_share",
        "angle_jitter",
        "angle_spread",
        "length_min",
        "length_max",
        "width",
        "width_jitter",
        "darkness",
        "darkness_jitter",
        "core_spread",
        "curvature",
        "waviness",
        "pressure",
        "pressure_shape",
        "taper_start",
        "taper_end",
        "whole",
        "grain",
        "grain_scale",
        "patch_size",
        "patch_turn",
    )
    if rep.fit.scale > 1:
        size = "x".join(str(v) for v in rep.fit.samples[0].luminance.shape[::-1])
        say(
            f"samples fitted at 1/{rep.fit.scale} size ({size} px; the statistics are at that size, "
            "the settings' widths in the samples' own pixels)"
        )
    for row in rep.rows:
        say(f"{row['sample']}: L* {row['L']:.1f}")
        say(f"  {'statistic':<16}{'sample':>10}{'result':>10}")
        for k in keys:
            say(f"  {k:<16}{row['estimates'][k]:>10.3f}{row['result'][k]:>10.3f}")
        d, f = row["default"], row["fitted"]
        say(f"  style distance (1 = clearly different): default style {d.total:.2f}, fitted {f.total:.2f}")
    say(f"wrote {describe(rep.settings)} and {describe(rep.picture)}")


@app.command(
    epilog="Keys in the window (sliders on the left):\n\n\b\n"
    + "\n".join(f"  {k:>10}  {v}" for k, v in (*PREVIEW_KEYS[:-2], *STUDIO_KEYS, *PREVIEW_KEYS[-2:]))
)
@click.option(
    "--config",
    type=click.Path(path_type=Path),
    help="TOML settings to start from; saving the file in an editor rebuilds from it.",
)
@click.option("--style", help=f"Stroke style to start from: {', '.join(STYLES)}.  [default: pencil]")
@click.option("--size", type=int, default=256, show_default=True, help="Size of the TAM the studio builds.")
@click.option("--seed", type=int, help="Random seed.  [default: 0]")
@click.option("--ladder", help="Target tones, as for 'tamkit generate' (not fit:).  [default: reference]")
@click.option(
    "--mesh", default="sphere", show_default=True, help="Built-in mesh or mesh file, as for 'tamkit preview'."
)
@click.option("--light-dir", help="Direction towards the light.  [default: 0.5,0.6,1]")
@click.option("--tile-factor", type=float, help="Texture coordinates are multiplied by this.  [default: 1]")
@click.option("--outline-width", type=float, help="Outline width; 0 = no outline.  [default: 0.01]")
@WEIGHTS_OPTION
@PIPELINE_OPTION
@click.option("--window-size", default="1280x800", show_default=True, help="Window size, WxH.")
@click.option(
    "--compare", type=click.Path(path_type=Path), help="Another hatch set, shown beside on the same mesh (A/B)."
)
@click.option(
    "--save-dir",
    type=click.Path(path_type=Path),
    help="Where the s key writes studio-N.toml and studio-N/.  [default: the --config file's folder, or .]",
)
@click.option("--save-size", type=int, default=512, show_default=True, help="Size of the set the s key writes.")
@click.option("--resolution", type=click.IntRange(4, 1024), default=64, show_default=True, help="Tessellation.")
@click.option(
    "--screenshot", type=click.Path(path_type=Path), help="Render the studio offscreen into this PNG and exit."
)
@click.option("--force", is_flag=True, help="Replace a --screenshot file that tamkit did not write.")
def studio(
    config: Path | None,
    style: str | None,
    size: int,
    seed: int | None,
    ladder: str | None,
    mesh: str,
    light_dir: str | None,
    tile_factor: float | None,
    outline_width: float | None,
    weights: str,
    pipeline: str,
    window_size: str,
    compare: Path | None,
    save_dir: Path | None,
    save_size: int,
    resolution: int,
    screenshot: Path | None,
    force: bool,
) -> None:
    """A live authoring window: sliders for the strokes and the ladder, the mesh rebuilt as you move them.

    Builds run in the background (a newer change supersedes an older build); the tones show as a
    strip under the mesh, 't' colours the mesh by the tone it shows, 's' saves the settings and a
    full-size set. With --config, saving that file in an editor rebuilds from it.
    """
    from tamkit.errors import InputError, OutputError, SettingError
    from tamkit.generate.config import TamConfig
    from tamkit.generate.knobs import StudioSettings
    from tamkit.io.settings_file import read_toml

    size_wh = parsing.parse_window_size(window_size)
    overrides = {k: v for k, v in (("style", style), ("seed", seed)) if v is not None}
    if ladder is not None:
        overrides["ladder"] = parsing.parse_ladder(ladder)
    values = {**(read_toml(config) if config is not None else {}), **overrides}
    settings = StudioSettings.from_values(values)
    settings.config(size)
    try:
        TamConfig(size=save_size)
    except SettingError as e:
        raise SettingError("--save-size", e.message) from None
    options = parsing.preview_options(
        light_dir, tile_factor, None, outline_width, None, weights, None, None, False, pipeline
    )
    if save_dir is None:
        save_dir = config.parent if config is not None else Path(".")
    if not save_dir.is_dir():
        raise InputError(f"{describe(save_dir)}: no such folder (--save-dir)")
    compare_tam = None
    if compare is not None:
        from tamkit.tam import load_tam

        if not compare.is_dir():
            raise InputError(f"{describe(compare)}: no such folder (--compare)")
        compare_tam = load_tam(compare)
        compare_tam.check_textures(tones=6, mip_chain=False)
    from tamkit.io.safety import check_output_file
    from tamkit.render.preview import display_problem
    from tamkit.render.screenshots import is_tamkit_png, write_screenshot
    from tamkit.render.studio import Studio, run_studio

    if screenshot is not None:
        check_output_file(screenshot, force, is_tamkit_png)
    else:
        problem = display_problem()
        if problem is not None:
            raise OutputError(f"{problem}: the studio needs a window; use --screenshot FILE.png to render it offscreen")
    say(f"tamkit studio: building the first {size}px TAM ...")
    app_window = Studio(
        settings,
        size,
        mesh,
        options,
        size_wh,
        compare=compare_tam,
        compare_name=compare.name if compare is not None else "",
        config_path=config,
        overrides=overrides,
        save_dir=save_dir,
        save_size=save_size,
        off_screen=screenshot is not None,
        resolution=resolution,
    )
    if screenshot is not None:
        try:
            write_screenshot(screenshot, app_window.screenshot(), force)
        finally:
            app_window.close()
        say(f"wrote {describe(screenshot)}")
        return
    run_studio(app_window)


@app.command()
@click.argument("tam_dir", type=click.Path(path_type=Path))
@PIPELINE_OPTION
@WEIGHTS_OPTION
@click.option(
    "--ideal",
    type=click.Choice(choices(Ideal)),
    default="lambert",
    show_default=True,
    help="Curve to compare with: a Lambertian surface (Y = n.l), L* linear in n.l, or the TAM's own staircase.",
)
@click.option("--ambient", type=float, default=0.0, show_default=True, help="The ideal's floor: luminance at n.l = 0.")
@click.option(
    "--tile-factor",
    type=float,
    default=24.0,
    show_default=True,
    help="Texture coordinates are multiplied by this (high: each pixel averages texels, less pattern noise).",
)
@MIPS_OPTION
@click.option("--json", "json_file", type=click.Path(path_type=Path), help="Write the curves as JSON to this file.")
@click.option("--plot", type=click.Path(path_type=Path), help="Write a chart of the curves to this PNG.")
@click.option("--force", is_flag=True, help="Replace a --json or --plot file that tamkit did not write.")
@click.option("--quiet", "-q", is_flag=True, help="Print nothing.")
def response(
    tam_dir: Path,
    pipeline: str,
    weights: str,
    ideal: str,
    ambient: float,
    tile_factor: float,
    mips: str | None,
    json_file: Path | None,
    plot: Path | None,
    force: bool,
    quiet: bool,
) -> None:
    """Measure the tone the screen shows against n.l: a sphere lit from the camera, rendered offscreen.

    Every pixel of an orthographic sphere lit from the camera has a known n.l, so binning the
    rendered luminance gives the response the whole pipeline produces (tones, weights, filtering,
    blending, output encoding), printed beside the TAM's predicted curve and the chosen ideal.
    TAM_DIR is a tamkit folder or a folder of six images, lightest first.
    """
    from tamkit.errors import InputError
    from tamkit.io.manifest import is_tam_folder
    from tamkit.io.safety import check_output_file
    from tamkit.tam import load_tam

    if not 0.0 <= ambient < 1.0:
        raise click.BadParameter(f"expected 0 <= ambient < 1, got {ambient:g}", param_hint="'--ambient'")
    if not tam_dir.is_dir():
        raise InputError(f"{describe(tam_dir)}: no such folder")
    tam = load_tam(tam_dir)
    if mips is None:
        mips = MipSource.AUTHORED if is_tam_folder(tam_dir) else MipSource.AUTO
    options = parsing.preview_options(tile_factor=tile_factor, weights=weights, mips=mips, pipeline=pipeline)
    tam.check_textures(tones=6, mip_chain=options.mips == MipSource.AUTHORED)
    from tamkit.render.response import is_tamkit_response, measure_response, write_response_json, write_response_plot
    from tamkit.render.screenshots import is_tamkit_png

    for path, ours in ((json_file, is_tamkit_response), (plot, is_tamkit_png)):
        if path is not None:  # refuse a bad output before the work
            check_output_file(path, force, ours, tam.read_from)
    res = measure_response(tam, options, ideal=ideal, ambient=ambient)
    source = f"tamkit response {describe(tam_dir)} --pipeline {pipeline} --weights {weights} --ideal {ideal}"
    if json_file is not None:
        write_response_json(json_file, res, source, force, tam.read_from)
    if plot is not None:
        write_response_plot(plot, res, force, tam.read_from)
    if quiet:
        return
    say(f"{'n.l':>6} {'shown':>7} {'predicted':>9} {ideal:>9}   (L*, {pipeline} pipeline, {weights} weights)")
    for d, a, b, c in zip(res.diff, res.shown_L, res.predicted_L, res.ideal_L, strict=True):
        say(f"{d:6.3f} {a:7.2f} {b:9.2f} {c:9.2f}")
    worst, at = res.worst("ideal", res.follows)
    say(f"shown vs {ideal}: worst {worst:.2f} L* (at n.l {at:.2f}) up to n.l 5/7")
    beyond, at2 = res.worst("ideal", ~res.follows)
    if (~res.follows).any():
        say(f"  above 5/7 the x7 scheme blends the lightest tone to white: {beyond:.2f} L* (at n.l {at2:.2f})")
    worst_p, at_p = res.worst("predicted")
    say(f"shown vs predicted: worst {worst_p:.2f} L* (at n.l {at_p:.2f})")
    for path in (json_file, plot):
        if path is not None:
            say(f"wrote {describe(path)}")


class Interrupted(BaseException):
    """SIGTERM or SIGHUP arrived: unwind like Ctrl-C, so every temporary file is removed."""

    def __init__(self, signum: int):
        super().__init__(signum)
        self.signum = signum


def _on_signal(signum: int, frame: object) -> None:
    raise Interrupted(signum)


def _fail(message: str, code: int = 2, interrupted: bool = False) -> None:
    """Print one line on stderr and exit (stdout is dropped: it may be the broken pipe).

    ``interrupted``: the run was stopped part-way (temporary files are gone: the unwinding removed
    them); exit at once, without the interpreter's shutdown, whose finalizers could complain about
    a library stopped in the middle of loading (llvmlite prints tracebacks then).
    """
    try:
        sys.stdout = open(os.devnull, "w")  # noqa: SIM115 - replaced for good: nothing more goes to stdout
        print(f"tamkit: {message}", file=sys.stderr)
        sys.stderr.flush()
    except OSError:
        pass
    if interrupted:
        os._exit(code)
    sys.exit(code)


def main(exit_at_once: bool = False) -> None:
    """Entry point of the ``tamkit`` console script.

    ``exit_at_once``: end an interrupted run without the interpreter's shutdown (the console script
    asks for it; tests calling this in-process do not, or the test run would end with it).
    """
    for sig in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP):  # SIGINT too: click would print a blank line
        signal.signal(sig, _on_signal)
    if not os.environ.get("TAMKIT_DEBUG"):  # a user gets tamkit's one line, not libraries' warnings
        warnings.simplefilter("ignore")
    if len(sys.argv) <= 1:  # bare `tamkit`: the help, as a successful answer
        sys.argv.append("--help")
    try:
        rv = app.main(prog_name="tamkit", standalone_mode=False)
        sys.stdout.flush()
    except click.exceptions.Exit as e:
        sys.exit(e.exit_code)
    except click.ClickException as e:
        _fail(f"error: {describe(e.format_message())}")
    except TamkitError as e:
        _fail(f"error: {describe(str(e))}")
    except (KeyboardInterrupt, click.Abort):
        _fail("interrupted", 130, interrupted=exit_at_once)
    except Interrupted as e:
        _fail(
            "interrupted" if e.signum == signal.SIGINT else f"stopped by {signal.Signals(e.signum).name}",
            128 + e.signum,
            interrupted=exit_at_once,
        )
    except BrokenPipeError:
        _fail("error: standard output was closed before tamkit finished writing")
    except OSError as e:
        if e.filename is None and e.errno is not None:
            _fail(f"error: cannot write to standard output ({e.strerror})")
        raise
    sys.exit(rv if isinstance(rv, int) else 0)


if __name__ == "__main__":
    main()
