"""Generator benchmark: wall time, peak memory and tone error of `tamkit generate`.

Runs the real command (a fresh process each time, as a user would) at 256, 512 and 1024 px with
the default settings, repeats each, and prints the median wall time, the median peak resident
memory of the process, and the tone error read back from the report it wrote.

    python benchmarks/bench_generate.py [--sizes 256,512,1024] [--repeat 5] [--markdown FILE]

Timings on a shared machine are noisy: compare medians from one run, not across runs.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from machine_info import machine  # benchmarks/ is on sys.path when run as a script


def run_once(size: int, out: Path) -> tuple[float, float]:
    """Wall seconds and peak RSS (MB) of one `tamkit generate` process."""
    cmd = [sys.executable, "-m", "tamkit", "generate", "--out", str(out), "--size", str(size), "--quiet"]
    start = time.perf_counter()
    proc = subprocess.Popen(cmd)
    _, status, usage = os.wait4(proc.pid, 0)
    wall = time.perf_counter() - start
    if os.waitstatus_to_exitcode(status) != 0:
        raise SystemExit(f"tamkit generate failed at size {size}")
    return wall, usage.ru_maxrss / 1024


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", default="256,512,1024")
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--markdown", type=Path, help="also write the table to this file")
    args = ap.parse_args()
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for size in (int(s) for s in args.sizes.split(",")):
            walls, mems = [], []
            out = Path(tmp) / f"tam{size}"
            for _ in range(args.repeat):
                w, m = run_once(size, out)
                walls.append(w)
                mems.append(m)
            rep = json.loads((out / "report.json").read_text())
            man = json.loads((out / "tam.json").read_text())
            s = rep["summary"]
            ratio = statistics.mean(t["uniformity"] / t["uniformity_random"] for t in rep["tones"])
            rows.append(
                (
                    size,
                    statistics.median(walls),
                    min(walls),
                    max(walls),
                    statistics.median(mems),
                    s["max_error_L"],
                    s["mean_error_L"],
                    man["strokes"]["count"],
                    ratio,
                )
            )
            print(
                f"{size:5d}px  median {rows[-1][1]:.2f} s  peak {rows[-1][4]:.0f} MB  "
                f"max |err| {s['max_error_L']:.3f} L*",
                file=sys.stderr,
            )
    lines = [
        f"Machine: {machine()}",
        "",
        f"Command: `python benchmarks/bench_generate.py --sizes {args.sizes} --repeat {args.repeat}` "
        "(each row: `tamkit generate --size N --quiet`, default 6 tones, every level down to 1x1, "
        "a fresh process per run, report included)",
        "",
        "| size | wall, median (min-max) | peak RSS, median | max \\|error\\| | mean \\|error\\| | strokes "
        "| uniformity vs random |",
        "|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for size, med, lo, hi, mem, emax, emean, strokes, ratio in rows:
        lines.append(
            f"| {size}² | {med:.2f} s ({lo:.2f}-{hi:.2f}) | {mem:.0f} MB | {emax:.3f} L* | {emean:.3f} L* "
            f"| {strokes} | {ratio:.2f} |"
        )
    text = "\n".join(lines) + "\n"
    print(text)
    if args.markdown:
        args.markdown.write_text(text)


if __name__ == "__main__":
    main()
