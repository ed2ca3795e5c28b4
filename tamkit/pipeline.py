"""The jobs behind the commands, as library calls: generate a TAM folder, measure a hatch set.

The command line only parses arguments, calls these and prints; anything a script wants to do
the same way, it can do through here.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from tamkit.analysis import RandomPlacement
from tamkit.builder import ProgressCallback, Tam, ToneUnreachableError, build_tam
from tamkit.config import TamConfig
from tamkit.errors import UserError
from tamkit.export import export_files, is_export_folder
from tamkit.folder import (
    atomic_folder,
    check_output_folder,
    hatch_set_of,
    is_tam_folder,
    read_tam_folder,
    write_tam_files,
)
from tamkit.hatchset import grey_levels, load_hatch_set
from tamkit.measure import measure_set
from tamkit.report import report_files


@dataclass
class GenerateResult:
    """What `generate_folder` made."""

    tam: Tam
    manifest: dict[str, Any]
    report: dict[str, Any]
    out: Path


def generate_folder(
    config: TamConfig,
    out: Path,
    force: bool = False,
    progress: ProgressCallback | None = None,
    export: list[str] | None = None,
) -> GenerateResult:
    """Build a TAM and write its folder (images, mips, strokes, manifest, report) atomically.

    Parameters
    ----------
    config : TamConfig
        Validated settings.
    out : Path
        Output folder. Refused if it is a file, or a non-empty folder that is not a tamkit set
        (unless ``force``); replaced only once the new set is complete.
    force : bool
        Replace a non-empty folder that is not a tamkit set.
    progress : callable, optional
        Passed to `tamkit.builder.build_tam`.
    export : list of str, optional
        Export formats (`tamkit.export.FORMATS`) to write into ``out/export/`` as well.

    Raises
    ------
    UserError
        Refused output folder, or a tone the ink cannot reach.
    """
    check_output_folder(out, force)
    baseline = RandomPlacement(config.size, config.tones)
    try:
        tam = build_tam(config, progress, on_full_size=baseline.add)
    except ToneUnreachableError as e:
        raise UserError(str(e)) from None
    hatch_set = hatch_set_of(tam)
    hatch_set.random_baseline = baseline.images()
    report = measure_set(hatch_set, source="tamkit generate")
    with atomic_folder(out) as tmp:
        manifest = write_tam_files(tmp, tam)
        for name, data in report_files(report, hatch_set, f"tamkit TAM — {Path(out).name}").items():
            (tmp / name).write_bytes(data)
        if export:
            source = {"tam": "..", "seed": config.seed, "ladder": list(config.ladder)}
            write_files(tmp / "export", export_files(tam.images, export, source))
    return GenerateResult(tam=tam, manifest=manifest, report=report, out=Path(out))


def measure_paths(
    paths: list[Path], pattern: str | None = None, json_file: Path | None = None, report_dir: Path | None = None
) -> dict[str, Any]:
    """Measure any hatch set and optionally write ``report.json`` and/or a report folder.

    Parameters
    ----------
    paths : list of Path
        A tamkit folder, a folder of images, or image files in tone order.
    pattern : str, optional
        ``'name{tone}_{level}.png'``-style grouping of tone × level files.
    json_file : Path, optional
        Where to write the report JSON.
    report_dir : Path, optional
        Folder for ``report.html``, ``report.json`` and ``contact_sheet.png`` (written atomically).

    Returns
    -------
    dict
        The report (see `tamkit.measure.measure_set`).
    """
    if json_file is not None and json_file.is_dir():
        raise UserError(f"{json_file}: is a folder (--json takes a file name)")
    if report_dir is not None and report_dir.exists() and not report_dir.is_dir():
        raise UserError(f"{report_dir}: exists and is not a folder")
    hatch_set = load_hatch_set(paths, pattern)
    report = measure_set(hatch_set, source="tamkit measure " + " ".join(p.name or str(p) for p in paths))
    files = report_files(report, hatch_set, "tamkit measure — " + ", ".join(p.name or str(p) for p in paths))
    if report_dir is not None:
        with atomic_folder(report_dir) as tmp:
            if report_dir.exists():  # keep what else is there: a report folder may be shared
                for item in report_dir.iterdir():
                    if item.name not in files:
                        raise UserError(f"{report_dir}: folder holds other files; choose an empty or new folder")
            for name, data in files.items():
                (tmp / name).write_bytes(data)
    if json_file is not None:
        tmp_json = json_file.with_name(f".{json_file.name}.tmp")
        try:
            json_file.parent.mkdir(parents=True, exist_ok=True)
            tmp_json.write_bytes(files["report.json"])
            tmp_json.replace(json_file)
        except OSError as e:
            tmp_json.unlink(missing_ok=True)
            raise UserError(f"{json_file}: cannot write ({e.strerror})") from None
    return report


def write_files(folder: Path, files: dict[str, bytes]) -> None:
    """Write ``{relative path: bytes}`` under a folder, creating sub-folders."""
    for rel, data in files.items():
        path = folder / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_bytes(data)


def export_tam(tam_dir: Path, out: Path, formats: list[str], force: bool = False) -> dict[str, Any]:
    """Export a tamkit folder for engines (see `tamkit.export`); returns the export manifest.

    Raises
    ------
    UserError
        Not a tamkit folder, an incomplete chain (missing level, wrong size, non-square,
        non-power-of-two), or an output path that is a file or a foreign non-empty folder.
    """
    check_output_folder(out, force, is_ours=is_export_folder, what="a tamkit export")
    if not tam_dir.is_dir():
        raise UserError(f"{tam_dir}: no such folder")
    if not is_tam_folder(tam_dir):
        raise UserError(f"{tam_dir}: not a tamkit folder (no tam.json of ours)")
    hatch_set = read_tam_folder(tam_dir)
    levels = grey_levels(hatch_set, len(hatch_set.tones), need_chain=True)
    source = {"tam": tam_dir.name, "seed": hatch_set.meta.get("seed"), "ladder": hatch_set.targets}
    files = export_files(levels, formats, source)
    with atomic_folder(out) as tmp:
        write_files(tmp, files)
    return json.loads(files["export.json"])
