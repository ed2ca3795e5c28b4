"""The calibration report a person reads: ``report.html`` (self-contained) and ``contact_sheet.png``.

Charts are inline SVG and the contact sheet is embedded as a data URI, so the page needs nothing
but itself — it opens offline, from a mail attachment, anywhere.
"""

from __future__ import annotations

import base64
import html
import json
from typing import Any

import cv2
import numpy as np

from tamkit import __version__
from tamkit.hatchset import HatchSet
from tamkit.images import encode_png
from tamkit.tone import code_of_image

CELL = 128
_MARGIN_TOP = 22
_MARGIN_LEFT = 96


def contact_sheet(hatch_set: HatchSet) -> np.ndarray:
    """All tones × levels on one 8-bit grey sheet: tones across, levels down.

    Levels at least ``CELL`` pixels wide show their top-left ``CELL``² crop at native resolution (so
    stroke widths compare truthfully across levels); smaller ones are enlarged with nearest-neighbour
    sampling to fill the cell.
    """
    tones = len(hatch_set.tones)
    levels = max(len(t) for t in hatch_set.tones)
    h = _MARGIN_TOP + levels * (CELL + 4)
    w = _MARGIN_LEFT + tones * (CELL + 4)
    sheet = np.full((h, w), 190, np.uint8)
    font = cv2.FONT_HERSHEY_SIMPLEX
    for k in range(tones):
        cv2.putText(sheet, f"tone {k}", (_MARGIN_LEFT + k * (CELL + 4) + 36, 15), font, 0.4, 0, 1, cv2.LINE_AA)
    for j in range(levels):
        y0 = _MARGIN_TOP + j * (CELL + 4)
        size = next((t[j].size for t in hatch_set.tones if j < len(t)), (0, 0))
        cv2.putText(sheet, f"level {j}", (6, y0 + 56), font, 0.4, 0, 1, cv2.LINE_AA)
        cv2.putText(sheet, f"{size[0]}x{size[1]}", (6, y0 + 74), font, 0.4, 80, 1, cv2.LINE_AA)
        for k, t in enumerate(hatch_set.tones):
            if j >= len(t):
                continue
            img = np.clip(np.round(code_of_image(t[j].image) * 255), 0, 255).astype(np.uint8)
            ih, iw = img.shape
            if iw >= CELL and ih >= CELL:
                cell = img[:CELL, :CELL]
            else:
                f = max(1, CELL // max(iw, ih))
                cell = np.repeat(np.repeat(img, f, axis=0), f, axis=1)[:CELL, :CELL]
            x0 = _MARGIN_LEFT + k * (CELL + 4)
            sheet[y0 : y0 + cell.shape[0], x0 : x0 + cell.shape[1]] = cell
    return sheet


def _level_colour(j: int, n: int) -> str:
    """A perceptually ordered colour per level (dark blue → yellow, like viridis)."""
    stops = np.array([[68, 1, 84], [59, 82, 139], [33, 145, 140], [94, 201, 98], [253, 231, 37]], float)
    f = j / max(n - 1, 1) * (len(stops) - 1)
    i = min(int(f), len(stops) - 2)
    c = stops[i] + (stops[i + 1] - stops[i]) * (f - i)
    return "#{:02x}{:02x}{:02x}".format(*tuple(int(round(v)) for v in c))


def _ladder_svg(report: dict[str, Any]) -> str:
    tones = report["tones"]
    n_lv = max(len(t["levels"]) for t in tones)
    W, H, L, R, T, B = 560, 300, 48, 110, 14, 36
    pw, ph = W - L - R, H - T - B

    def x(k: float) -> float:
        return L + pw * (k + 0.5) / len(tones)

    def y(v: float) -> float:
        return T + ph * (1 - v / 100)

    out = [f'<svg viewBox="0 0 {W} {H}" width="{W}" height="{H}" role="img" aria-label="tone ladder">']
    for v in range(0, 101, 20):
        out.append(f'<line x1="{L}" x2="{L + pw}" y1="{y(v):.1f}" y2="{y(v):.1f}" stroke="#ddd"/>')
        out.append(f'<text x="{L - 6}" y="{y(v) + 4:.1f}" text-anchor="end" font-size="11">{v}</text>')
    for k in range(len(tones)):
        out.append(f'<text x="{x(k):.1f}" y="{H - 18}" text-anchor="middle" font-size="11">{k}</text>')
    out.append(f'<text x="{L + pw / 2}" y="{H - 3}" text-anchor="middle" font-size="12">tone</text>')
    out.append(
        f'<text x="12" y="{T + ph / 2}" font-size="12" transform="rotate(-90 12 {T + ph / 2})" '
        'text-anchor="middle">L* of mean linear Y</text>'
    )
    if "target_L" in tones[0]:
        pts = " ".join(f"{x(k):.1f},{y(t['target_L']):.1f}" for k, t in enumerate(tones))
        out.append(f'<polyline points="{pts}" fill="none" stroke="#c00" stroke-width="1.5"/>')
        for k, t in enumerate(tones):
            out.append(f'<circle cx="{x(k):.1f}" cy="{y(t["target_L"]):.1f}" r="6" fill="none" stroke="#c00"/>')
    for k, t in enumerate(tones):
        for e in t["levels"]:
            j = e["level"]
            dx = (j - (n_lv - 1) / 2) * min(0.5 / n_lv, 0.05)
            out.append(
                f'<circle cx="{x(k + dx):.1f}" cy="{y(e["L"]):.1f}" r="2.4" fill="{_level_colour(j, n_lv)}">'
                f"<title>tone {k} level {j} ({e['size'][0]}px): L* {e['L']:.2f}</title></circle>"
            )
    lx = L + pw + 14
    if "target_L" in tones[0]:
        out.append(f'<circle cx="{lx}" cy="{T + 6}" r="5" fill="none" stroke="#c00"/>')
        out.append(f'<text x="{lx + 10}" y="{T + 10}" font-size="11">target</text>')
    for j in range(n_lv):
        yy = T + 24 + j * 14
        out.append(f'<circle cx="{lx}" cy="{yy}" r="3" fill="{_level_colour(j, n_lv)}"/>')
        out.append(f'<text x="{lx + 10}" y="{yy + 4}" font-size="11">level {j}</text>')
    out.append("</svg>")
    return "\n".join(out)


def _heatmap_svg(report: dict[str, Any], key: str, scale: float) -> str:
    tones = report["tones"]
    n_lv = max(len(t["levels"]) for t in tones)
    cw, ch, L, T = 52, 26, 64, 22
    W, H = L + n_lv * cw + 4, T + len(tones) * ch + 4
    out = [f'<svg viewBox="0 0 {W} {H}" width="{W}" height="{H}" role="img" aria-label="{key} heat map">']
    for j in range(n_lv):
        out.append(f'<text x="{L + j * cw + cw / 2}" y="14" text-anchor="middle" font-size="11">L{j}</text>')
    for k, t in enumerate(tones):
        yy = T + k * ch
        out.append(f'<text x="{L - 6}" y="{yy + 17}" text-anchor="end" font-size="11">tone {k}</text>')
        for e in t["levels"]:
            v = e.get(key)
            if v is None:
                continue
            f = max(-1.0, min(1.0, v / scale))
            # blue = darker than intended, red = lighter; white = exact
            r, g, b = (
                (255, int(255 * (1 - f)), int(255 * (1 - f)))
                if f > 0
                else (int(255 * (1 + f)), int(255 * (1 + f)), 255)
            )
            xx = L + e["level"] * cw
            out.append(
                f'<rect x="{xx}" y="{yy}" width="{cw - 2}" height="{ch - 2}" fill="rgb({r},{g},{b})">'
                f"<title>tone {k} level {e['level']}: {v:+.3f}</title></rect>"
            )
            out.append(f'<text x="{xx + cw / 2 - 1}" y="{yy + 17}" text-anchor="middle" font-size="10">{v:+.2f}</text>')
    out.append("</svg>")
    return "\n".join(out)


def _table(head: list[str], rows: list[list[Any]]) -> str:
    h = "".join(f"<th>{html.escape(str(c))}</th>" for c in head)
    body = "".join("<tr>" + "".join(f"<td>{html.escape(str(c))}</td>" for c in r) + "</tr>" for r in rows)
    return f"<table><thead><tr>{h}</tr></thead><tbody>{body}</tbody></table>"


def _fmt(v: Any, spec: str = ".3f") -> str:
    return "—" if v is None else format(v, spec)


def report_html(report: dict[str, Any], sheet_png: bytes, title: str) -> str:
    """The self-contained HTML page of a report (see `tamkit.measure.measure_set`)."""
    s = report["summary"]
    lim = report["limits"]
    tones = report["tones"]
    has_targets = "target_L" in tones[0]
    ok = not report["flags"]
    verdict = (
        f"All {s['tones']} tones × {s['levels']} levels pass."
        if ok
        else f"{s['flags']} problem{'s' if s['flags'] != 1 else ''} found (listed below)."
    )
    parts = [
        "<!doctype html><html lang='en'><head><meta charset='utf-8'>",
        f"<title>{html.escape(title)}</title>",
        "<style>body{font:14px/1.45 system-ui,sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;color:#222}"
        "h1{font-size:1.5em}h2{font-size:1.15em;margin-top:1.8em;border-bottom:1px solid #ddd}"
        "table{border-collapse:collapse;margin:.5em 0}td,th{border:1px solid #ccc;padding:2px 8px;text-align:right}"
        "th{background:#f4f4f4}.ok{color:#070;font-weight:600}.bad{color:#b00;font-weight:600}"
        "img{image-rendering:pixelated;max-width:100%}.cards{display:flex;gap:1em;flex-wrap:wrap}"
        ".card{border:1px solid #ddd;border-radius:6px;padding:.5em 1em}.card b{font-size:1.3em;display:block}</style>",
        "</head><body>",
        f"<h1>{html.escape(title)}</h1>",
        f"<p>{html.escape(report['source'])} · tamkit {__version__} · tone = CIE 1976 L* of the mean linear "
        "luminance (sRGB decoded)</p>",
        f"<p class='{'ok' if ok else 'bad'}'>{html.escape(verdict)}</p>",
        "<div class='cards'>",
    ]
    cards = []
    if s["max_error_L"] is not None:
        cards.append(("max |error|", f"{s['max_error_L']:.3f} L*", f"limit {lim['tone_error_L']}"))
        cards.append(("mean |error|", f"{s['mean_error_L']:.3f} L*", "all tones and levels"))
    cards.append(("max drift across levels", f"{s['max_drift_L']:.3f} L*", f"limit {lim['drift_L']}"))
    cards.append(("max nesting violations", f"{100 * s['max_nesting_violations']:.3f} %", "pixels"))
    cards.append(("max seam ratio", _fmt(s["max_seam"], ".3f"), "1.0 = seamless"))
    for name, value, note in cards:
        parts.append(f"<div class='card'>{html.escape(name)}<b>{html.escape(value)}</b>{html.escape(note)}</div>")
    parts.append("</div>")
    parts.append("<h2>Tone ladder</h2>")
    parts.append(
        "<p>Target (red rings) and the measured tone of every level of every tone (dots, coloured by level).</p>"
    )
    parts.append(_ladder_svg(report))
    if has_targets:
        parts.append("<h2>Error per tone and level (measured − target, L*)</h2>")
        parts.append("<p>Red: lighter than the target; blue: darker. Full colour at ±1 L*.</p>")
        parts.append(_heatmap_svg(report, "error_L", 1.0))
    parts.append("<h2>Drift from full size (L* of level − L* of level 0)</h2>")
    parts.append(f"<p>Flagged beyond ±{lim['drift_L']} L*; full colour at ±4 L*.</p>")
    parts.append(_heatmap_svg(report, "drift_L", 4.0))
    parts.append("<h2>Evenness</h2>")
    parts.append(
        "<p>Coefficient of variation of the local mean luminance after a Gaussian blur of 1/16 of the "
        "width (lower is more even)"
        + (", next to the same strokes placed at random." if "uniformity_random" in tones[0] else ".")
        + "</p>"
    )
    head = ["tone", "uniformity"] + (["random placement", "ratio"] if "uniformity_random" in tones[0] else [])
    rows = []
    for t in tones:
        r = [t["tone"], f"{t['uniformity']:.4f}"]
        if "uniformity_random" in t:
            r += [f"{t['uniformity_random']:.4f}", f"{t['uniformity'] / max(t['uniformity_random'], 1e-12):.2f}"]
        rows.append(r)
    parts.append(_table(head, rows))
    parts.append("<h2>Nesting and seams</h2>")
    parts.append(
        "<p>Nesting: fraction of pixels where the darker tone is lighter than the lighter one (0 for a "
        "nested set). Seam: mean step across the wrap-around edges over the mean interior step "
        "(1.0 for a seamless tile).</p>"
    )
    rows = []
    for p in report["pairs"]:
        if p["level"] == 0:
            worst = max(q["nesting_violations"] for q in report["pairs"] if q["tones"] == p["tones"])
            rows.append(
                [
                    f"{p['tones'][0]} → {p['tones'][1]}",
                    "yes" if p["darker"] else "NO",
                    f"{100 * p['nesting_violations']:.3f} %",
                    f"{100 * worst:.3f} %",
                ]
            )
    parts.append(_table(["tones", "darker", "violations, level 0", "worst level"], rows))
    parts.append(
        _table(
            ["tone", "seam, level 0", "worst seam, any level"],
            [
                [
                    t["tone"],
                    _fmt(t["levels"][0]["seam"]),
                    _fmt(max((e["seam"] for e in t["levels"] if e["seam"] is not None), default=None)),
                ]
                for t in tones
            ],
        )
    )
    parts.append("<h2>Problems</h2>")
    if report["flags"]:
        parts.append(
            _table(
                ["tone", "level", "size", "kind", "detail"],
                [
                    [f["tone"], f["level"], "x".join(map(str, f["size"])), f["kind"], f["detail"]]
                    for f in report["flags"]
                ],
            )
        )
    else:
        parts.append("<p class='ok'>None.</p>")
    parts.append("<h2>Contact sheet</h2>")
    parts.append(
        "<p>Tones across, levels down. Levels of 128 px and more: top-left 128² crop at native "
        "resolution; smaller levels enlarged with nearest-neighbour sampling.</p>"
    )
    parts.append(f"<img alt='contact sheet' src='data:image/png;base64,{base64.b64encode(sheet_png).decode()}'>")
    parts.append("<h2>Every image</h2><details><summary>table</summary>")
    head = (
        ["tone", "level", "file", "size", "mean code", "mean Y", "L*"]
        + (["error"] if has_targets else [])
        + ["drift", "seam"]
    )
    rows = []
    for t in tones:
        for e in t["levels"]:
            r = [
                t["tone"],
                e["level"],
                e["file"],
                "x".join(map(str, e["size"])),
                f"{e['mean_code']:.4f}",
                f"{e['mean_Y']:.4f}",
                f"{e['L']:.2f}",
            ]
            if has_targets:
                r.append(f"{e['error_L']:+.3f}")
            r += [f"{e['drift_L']:+.2f}", _fmt(e["seam"])]
            rows.append(r)
    parts.append(_table(head, rows) + "</details>")
    parts.append("</body></html>\n")
    return "\n".join(parts)


def report_files(report: dict[str, Any], hatch_set: HatchSet, title: str) -> dict[str, bytes]:
    """The report's files by name: ``report.json``, ``report.html`` and ``contact_sheet.png``."""
    sheet = encode_png(contact_sheet(hatch_set))
    return {
        "report.json": (json.dumps(report, indent=2) + "\n").encode(),
        "report.html": report_html(report, sheet, title).encode(),
        "contact_sheet.png": sheet,
    }
