#!/usr/bin/python3
"""Wall time of `adrc reproduce` (all 11 simulations, traces, tables and the
three PNGs), median of N runs, each into a fresh report folder.

usage: bench/reproduce_wall_time.py [ADRC_BINARY] [N]
       (default build/release/adrc, N = 7)

Goal (simulation issue): under 1 s of wall time, figures included. Also
prints the median without figures (--no-figures) and without writing
(--no-write), so the cost of each part shows.
"""
import os
import statistics
import subprocess
import sys
import tempfile
import time

adrc = sys.argv[1] if len(sys.argv) > 1 else "build/release/adrc"
n = int(sys.argv[2]) if len(sys.argv) > 2 else 7


def median_wall(extra):
    times = []
    with tempfile.TemporaryDirectory() as tmp:
        for i in range(n):
            out = os.path.join(tmp, f"r{i}")
            t0 = time.perf_counter()
            subprocess.run([adrc, "reproduce", "--out", out, *extra], check=True,
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            times.append(time.perf_counter() - t0)
    return statistics.median(times), min(times), max(times)


for label, extra in [("full (figures)", []), ("--no-figures", ["--no-figures"]), ("--no-write", ["--no-write"])]:
    med, lo, hi = median_wall(extra)
    print(f"adrc reproduce {label:16s} median {med:.3f} s  (min {lo:.3f}, max {hi:.3f}, n = {n})")
