"""The jobs behind the commands, as library calls: generate a TAM folder, measure a hatch set,
export a set for engines. The command line only parses arguments, calls these and prints.

Every output goes through `tamkit.io.safety`: checked before any work, written atomically,
nothing of the user's replaced without ``force``.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

from tamkit.errors import InputError
from tamkit.export.exporter import EXPORT_FOLDER, export_files, write_export
from tamkit.generate.config import TamConfig
from tamkit.io import limits
from tamkit.io.files import describe
from tamkit.io.jsonfile import read_json
from tamkit.io.manifest import REPORT_FILES, TAM_SET
from tamkit.io.safety import FolderKind, check_output_file, check_output_folder, output_folder, write_file, write_files
from tamkit.measurement.baseline import RandomPlacement
from tamkit.measurement.report import Report, measure
from tamkit.measurement.report_page import report_files
from tamkit.tam import Tam, load_tam

if TYPE_CHECKING:
    from tamkit.generate.builder import ProgressCallback


@dataclass
class GenerateResult:
    """What `generate_folder` made."""

    tam: Tam
    report: Report
    out: Path


def is_tamkit_report(path: Path) -> bool:
    """Whether a file is a ``report.json`` tamkit wrote (so writing a new one over it needs no ``force``)."""
    try:
        data = read_json(path, limits.MAX_MANIFEST_BYTES, "report")
    except InputError:
        return False
    return (
        isinstance(data, dict)
        and isinstance(data.get("report_version"), int)
        and str(data.get("source", "")).startswith("tamkit")
    )


def _owned_report_files(path: Path) -> set[str] | None:
    return set(REPORT_FILES) if is_tamkit_report(Path(path) / "report.json") else None


#: Output folders of this kind hold a report (``measure --report``).
REPORT_FOLDER = FolderKind("a tamkit report folder", _owned_report_files)


def generate_folder(
    config: TamConfig,
    out: Path,
    force: bool = False,
    progress: ProgressCallback | None = None,
    export: list[str] | None = None,
    inputs: tuple[Path, ...] = (),
) -> GenerateResult:
    """Build a TAM and write its folder (images, mips, strokes, manifest, report) atomically.

    Parameters
    ----------
    config : TamConfig
        The settings.
    out : Path
        Output folder, checked before any work (see `tamkit.io.safety.output_folder`): an earlier
        tamkit set there is replaced — files the user added to it are kept — and any other
        non-empty folder is refused unless ``force``.
    force : bool
        Replace a non-empty folder that is not a tamkit set, or a user's file the new set would overwrite.
    progress : callable, optional
        Passed to `tamkit.generate.builder.build_tam`.
    export : list of str, optional
        Export formats (`tamkit.export.formats.FORMATS`) to write into ``out/export/`` as well.
    inputs : paths
        Files the run reads (a config file): the output may not replace them.

    Raises
    ------
    TamkitError
        Refused output folder, or a tone the ink cannot reach.
    """
    out = Path(out)
    with output_folder(out, TAM_SET, force, inputs) as tmp:
        from tamkit.generate.builder import build_tam  # numba's kernels: loaded only to build
        from tamkit.generate.paper import deposit_maps

        style = config.style
        paper = deposit_maps(config.size, config.seed, style.grain, style.grain_scale, 1)
        baseline = RandomPlacement(config.size, config.tones, deposit=paper[0] if paper else None)
        tam = build_tam(config, progress, on_full_size=baseline.add)
        report = measure(tam, source="tamkit generate", random_baseline=baseline.images())
        extra = report_files(report, tam, f"tamkit TAM — {describe(os.path.abspath(out)).rsplit('/', 1)[-1]}")
        if export:
            source = {"tam": "..", "seed": config.seed, "ladder": list(config.ladder)}
            extra.update({f"export/{k}": v for k, v in export_files(tam, export, source).items()})
        files = tam.files(extra_files=sorted(extra))
        files.update(extra)
        write_files(tmp, files)
    return GenerateResult(tam=tam, report=report, out=out)


def measure_paths(
    paths: list[Path],
    pattern: str | None = None,
    json_file: Path | None = None,
    report_dir: Path | None = None,
    force: bool = False,
) -> Report:
    """Measure any hatch set and optionally write ``report.json`` and/or a report folder.

    Parameters
    ----------
    paths : list of Path
        A tamkit folder, a folder of images, or image files in tone order.
    pattern : str, optional
        ``'name{tone}_{level}.png'``-style grouping of tone × level files.
    json_file : Path, optional
        Where to write the report JSON. An existing file is replaced only if it is a tamkit
        report, or with ``force``; never one of the files measured.
    report_dir : Path, optional
        Folder for ``report.html``, ``report.json`` and ``contact_sheet.png`` (written atomically;
        other files in it are kept).
    force : bool
        Replace files and folders tamkit did not write.
    """
    if report_dir is not None:  # refuse a bad output before the work
        check_output_folder(report_dir, REPORT_FOLDER, force, paths)
    tam = load_tam(paths, pattern)
    names = [describe(p.name or str(p)) for p in paths]
    report = measure(tam, source="tamkit measure " + " ".join(names))
    files = report_files(report, tam, "tamkit measure — " + ", ".join(names))
    if report_dir is not None:
        with output_folder(report_dir, REPORT_FOLDER, force, paths) as tmp:
            write_files(tmp, files)
    if json_file is not None:
        write_file(json_file, files["report.json"], force, is_tamkit_report, inputs=tam.read_from)
    return report


#: What an export's manifest says of levels tamkit made from level 0.
LEVELS_MADE = "made by tamkit from level 0: area averages in linear light (tone kept; strokes are not re-drawn)"


@dataclass
class ExportResult:
    """What `export_folder` wrote."""

    manifest: dict
    levels_made: bool


def export_folder(
    paths: Path | list[Path], out: Path, formats: list[str], force: bool = False, pattern: str | None = None
) -> ExportResult:
    """Export any hatch set for engines (see `tamkit.export`).

    A set with levels of its own (a tamkit set) is exported level for level, and must have every
    level down to 1×1. A set of full-size images only (e.g. six textures made elsewhere) gets its
    levels made from them by area averages in linear light (`Tam.with_levels_made`), so it holds
    its tone at a distance; the manifest says so.

    Raises
    ------
    TamkitError
        An unreadable set, full-size levels that are not square powers of two of one size, an
        output that is a file, a foreign non-empty folder, or the input itself.
    """
    paths = [Path(paths)] if isinstance(paths, str | os.PathLike) else [Path(p) for p in paths]
    check_output_folder(out, EXPORT_FOLDER, force, paths)  # refuse a bad output before reading
    tam = load_tam(paths, pattern)
    made = all(len(t.levels) == 1 for t in tam.tones) and tam.size > 1  # no levels of its own: make them
    if made:
        tam = tam.with_levels_made()
    else:
        tam.check_textures(mip_chain=True)  # levels of its own: they must be whole
    source = {
        "tam": ", ".join(describe(p.name or str(p)) for p in paths),
        "seed": tam.seed,
        "ladder": tam.targets,
        "levels": LEVELS_MADE if made else "the set's own",
    }
    return ExportResult(write_export(tam, out, formats, source, force, tuple(paths)), made)


@dataclass
class FitReport:
    """What `fit_files` made: the fit, and per sample the estimates of the sample and of the tone
    generated like it, and the style distance of the default style and of the fitted one."""

    fit: Any
    rows: list[dict[str, Any]]
    settings: Path
    picture: Path


FIT_HEADER = "tamkit fit"


def _is_fit_file(path: Path) -> bool:
    try:
        return path.read_text(encoding="utf-8", errors="replace").startswith(f"# {FIT_HEADER}")
    except OSError:
        return False


def _is_fit_picture(path: Path) -> bool:
    from tamkit.io.images import png_text

    try:
        return png_text(Path(path).read_bytes()[: 1 << 16]).get("Software", "").startswith(FIT_HEADER)
    except OSError:
        return False


def fit_files(paths: list[Path], out: Path, force: bool = False) -> FitReport:
    """`tamkit fit`: estimate a style from sample images and write it as a settings file, with a
    picture beside it (each sample next to a tone generated like it at the same L* and size).

    Raises
    ------
    TamkitError
        An unreadable, tiny, blank or solid sample, one without strokes, or an output that must
        not be written; nothing is written then.
    """
    import numpy as np

    from tamkit.colour import linear_to_code
    from tamkit.io.images import encode_png
    from tamkit.io.settings_file import to_toml
    from tamkit.measurement.fit import MAX_ANALYSIS, default_tones, fit_samples, judged_tones
    from tamkit.measurement.samples import read_sample
    from tamkit.measurement.style import style_distance, style_stats

    out = Path(out)
    picture = out.with_suffix(".png")
    check_output_file(out, force, _is_fit_file, paths)
    check_output_file(picture, force, _is_fit_picture, paths)
    samples = [read_sample(p) for p in paths]
    fit = fit_samples(samples)
    rows, pictures = [], []
    # the calibration's kept round: its tones, and their estimates (measured as the samples were);
    # a fit made at a reduction (`fit.scale`) is shown at the samples' own size, up to
    # `MAX_ANALYSIS` (a photograph's, at the size it was fitted at)
    shown, generated = fit.samples, fit.generated
    if fit.scale > 1 and min(min(s.luminance.shape) for s in samples) <= MAX_ANALYSIS:
        shown, generated = samples, judged_tones(fit, samples)
    tones = zip(shown, fit.estimates, generated, fit.results, default_tones(shown), strict=True)
    for sample, est, (fitted, crop), result, (default, _) in tones:
        target = style_stats(crop)
        rows.append(
            {
                "sample": sample.name,
                "L": sample.L,
                "estimates": est,
                "result": result,
                "default": style_distance(target, style_stats(default)),
                "fitted": style_distance(target, style_stats(fitted)),
            }
        )
        gap = np.full((crop.shape[0], 8), 255, np.uint8)
        pictures.append(
            np.hstack([linear_to_code(crop).astype(np.uint8), gap, linear_to_code(fitted).astype(np.uint8)])
        )
    width = max(p.shape[1] for p in pictures)
    sheet = np.vstack([np.pad(p, ((0, 8), (0, width - p.shape[1])), constant_values=255) for p in pictures])
    text = to_toml(
        fit.settings(),
        header=f"{FIT_HEADER}: a style estimated from {', '.join(describe(p) for p in paths)}\n"
        f"use: tamkit generate --config {out.name} --out DIR  (--ladder and --tones may be given too)",
    )
    write_file(out, text.encode("utf-8"), force, _is_fit_file, paths)
    write_file(picture, encode_png(sheet, {"Software": FIT_HEADER}), force, _is_fit_picture, paths)
    return FitReport(fit, rows, out, picture)
