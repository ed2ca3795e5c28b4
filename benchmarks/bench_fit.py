"""`tamkit fit` on drawn samples: wall time of the real command, and of its parts in-process.

    python benchmarks/bench_fit.py [--repeat 3] [SAMPLE ...]

Defaults to the jot-lib swatches in ../shared/reference (512², drawn by hand). Each command run is
`tamkit fit SAMPLE --out X.toml -q` in a fresh process (imports, reading, the estimate, the
calibration's builds, the picture and the distances); the samples are run in turn, round after
round, so a noisy phase of the machine hits them alike. In-process: reading the sample,
`fit_samples` (estimate and calibration). Prints a Markdown table of medians.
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

from tamkit.measurement.fit import fit_samples
from tamkit.measurement.samples import read_sample

SHARED = Path(__file__).resolve().parents[2] / "shared" / "reference" / "jot-lib-hatching"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("samples", nargs="*", type=Path)
    args = ap.parse_args()
    samples = args.samples or sorted(SHARED.glob("*.png"))
    if not samples:
        sys.exit(f"no samples given and none in {SHARED}")
    exe = str(Path(sys.executable).with_name("tamkit"))
    command: dict[Path, list[float]] = {p: [] for p in samples}
    reading: dict[Path, list[float]] = {p: [] for p in samples}
    fitting: dict[Path, list[float]] = {p: [] for p in samples}
    with tempfile.TemporaryDirectory() as tmp:
        for _ in range(args.repeat):
            for path in samples:
                start = time.perf_counter()
                subprocess.run([exe, "fit", str(path), "--out", f"{tmp}/x.toml", "--force", "-q"], check=True)
                command[path].append(time.perf_counter() - start)
                start = time.perf_counter()
                sample = read_sample(path)
                reading[path].append(time.perf_counter() - start)
                start = time.perf_counter()
                fit_samples([sample])
                fitting[path].append(time.perf_counter() - start)
    print(f"Machine: {machine()}.")
    print(f"Command: `python benchmarks/bench_fit.py --repeat {args.repeat}`.")
    print()
    print("| sample | size | `tamkit fit`, median | reading, in-process | estimate + calibration, in-process |")
    print("|---|---:|---:|---:|---:|")
    for path in samples:
        shape = read_sample(path).luminance.shape
        print(
            f"| {path.name} | {shape[1]}×{shape[0]} | {statistics.median(command[path]):.2f} s | "
            f"{statistics.median(reading[path]):.2f} s | {statistics.median(fitting[path]):.2f} s |"
        )


if __name__ == "__main__":
    main()
