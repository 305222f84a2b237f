#!/usr/bin/env python3
"""`adrc run`: metrics as text and JSON, traces, the shipped examples.

usage: see cli_support.py."""
import json
import math
import os
import subprocess
import sys

from cli_support import *  # noqa: F401,F403 (run, expect, the paths, ...)
import cli_support


def check_run_json():
    p = run("run", CASE_STUDY, "--json")
    expect_progress(p)
    j = load_json(p)
    cases = {(c["Gamma"], c["disturbance"]): c for c in j["cases"]}
    expect(len(cases) == 8, f"expected 4 Gamma x 2 disturbances, got {sorted(cases)}")
    # Published values (Table 1, sin column): within 5% (15% for diag(1,100)), the
    # agreement the simulation issue expects of a faithful reproduction.
    for g, ref in PAPER_T1["sin"].items():
        tol = 0.15 if g == "diag(1,100)" else 0.05
        iae = cases[(g, "sin")]["iae"][0]
        expect(near(iae, ref, tol), f"sin IAE {g}: {iae} vs paper {ref} (rtol {tol})")
    for c in j["cases"]:
        expect(c["max_abs_u"][0] <= 10.0, f"|u| <= 10 violated: {c['max_abs_u']}")
        expect(c["steps"] >= 100000, f"expected >= T/h = 1e5 steps, got {c['steps']}")


def check_run_text():
    p = run("run", IWP)
    expect_progress(p)
    contains(p, "paper_iwp", "sampled at Ts = 0.001 s", "conventional", "[1,20]", "[1,50]", "IAE")


def check_run_csv():
    out = os.path.join(WORK, "csv")
    subprocess.run(["rm", "-rf", out])
    p = run("run", CASE_STUDY, "--csv", out)
    expect_progress(p)
    path = os.path.join(out, "traces", "paper_case_study", "diag_1_10__pulse.csv")
    expect(os.path.isfile(path), f"missing {path}")
    if os.path.isfile(path):
        with open(path) as f:
            rows = f.read().splitlines()
        expect(rows[0] == "t,y,e,ehat1,ehat2,ehat3,u,d,saturated", f"header {rows[0]!r}")
        # record_every = 10 at h = 1e-4: t = 0, 1 ms, ..., 10 s, plus the pulse edges are
        # grid points of the regular grid (0.1 and 0.5 are multiples of 1 ms).
        expect(len(rows) == 1 + 10001, f"expected 10001 data rows, got {len(rows) - 1}")
        last = rows[-1].split(",")
        expect(float(last[0]) == 10.0, f"last t {last[0]}")
        d = {float(r.split(",")[0]): float(r.split(",")[7]) for r in rows[1:]}
        expect(d.get(0.1) == 1.0 and d.get(0.499) == 1.0 and d.get(0.5) == 0.0 and d.get(0.099) == 0.0,
               "d must be the pulse 1 on [0.1, 0.5)")


def check_run_errors():
    base = open(os.path.join(SOURCE, CASE_STUDY)).read()
    no_sim = base.split("[simulation]")[0]
    expect_bad_input(run("run", write("nosim.toml", no_sim)), "no [simulation] table")
    wide = base.replace("h = 1e-4", "h = 0.5")
    expect_bad_input(run("run", write("wide.toml", wide)), "[[simulation.disturbance]] 1 terms",
                     "larger than the pulse width", "h = 0.5")
    x0 = base.replace("record_every = 10 ", "x0 = [0.0, 0.0, 0.0]\nrecord_every = 10 ")
    expect_bad_input(run("run", write("x0.toml", x0)), "[simulation] x0", "expected 2 entries", "line")
    # A state beyond divergence_bound must stop the run with a message naming the
    # time, never print a table; the ESO's e^3 tracks d = 2 sin t, beyond 1e-3 at once.
    tight = base.replace("record_every = 10 ", "divergence_bound = 1e-3\nrecord_every = 10 ")
    p = run("run", write("tight.toml", tight))
    expect_bad_input_progress(p, "diverged at t =", "bound 0.001")
    sampled = open(os.path.join(SOURCE, "scenarios/paper_case_study_sampled.toml")).read()
    expect_bad_input(run("run", write("ts.toml", sampled.replace("h = 1e-4", "h = 3e-4"))),
                     "integer multiple of h")


def check_examples():
    # Every scenario of scenarios/examples/ designs and runs: a table row per
    # Gamma case and disturbance case.
    folder = os.path.join(SOURCE, "scenarios", "examples")
    files = sorted(f for f in os.listdir(folder) if f.endswith(".toml"))
    expect(len(files) >= 3, f"scenarios/examples/ has {len(files)} scenarios")
    for f in files:
        path = os.path.join("scenarios", "examples", f)
        p = run("design", path)
        expect_ok(p)
        p = run("run", path, "--json")
        expect_progress(p)
        cases = load_json(p)["cases"]
        expect(len(cases) >= 1, f"{f}: no cases")
        for c in cases:
            expect(all(v >= 0 for v in c["iae"]) and c["iae"][0] > 0, f"{f}: IAE {c['iae']}")
    # --out: traces and one PNG per disturbance case, written atomically.
    out = os.path.join(WORK, "examples-out")
    if os.path.exists(out):
        import shutil
        shutil.rmtree(out)
    p = run("run", os.path.join("scenarios", "examples", files[0]), "--out", out)
    expect_progress(p)
    pngs = [n for n in os.listdir(out) if n.endswith(".png")] if os.path.isdir(out) else []
    expect(len(pngs) >= 1, f"--out wrote no figure: {os.listdir(out) if os.path.isdir(out) else 'no folder'}")
    for n in pngs:
        with open(os.path.join(out, n), "rb") as fh:
            expect(fh.read(8) == b"\x89PNG\r\n\x1a\n", f"{n} is not a PNG")


def check_web_case_study_step():
    # scenarios/examples/web_case_study.toml (the web tuner's default) is the
    # sampled case study with RK4 at h = Ts = 1 ms instead of 0.1 ms: every
    # IAE within 1e-6 relative of the h = 0.1 ms file's (measured 1.8e-7, the
    # pulse at diag(1,10)), and the rest of the report the same.
    fast = load_json(run("run", "scenarios/examples/web_case_study.toml", "--json"))["cases"]
    fine = load_json(run("run", "scenarios/paper_case_study_sampled.toml", "--json"))["cases"]
    expect(len(fast) == len(fine) == 8, f"{len(fast)} and {len(fine)} cases")
    for a, b in zip(fast, fine):
        expect((a["Gamma"], a["disturbance"]) == (b["Gamma"], b["disturbance"]), f"{a['Gamma']} vs {b['Gamma']}")
        rel = abs(a["iae"][0] / b["iae"][0] - 1)
        expect(rel <= 1e-6, f"{a['Gamma']}, {a['disturbance']}: IAE {a['iae'][0]} vs {b['iae'][0]} (rel {rel:.2e})")
        expect(a["slowest_rate"] == b["slowest_rate"], f"{a['Gamma']}: the same design")


if __name__ == "__main__":
    cli_support.main(globals())
