#!/usr/bin/env python3
"""adrc identify's FOPDT fit against scipy.optimize.least_squares, same data, same run.

    /usr/bin/python3 bench/ident_scipy.py [--bench build/release/bench/bench_ident] [--repeat 5]

Writes 10,000 samples (a seeded random binary input through Kp = 2,
Tp1 = 0.5 s, Td = 0.33 s at 10 ms, noise 0.02) to a temporary CSV, runs
bench_ident's OneStart on it (Google Benchmark, --benchmark_repetitions,
the median), then fits the same model from the same start with scipy: the
same exact zero-order-hold simulation with the dead time d h + f, which on a
uniform grid is the filter x_{k+1} = a x_k + c1 w_{k-d-1} + c2 w_{k-d}
(scipy.signal.lfilter: the fastest way numpy has), least_squares' default
trust-region method and 2-point Jacobian, the median of the repeats. Prints
both medians, the ratio, and the two optima (they must agree to 1e-6).
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np
from scipy.optimize import least_squares
from scipy.signal import lfilter

START = [1.6, 0.7, 0.27]


def simulate(p, t, u):
    K, T, L, y0 = p
    h = t[1] - t[0]
    d = int(np.floor(L / h))
    f = L - d * h
    a = np.exp(-h / T)
    c1 = np.exp(-(h - f) / T) * (1 - np.exp(-f / T)) * K
    c2 = (1 - np.exp(-(h - f) / T)) * K
    b = np.zeros(d + 3)
    b[d + 1], b[d + 2] = c2, c1
    return lfilter(b, [1.0, -a], u - u[0]) + y0


def data(N=10000, h=0.01):
    rng = np.random.default_rng(1)
    t = np.arange(N) * h
    u = np.zeros(N)
    k, level = 1, 1.0
    while k < N:
        n = int(rng.integers(20, 80))
        u[k:k + n] = level
        level = 1.0 - level
        k += n
    y = simulate([2.0, 0.5, 0.33, 0.0], t, u) + rng.normal(0, 0.02, N)
    return t, u, y


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--bench", default="build/release/bench/bench_ident")
    p.add_argument("--repeat", type=int, default=5)
    a = p.parse_args()
    t, u, y = data()
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "fopdt.csv")
        with open(path, "w") as fh:
            fh.write("t,u,y\n")
            for row in zip(t, u, y):
                fh.write(",".join(repr(float(v)) for v in row) + "\n")
        env = dict(os.environ, ADRC_BENCH_IDENT_DATA=path, ADRC_BENCH_IDENT_START=",".join(map(repr, START)))
        out = subprocess.run([a.bench, "--benchmark_filter=OneStart", f"--benchmark_repetitions={a.repeat}",
                              "--benchmark_format=json"], env=env, capture_output=True, text=True, check=True)
    runs = [b for b in json.loads(out.stdout)["benchmarks"] if b.get("run_type") == "iteration"]
    ours = statistics.median(b["real_time"] for b in runs) / 1e3  # ms -> s
    ours_x = [runs[0][k] for k in ("Kp", "Tp1", "Td")]

    x0 = np.r_[START, y[0]]
    times, fit = [], None
    for _ in range(a.repeat):
        t0 = time.perf_counter()
        fit = least_squares(lambda q: y - simulate(q, t, u), x0, bounds=([-np.inf, 1e-9, 0, -np.inf], np.inf))
        times.append(time.perf_counter() - t0)
    theirs = statistics.median(times)
    print(f"adrc identify (bench_ident OneStart), median of {a.repeat}: {ours * 1e3:.1f} ms  -> {ours_x}")
    print(f"scipy least_squares (lfilter model),  median of {a.repeat}: {theirs * 1e3:.1f} ms  -> {fit.x[:3].tolist()}"
          f" ({fit.nfev} evaluations)")
    print(f"ratio scipy / adrc: {theirs / ours:.2f}")
    rel = np.max(np.abs(np.array(ours_x) - fit.x[:3]) / np.abs(fit.x[:3]))
    print(f"largest relative difference of the optima: {rel:.2e}")
    return 0 if rel < 1e-6 else 1


if __name__ == "__main__":
    sys.exit(main())
