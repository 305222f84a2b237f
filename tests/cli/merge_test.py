#!/usr/bin/env python3
"""`adrc merge` and `adrc sweep --shard`: shards joined byte for byte, GNU parallel.

usage: see cli_support.py."""
import json
import math
import os
import subprocess
import sys

from cli_support import *  # noqa: F401,F403 (run, expect, the paths, ...)
import cli_support


def check_shards():
    # `adrc sweep --shard K/N` + `adrc merge`: the shards' tables, merged in
    # any order, are the unsharded table byte for byte (CSV and JSON), for N
    # from 1 to more shards than points; a gap, an overlap, a shard of another
    # sweep and a bad K/N are refused, naming them.
    f = fast_case_study()
    sweep = ["sweep", f, "--case", "diag(1,10)", "--disturbance", "pulse", "--vary", f"{GAMMA22}=0..100:3",
             "--vary", "lq.R[0][0]=10,100", "-q"]
    whole_csv, whole_json = os.path.join(WORK, "whole.csv"), os.path.join(WORK, "whole.json")
    expect_ok(run(*sweep, "--csv", whole_csv, "--json", whole_json))
    for n in (1, 2, 4, 9):
        parts = []
        for k in range(n):
            base = os.path.join(WORK, f"shard{k}of{n}")
            expect_ok(run(*sweep, "--shard", f"{k}/{n}", "--csv", base + ".csv", "--json", base + ".json"))
            parts.append(base)
        parts.reverse()
        for ext, whole in ((".json", whole_json), (".csv", whole_csv)):
            out = os.path.join(WORK, f"merged{n}{ext}")
            p = run("merge", *[b + ext for b in parts], "--" + ext[1:], out)
            expect_ok(p)
            expect(open(out, "rb").read() == open(whole, "rb").read(), f"{n} shards, {ext}: not the whole table")
    s = [os.path.join(WORK, f"shard{k}of4.json") for k in range(4)]
    expect_bad_input(run("merge", s[0], s[2], s[3], "--csv", "-"), "points [1, 3) are in no table")
    expect_bad_input(run("merge", s[0], s[1], s[1], s[2], s[3], "--csv", "-"), "are in two tables")
    expect_bad_input(run("merge", s[0], s[1], s[2], "--csv", "-"), "of the 6 are in no table")
    other = os.path.join(WORK, "other.json")
    expect_ok(run("sweep", f, "--case", "diag(1,10)", "--disturbance", "pulse", "--vary", f"{GAMMA22}=0..50:3",
                  "--vary", "lq.R[0][0]=10,100", "-q", "--shard", "1/4", "--json", other))
    expect_bad_input(run("merge", s[0], other, s[2], s[3], "--csv", "-"), "not shards of one sweep")
    # shards of two splits (of 4 and of 9): their counts differ, whatever the ranges
    nine = [os.path.join(WORK, f"shard{k}of9.json") for k in range(9)]
    expect_bad_input(run("merge", s[0], *nine[2:], "--csv", "-"), "their \"shards\" differs")
    expect_bad_input(run(*sweep, "--shard", "4/4"), "expected 0 <= K < N = 4")
    expect_bad_input(run(*sweep, "--shard", "1"), "expected K/N")
    expect_bad_input(run("merge", os.path.join(WORK, "nothing.csv")), "nothing.csv")


def check_gnu_parallel():
    # tools/sweep_parallel.sh (docs/scaling.md's recipe): 3 shards under GNU
    # parallel, merged, equal the unsharded table; after a shard is lost, a
    # re-run (--resume) redoes only that shard. Skipped (77) without parallel.
    import shutil
    if not shutil.which("parallel"):
        print("GNU parallel not installed: skipped")
        sys.exit(77)
    f = fast_case_study()
    opts = ["--case", "diag(1,10)", "--disturbance", "pulse", "--vary", f"{GAMMA22}=0..100:5"]
    whole = os.path.join(WORK, "par_whole.json")
    expect_ok(run("sweep", f, *opts, "-q", "--json", whole))
    out = os.path.join(WORK, "par")
    subprocess.run(["rm", "-rf", out])
    script = os.path.join(SOURCE, "tools", "sweep_parallel.sh")
    joblog = os.path.join(out, "joblog.txt")

    def attempt(what):
        p = subprocess.run(["sh", script, ADRC, "3", "2", out, f, *opts], cwd=SOURCE, capture_output=True,
                           text=True, timeout=300)
        print(p.stdout[-2000:], p.stderr[-2000:])
        expect(p.returncode == 0, f"{what}: sweep_parallel.sh exit {p.returncode}")
        merged = os.path.join(out, "merged.json")
        expect(os.path.exists(merged) and open(merged, "rb").read() == open(whole, "rb").read(),
               f"{what}: the merged table is not the unsharded one")
        return p.stdout

    attempt("first run")
    lines = open(joblog).read().splitlines()
    expect(len(lines) == 4, f"joblog: {len(lines) - 1} jobs")
    # lose shard 1: its table and its joblog line
    os.remove(os.path.join(out, "shard1.json"))
    with open(joblog, "w") as fh:
        fh.write("\n".join(l for l in lines if "--shard 1/3" not in l) + "\n")
    stdout = attempt("resumed")
    expect(stdout.count("wrote " + os.path.join(out, "shard")) == 1 and "shard1.json" in stdout,
           "the resumed run redid more than shard 1")


if __name__ == "__main__":
    cli_support.main(globals())
