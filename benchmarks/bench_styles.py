"""Generating with each built-in style against the default (pencil): wall time of the real command.

    python benchmarks/bench_styles.py [--size 512] [--repeat 3]

Each run is `tamkit generate --size N --style NAME --quiet` in a fresh process (report included);
the styles are run in turn, round after round, so a noisy phase of the machine hits them alike.
Prints a Markdown table: median wall time, and its ratio to pencil's median of the same rounds.
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from machine_info import machine  # benchmarks/ is on sys.path when run as a script

from tamkit.generate.styles import STYLES


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--size", type=int, default=512)
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    exe = str(Path(sys.executable).with_name("tamkit"))
    times: dict[str, list[float]] = {name: [] for name in STYLES}
    strokes: dict[str, int] = {}
    with tempfile.TemporaryDirectory() as tmp:
        subprocess.run([exe, "generate", "--out", f"{tmp}/warm", "--size", "32", "-q"], check=True)  # compiled kernels
        for _ in range(args.repeat):
            for name in STYLES:
                out = Path(tmp) / name
                start = time.perf_counter()
                subprocess.run(
                    [exe, "generate", "--out", out, "--size", str(args.size), "--style", name, "-q"], check=True
                )
                times[name].append(time.perf_counter() - start)
                strokes[name] = sum(1 for _ in (out / "strokes.csv").open()) - 1
    base = statistics.median(times["pencil"])
    print(f"Machine: {machine()}.")
    print(f"Command: `python benchmarks/bench_styles.py --size {args.size} --repeat {args.repeat}`.")
    print()
    print("| style | wall, median | ratio to pencil | strokes |")
    print("|---|---:|---:|---:|")
    for name in STYLES:
        med = statistics.median(times[name])
        print(f"| {name} | {med:.2f} s | {med / base:.2f}× | {strokes[name]} |")


if __name__ == "__main__":
    main()
