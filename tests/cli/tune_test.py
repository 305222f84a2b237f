#!/usr/bin/env python3
"""`adrc tune`: the optimum of a box under constraints, and bad input.

usage: see cli_support.py."""
import json
import math
import os
import subprocess
import sys

from cli_support import *  # noqa: F401,F403 (run, expect, the paths, ...)
import cli_support


def check_tune():
    # `adrc tune`: the tuned point meets the constraints, is at least as good
    # as the best feasible point of a 15 x 15 grid of the same box (within 1%)
    # in fewer runs, and the tuned file reads back: `adrc run` on it gives the
    # reported objective.
    f = fast_case_study()
    tuned, hist = os.path.join(WORK, "tuned.toml"), os.path.join(WORK, "tune_history.csv")
    box = ["--vary", f"{GAMMA22}=0..100", "--vary", "lq.R[0][0]=10..1000:log"]
    sel = ["--case", "diag(1,10)", "--disturbance", "sin"]
    cons = "disk_margin >= 1.0, max_abs_u <= 0.3"
    p = run("tune", f, *sel, "--minimize", "iae", "--subject-to", cons, *box, "--out", tuned, "--history", hist,
            "--json")
    expect_ok(p)
    j = load_json(p) or {}
    expect(j.get("feasible") is True and j.get("objective") == "iae", f"result {j}")
    row = j.get("row", {})
    expect(row.get("disk_margin", 0) >= 1.0 and row.get("max_abs_u", 1) <= 0.3, f"constraints at the optimum {row}")
    n = j.get("evaluations", {}).get("total", 10**9)
    expect(len(read_csv_rows(hist)) == n, "the history holds every evaluation")
    grid = os.path.join(WORK, "tune_grid.csv")
    g = run("sweep", f, *sel, "--vary", f"{GAMMA22}=0..100:15", "--vary", "lq.R[0][0]=10..1000:15:log",
            "--csv", grid, "-q")
    expect(g.returncode == 0, "the grid sweep")
    feasible = [float(r["iae"]) for r in read_csv_rows(grid)
                if r["status"] == "ok" and float(r["disk_margin"]) >= 1.0 and float(r["max_abs_u"]) <= 0.3]
    expect(feasible and j.get("value", 1e9) <= min(feasible) * 1.01,
           f"tuned {j.get('value')} against the grid's best {min(feasible) if feasible else None}")
    expect(n < 225, f"{n} evaluations, the grid has 225")
    r = run("run", tuned, "--json")
    cases = (load_json(r) or {}).get("cases", [])
    got = [c["iae"][0] for c in cases if c["Gamma"] == "diag(1,10)" and c["disturbance"] == "sin"]
    expect(got and got[0] == j.get("value"), f"adrc run on the tuned file: {got} against {j.get('value')}")
    text = run("tune", f, *sel, "--maximize", "disk_margin", "--vary", f"{GAMMA22}=0..100")
    expect_ok(text)
    contains(text, "maximize disk_margin over 1 parameter", f"{GAMMA22} = 0 in [0, 100]",
             "local BOBYQA")


def check_tune_errors():
    f = fast_case_study()
    sel = ["--case", "diag(1,10)", "--disturbance", "sin"]
    expect_bad_input(run("tune", f, *sel, "--minimize", "iae"), "--vary is required")
    expect_bad_input(run("tune", f, *sel, "--vary", "lq.R[0][0]=1..10"), "--minimize METRIC or --maximize")
    expect_bad_input(run("tune", f, *sel, "--minimize", "iea", "--vary", "lq.R[0][0]=1..10"),
                     'objective "iea": no such numeric column')
    expect_bad_input(run("tune", f, *sel, "--minimize", "iae", "--vary", "lq.R[0][0]=1..10",
                         "--subject-to", "Ms <== 2"), '"=" at 6')
    expect_bad_input(run("tune", f, *sel, "--minimize", "iae", "--vary", "lq.R[0][0]=1..10",
                         "--subject-to", "Ms <= 2, foo >= 1"), 'unknown column "foo"')
    expect_bad_input(run("tune", f, *sel, "--minimize", "iae", "--vary", "lq.R[0][0]=10..1"), "empty box")
    expect_bad_input(run("tune", f, *sel, "--minimize", "iae", "--vary", "lq.R[0][0]=0..1:log"), "LO > 0")
    expect_bad_input(run("tune", f, *sel, "--minimize", "iae", "--vary", "lq.Q[5][5]=1..2"), "lq.Q[5][5]")
    expect_bad_input(run("tune", f, "--minimize", "iae", "--vary", "lq.R[0][0]=1..10"), "one row per point")
    # nothing feasible: exit 3, and no tuned file
    tuned = os.path.join(WORK, "never.toml")
    p = run("tune", f, *sel, "--minimize", "iae", "--vary", "lq.R[0][0]=10..100", "--subject-to", "Ms <= 0.5",
            "--out", tuned, "--global-evals", "10", "--local-evals", "5")
    expect(p.returncode == 3, f"exit {p.returncode}, expected 3")
    expect("no feasible point" in p.stderr and not os.path.exists(tuned), f"stderr {p.stderr!r}")


if __name__ == "__main__":
    cli_support.main(globals())
