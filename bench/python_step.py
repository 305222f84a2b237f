#!/usr/bin/env python3
"""Cost of one adrc.Controller.step() call from Python (issue 5: < 1 us).

Run from the repo after building:
    PYTHONPATH=build/release/python /usr/bin/python3 bench/python_step.py

Times `c.step(y, r)` with timeit (no Python loop body around it other than
timeit's own), 7 repeats of N calls, and prints the median per call. For
scale it also times a trivial builtin call, `abs(y)`, and the C++ step alone
is what bench_sim's core numbers measure (tens of ns): the rest is the
Python -> pybind11 call.
"""

import argparse
import statistics
import sys
import timeit

import numpy as np

import adrc


def per_call(stmt, ns, number, repeat):
    times = timeit.repeat(stmt, globals=ns, number=number, repeat=repeat)
    return [t / number for t in times]


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("-n", "--number", type=int, default=200_000, help="calls per repeat")
    p.add_argument("-r", "--repeat", type=int, default=7)
    a = p.parse_args()

    d = adrc.design("case_study", np.diag([20.0, 1.0]), 100.0, observer=[-400.0] * 3,
                    Gamma=np.diag([1.0, 10.0]), Ts=1e-3, u_min=[-10], u_max=[10])
    c = adrc.Controller(d)
    ns = {"c": c, "step": c.step, "y": 0.01, "r": 0.0}
    rows = [
        ("c.step(y, r)", per_call("c.step(y, r)", ns, a.number, a.repeat)),
        ("c.step(y)", per_call("c.step(y)", ns, a.number, a.repeat)),
        ("step(y, r)  [bound method cached]", per_call("step(y, r)", ns, a.number, a.repeat)),
        ("abs(y)      [builtin, for scale]", per_call("abs(y)", ns, a.number, a.repeat)),
    ]
    print(f"adrc {adrc.__version__}, Python {sys.version.split()[0]}, {a.repeat} x {a.number} calls")
    for name, ts in rows:
        print(f"  {name:36s} median {statistics.median(ts) * 1e9:7.1f} ns   min {min(ts) * 1e9:7.1f} ns")
    med = statistics.median(rows[0][1])
    print(f"c.step(y, r): {'PASS' if med < 1e-6 else 'FAIL'} (goal < 1000 ns, median {med * 1e9:.1f} ns)")
    return 0 if med < 1e-6 else 1


if __name__ == "__main__":
    sys.exit(main())
