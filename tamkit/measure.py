"""Measure a hatch set: tone per image, ladder errors, drift across levels, nesting, seams, evenness.

The result is the report dictionary that ``report.json`` holds, the same for ``tamkit generate``
and ``tamkit measure``; every problem found is listed under ``flags``.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from tamkit.analysis import nesting_violations, random_placement, seam_ratio, uniformity
from tamkit.hatchset import HatchSet
from tamkit.tone import code_of_image, luminance_of_image, measure_tone

REPORT_VERSION = 1
#: A tone more than this many L* from its target is flagged ``tone_error`` (the generator's goal is 0.5).
TONE_TOLERANCE_L = 0.5
#: A level whose tone departs from its tone's full-size level by more than this is flagged ``tone_drift``.
DRIFT_LIMIT_L = 2.0
#: A pair of tones with more than this fraction of pixels breaking nesting is flagged ``not_nested``.
NESTING_LIMIT = 0.005
#: A pixel breaks nesting when the darker tone's code exceeds the lighter's by more than this many
#: 8-bit codes: JPEG noise in a nested set stays within it (the reference set: 12–18 % of pixels
#: above by 1–7 codes, none by 8).
NESTING_TOLERANCE = 8.0
#: A seam ratio above this is flagged ``seam`` (about 1 is seamless; see `tamkit.analysis.seam_ratio`).
SEAM_LIMIT = 3.0
#: Images smaller than this are too small for a meaningful seam figure.
SEAM_MIN_SIZE = 64


def _r(v: float, digits: int = 4) -> float:
    return round(float(v), digits)


def measure_set(hatch_set: HatchSet, source: str) -> dict[str, Any]:
    """Measure every image of a set and collect the problems found.

    Parameters
    ----------
    hatch_set : HatchSet
        The images (and, for tamkit sets, targets and strokes).
    source : str
        What produced the report (e.g. ``"tamkit generate"``), recorded in it.

    Returns
    -------
    dict
        The report: ``tones`` (per level ``file``, ``size``, ``mean_code``, ``mean_Y``, ``L``,
        ``drift_L``, ``error_L`` when there are targets, ``seam``; per tone ``uniformity``),
        ``pairs`` (per consecutive tones and level: ``darker``, ``nesting_violations``),
        ``summary`` and ``flags`` (each with ``tone``, ``level``, ``size``, ``kind``, ``detail``).
    """
    targets = hatch_set.targets
    flags: list[dict[str, Any]] = []
    tones_out = []
    random_images = hatch_set.random_baseline
    if random_images is None and hatch_set.strokes is not None and len(hatch_set.strokes):
        w = hatch_set.tones[0][0].image.shape[1]
        random_images = random_placement(hatch_set.strokes, w, len(hatch_set.tones))

    def flag(tone: int, level: int, size: list[int], kind: str, detail: str) -> None:
        flags.append({"tone": tone, "level": level, "size": size, "kind": kind, "detail": detail})

    for k, levels in enumerate(hatch_set.tones):
        entries = []
        base_L = None
        for j, li in enumerate(levels):
            t = measure_tone(li.image)
            size = list(li.size)
            base_L = t.L if base_L is None else base_L
            e: dict[str, Any] = {
                "level": j,
                "file": li.file,
                "size": size,
                "mean_code": _r(t.mean_code, 6),
                "mean_Y": _r(t.mean_Y, 6),
                "L": _r(t.L),
                "drift_L": _r(t.L - base_L),
            }
            if targets is not None:
                e["error_L"] = _r(t.L - targets[k])
                if abs(t.L - targets[k]) > TONE_TOLERANCE_L:
                    flag(k, j, size, "tone_error", f"L* {t.L:.2f}, target {targets[k]:g}")
            if min(size) >= SEAM_MIN_SIZE:
                e["seam"] = _r(seam_ratio(code_of_image(li.image)), 3)
                if e["seam"] > SEAM_LIMIT:
                    flag(k, j, size, "seam", f"edge steps {e['seam']:.2f}x the interior's")
            else:
                e["seam"] = None
            if abs(t.L - base_L) > DRIFT_LIMIT_L:
                flag(k, j, size, "tone_drift", f"L* {t.L:.2f} vs {base_L:.2f} at full size")
            entries.append(e)
        tone: dict[str, Any] = {"tone": k, "levels": entries}
        if targets is not None:
            tone["target_L"] = targets[k]
        tone["uniformity"] = _r(uniformity(luminance_of_image(levels[0].image)))
        if random_images is not None:
            tone["uniformity_random"] = _r(uniformity(random_images[k]))
        tones_out.append(tone)

    pairs = []
    for k in range(len(hatch_set.tones) - 1):
        a_levels, b_levels = hatch_set.tones[k], hatch_set.tones[k + 1]
        for j in range(min(len(a_levels), len(b_levels))):
            a, b = a_levels[j], b_levels[j]
            if a.image.shape[:2] != b.image.shape[:2]:
                continue
            la, lb = tones_out[k]["levels"][j]["L"], tones_out[k + 1]["levels"][j]["L"]
            frac = nesting_violations(255 * code_of_image(a.image), 255 * code_of_image(b.image), NESTING_TOLERANCE)
            pair = {
                "tones": [k, k + 1],
                "level": j,
                "size": list(a.size),
                "darker": bool(lb < la),
                "nesting_violations": _r(frac, 6),
            }
            pairs.append(pair)
            if not pair["darker"]:
                flag(k + 1, j, list(a.size), "not_darker", f"L* {lb:.2f} is not darker than tone {k}'s {la:.2f}")
            if frac > NESTING_LIMIT:
                flag(k + 1, j, list(a.size), "not_nested", f"{100 * frac:.1f} % of pixels lighter than tone {k}")

    all_levels = [e for t in tones_out for e in t["levels"]]
    errors = [abs(e["error_L"]) for e in all_levels if "error_L" in e]
    seams = [e["seam"] for e in all_levels if e["seam"] is not None]
    summary = {
        "tones": len(tones_out),
        "levels": max(len(t["levels"]) for t in tones_out),
        "max_error_L": _r(max(errors)) if errors else None,
        "mean_error_L": _r(float(np.mean(errors))) if errors else None,
        "max_drift_L": _r(max(abs(e["drift_L"]) for e in all_levels)),
        "max_nesting_violations": _r(max((p["nesting_violations"] for p in pairs), default=0.0), 6),
        "max_seam": _r(max(seams), 3) if seams else None,
        "flags": len(flags),
    }
    return {
        "report_version": REPORT_VERSION,
        "source": source,
        "limits": {
            "nesting_tolerance_codes": NESTING_TOLERANCE,
            "tone_error_L": TONE_TOLERANCE_L,
            "drift_L": DRIFT_LIMIT_L,
            "nesting_violations": NESTING_LIMIT,
            "seam": SEAM_LIMIT,
        },
        "summary": summary,
        "tones": tones_out,
        "pairs": pairs,
        "flags": flags,
    }
