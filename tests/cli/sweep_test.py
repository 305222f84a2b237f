#!/usr/bin/env python3
"""`adrc sweep`: result tables, errors, interruption.

usage: see cli_support.py."""
import json
import math
import os
import subprocess
import sys

from cli_support import *  # noqa: F401,F403 (run, expect, the paths, ...)
import cli_support


def check_sweep():
    # `adrc sweep`: one row per point, case and disturbance; CSV and JSON
    # files hold the same numbers; the thread count changes nothing; the
    # [sweep] table is used without --vary; the paper's trend (a larger Gamma,
    # a lower IAE under d = 2 sin t) holds along the Gamma axis.
    f = fast_case_study()
    csv_path, json_path = os.path.join(WORK, "sweep.csv"), os.path.join(WORK, "sweep.json")
    args = ["sweep", f, "--case", "diag(1,10)", "--vary", f"{GAMMA22}=0..100:5", "--vary", "lq.R[0][0]=10..1000:3:log"]
    p = run(*args, "--csv", csv_path, "--json", json_path, "-q")
    expect_ok(p)
    contains(p, "15 points, 30 rows: 30 ok, 0 failed", f"wrote {csv_path}", f"wrote {json_path}")
    rows = read_csv_rows(csv_path)
    expect(len(rows) == 30, f"{len(rows)} rows, expected 30")
    head = list(rows[0].keys())
    expect(head[:8] == ["point", GAMMA22, "lq.R[0][0]", "case", "disturbance", "status", "reason", "stable"],
           f"header starts {head[:8]}")
    for col in ("disk_margin", "Ms", "Mt", "noise_to_u", "iae", "int_u2", "max_abs_u", "steps"):
        expect(col in head, f"no column {col}")
    j = json.load(open(json_path))
    expect([c["name"] for c in j["columns"]] == head, "JSON columns differ from the CSV header")
    expect(j["meta"]["points"] == 15 and j["meta"]["axes"][0]["key"] == GAMMA22, f"meta {j['meta']}")
    for r, jr in zip(rows, j["rows"]):
        for k, v in r.items():
            jv = jr[k]
            if isinstance(jv, str) and jv not in ("inf", "-inf"):
                expect(v == jv, f"{k}: CSV {v!r}, JSON {jv!r}")
            elif v != "":
                expect(float(v) == float(jv), f"{k}: CSV {v}, JSON {jv}")
            else:
                expect(jv is None, f"{k}: CSV empty, JSON {jv}")
    sin = [r for r in rows if r["disturbance"] == "sin" and float(r["lq.R[0][0]"]) == 100.0]
    iae = [float(r["iae"]) for r in sorted(sin, key=lambda r: float(r[GAMMA22]))]
    expect(len(iae) == 5 and all(a > b for a, b in zip(iae, iae[1:])), f"IAE along Gamma: {iae}")
    # stdout as the table: exactly the CSV file's bytes; the summary and progress on stderr
    p = run(*args, "--csv", "-", "--jobs", "1")
    expect(p.returncode == 0, f"exit {p.returncode}")
    expect(p.stdout == open(csv_path).read(), "--csv - with --jobs 1 differs from the file written on all cores")
    expect("adrc: sweep: 15 points in" in p.stderr and "30 ok" in p.stderr, f"stderr {p.stderr!r}")
    # the file's own [sweep] table
    g = fast_case_study(f'\n[sweep]\ncombine = "zip"\n[[sweep.vary]]\nkey = "{GAMMA22}"\nvalues = [0, 50]\n'
                        '[[sweep.vary]]\nkey = "lq.R[0][0]"\nlinspace = [10, 20, 2]\n')
    p = run("sweep", g, "--case", "diag(1,10)", "--disturbance", "pulse", "--csv", "-", "-q")
    expect(p.returncode == 0, f"exit {p.returncode}")
    lines = p.stdout.splitlines()
    expect(len(lines) == 3 and lines[1].startswith("0,0,10,") and lines[2].startswith("1,50,20,"),
           f"[sweep] rows {lines[1:]}")


def check_sweep_errors():
    # Bad input is refused before anything runs, naming what is wrong; a sweep
    # whose every row fails exits 3 with the reasons, and still writes its table.
    f = fast_case_study()
    expect_bad_input(run("sweep", f, "--vary", "lq.Q[9][9]=1,2"), 'unknown path "lq.Q[9][9]"', "lq.Q[0][0]")
    expect_bad_input(run("sweep", f, "--vary", "lq.R[0][0]=5..1:0"), "empty range")
    expect_bad_input(run("sweep", f, "--vary", "lq.R[0][0]=-1..1:3:log"), "log range through zero")
    expect_bad_input(run("sweep", f, "--vary", "lq.R[0][0]=1,2", "--vary", "lq.Q[0][0]=1", "--combine", "zip"),
                     "equal length")
    expect_bad_input(run("sweep", f, "--vary", "lq.R[0][0]=1,2", "--combine", "diagonal"), 'combine "diagonal": expected "product" or "zip"')
    expect_bad_input(run("sweep", f, "--vary", "lq.R[0][0]"), "expected KEY=SPEC")
    expect_bad_input(run("sweep", f, "--case", "nope"), "nope")
    expect_bad_input(run("sweep", f, "--disturbance", "step"), 'no disturbance case "step"')
    expect_bad_input(run("sweep", "missing.toml"), "missing.toml")
    out = os.path.join(WORK, "failed.csv")
    p = run("sweep", f, "--case", "diag(1,10)", "--vary", "lq.R[0][0]=-1,-2", "--csv", out, "-q")
    expect(p.returncode == 3, f"exit {p.returncode}, expected 3")
    contains(p, "2 points, 4 rows: 0 ok, 4 failed", "design: 4 rows, e.g.")
    expect("every row of the sweep failed" in p.stderr, f"stderr {p.stderr!r}")
    rows = read_csv_rows(out) if os.path.exists(out) else []
    expect(len(rows) == 4 and all(r["status"] == "design" and r["reason"] for r in rows), "the failed rows")


def check_sweep_interrupt():
    # SIGINT mid-sweep: exit 130, and neither the result file nor a temporary
    # file is left; an existing result file is untouched.
    import signal
    import time
    with open(os.path.join(SOURCE, CASE_STUDY)) as fh:
        slow = write("slow_case_study.toml", fh.read())
    out = os.path.join(WORK, "interrupted.csv")
    with open(out, "w") as fh:
        fh.write("old\n")
    p = subprocess.Popen([ADRC, "sweep", slow, "--vary", "lq.R[0][0]=1..1000:400", "--csv", out], cwd=SOURCE,
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    time.sleep(1.5)
    p.send_signal(signal.SIGINT)
    stdout, stderr = p.communicate(timeout=60)
    print(stderr[-2000:], file=sys.stderr)
    expect(p.returncode == 130, f"exit {p.returncode}, expected 130")
    expect("interrupted" in stderr and "no result written" in stderr, f"stderr {stderr[-300:]!r}")
    expect(stdout == "", f"stdout {stdout[:200]!r}")
    expect(open(out).read() == "old\n", "the existing result file was changed")
    left = [n for n in os.listdir(WORK) if n.startswith("interrupted.csv.tmp")]  # not the other checks' (parallel)
    expect(not left, f"temporary files left: {left}")


if __name__ == "__main__":
    cli_support.main(globals())
