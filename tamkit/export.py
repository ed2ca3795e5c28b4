"""Engine-ready exports of a TAM: DDS, KTX2, packed RGB, PNG, with every authored level intact.

``export_folder(levels, out, formats)`` writes one sub-folder per format and ``export.json``, a
manifest with the tone order, the levels, the colour space (the textures are *data* for the seed's
gamma-space pipeline: sample them without sRGB decoding) and per-engine notes. Engine templates —
``unity``, ``godot``, ``threejs`` — are formats too, so an export holds only what was asked for.
"""

from __future__ import annotations

import json
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np

from tamkit import __version__
from tamkit.dds import encode_dds
from tamkit.errors import UserError
from tamkit.export_formats import FORMATS
from tamkit.images import encode_png
from tamkit.ktx2 import encode_ktx2

MANIFEST = "export.json"

_NEEDS = {"threejs": ("ktx2",)}  # formats another one needs: the page loads the KTX2 files

ENGINE_NOTES = {
    "unity": "Import the .dds files (dds/): Unity's DDS importer keeps the file's own mip chain. Leave sRGB off "
    "(the seed's shader blends code values in gamma space). Assign _Hatch0.._Hatch5 in tone order.",
    "godot": "Godot 4 loads .dds mips as they are; the chain goes down to 1x1 as it requires. dds-array/ loads as "
    "a Texture2DArray. In the import dock, keep mipmaps as in the file and turn sRGB detection off.",
    "unreal": "Import the .dds files with 'Mip Gen Settings: Leave Existing Mips' and sRGB unchecked.",
    "threejs": "KTX2Loader keeps the file's levels for R8/RGBA8 but sets Nearest filters: set minFilter to "
    "LinearMipmapLinearFilter and magFilter to LinearFilter, and colorSpace to NoColorSpace. "
    "DDSLoader reads only the 32-bit BGRA files (dds-bgra8/).",
}


def parse_formats(text: str, option: str = "--format") -> list[str]:
    """Parse ``--format a,b,...`` (order kept, duplicates dropped); unknown names are refused.

    Formats another needs are added (``threejs`` loads the ``ktx2`` files).
    """
    names = [t.strip() for t in text.split(",") if t.strip()]
    if not names:
        raise UserError(f"{option}: name at least one format")
    for n in names:
        if n not in FORMATS:
            raise UserError(f"{option}: unknown format {n!r} (known: {', '.join(FORMATS)})")
    out = list(dict.fromkeys(names))
    for n in list(out):
        for dep in _NEEDS.get(n, ()):
            if dep not in out:
                out.append(dep)
    return out


def pack_rgb(levels: list[list[np.ndarray]]) -> list[list[np.ndarray]]:
    """Tones in threes into the R, G, B of packed textures, per level; missing tones are zero."""
    n = len(levels)
    out = []
    for first in range(0, n, 3):
        chain = []
        for j in range(len(levels[0])):
            planes = [levels[k][j] if k < n else np.zeros_like(levels[0][j]) for k in range(first, first + 3)]
            chain.append(np.stack(planes, axis=-1))
        out.append(chain)
    return out


def _template(name: str) -> str:
    return resources.files("tamkit").joinpath("templates", name).read_text(encoding="utf-8")


def export_files(levels: list[list[np.ndarray]], formats: list[str], source: dict[str, Any]) -> dict[str, bytes]:
    """Every file of an export, by relative path, for the given formats (plus the manifest)."""
    tones = len(levels)
    size = levels[0][0].shape[0]
    files: dict[str, bytes] = {}
    listed: dict[str, list[str]] = {}

    def put(fmt: str, path: str, data: bytes) -> None:
        files[path] = data
        listed.setdefault(fmt, []).append(path)

    for fmt in formats:
        if fmt in ("dds", "dds-l8", "dds-bgra8"):
            pixel = {"dds": "r8", "dds-l8": "l8", "dds-bgra8": "bgra8"}[fmt]
            for k in range(tones):
                put(fmt, f"{fmt}/hatch_{k}.dds", encode_dds([levels[k]], pixel))
        elif fmt == "dds-array":
            put(fmt, "dds-array/hatch_array.dds", encode_dds(levels, "r8", array=True))
        elif fmt in ("ktx2", "ktx2-rgba8"):
            pixel = "r8" if fmt == "ktx2" else "rgba8"
            for k in range(tones):
                put(fmt, f"{fmt}/hatch_{k}.ktx2", encode_ktx2([levels[k]], pixel))
        elif fmt == "packed":
            for p, chain in enumerate(pack_rgb(levels)):
                name = "abcdef"[p]
                for j, img in enumerate(chain):
                    put(fmt, f"packed/hatch_packed_{name}_mip{j}.png", encode_png(img))
                put(fmt, f"packed/hatch_packed_{name}.dds", encode_dds([chain], "rgba8"))
                put(fmt, f"packed/hatch_packed_{name}.ktx2", encode_ktx2([chain], "rgba8"))
        elif fmt == "png":
            for k in range(tones):
                for j, img in enumerate(levels[k]):
                    put(fmt, f"png/hatch_{k}_mip{j}.png", encode_png(img))
        elif fmt == "unity":
            put(fmt, "unity/TamkitHatching.shader", _template("unity/TamkitHatching.shader").encode())
        elif fmt == "godot":
            for name in ("tamkit_hatching.gdshader", "tamkit_hatching_array.gdshader"):
                put(fmt, f"godot/{name}", _template(f"godot/{name}").encode())
        elif fmt == "threejs":
            for name in ("index.html", "hatching.js"):
                put(fmt, f"threejs/{name}", _template(f"threejs/{name}").encode())
    manifest = {
        "format": "tamkit-export",
        "format_version": 1,
        "generator": f"tamkit {__version__}",
        "source": source,
        "tones": tones,
        "tone_order": "hatch_0 is the lightest (the seed shader's _Hatch0)",
        "size": [size, size],
        "levels": [[size >> j, size >> j] for j in range(len(levels[0]))],
        "colour_space": "data, not colour: 8-bit sRGB-encoded grey that the seed's gamma-space shader blends as it "
        "is; sample WITHOUT sRGB decoding (UNORM formats, sRGB off in the engine)",
        "orientation": "rows top first (DDS convention; KTX2 files say KTXorientation=rd)",
        "formats": {f: FORMATS[f] for f in formats},
        "files": listed,
        "engines": ENGINE_NOTES,
    }
    files[MANIFEST] = (json.dumps(manifest, indent=2) + "\n").encode()
    return files


def is_export_folder(path: Path) -> bool:
    """Whether a folder holds a tamkit export (an ``export.json`` of ours)."""
    try:
        return json.loads((Path(path) / MANIFEST).read_text(encoding="utf-8")).get("format") == "tamkit-export"
    except (OSError, ValueError, AttributeError):
        return False
