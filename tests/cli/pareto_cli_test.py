#!/usr/bin/env python3
"""CLI checks of `adrc pareto` (docs/pareto.md), stdlib only.

usage: pareto_cli_test.py ADRC SOURCE_DIR

Builds a small sweep (30 points x 2 disturbances of the case study at
h = 1e-3, in a temporary folder), then checks the text report, the JSON
report against a front recomputed here by brute force, --out (a PNG, and
nothing else left behind), and bad input (exit 2, the offending token named
on stderr, nothing on stdout). Exit status 0 = every check passed.
"""
import csv
import json
import math
import os
import re
import subprocess
import sys
import tempfile

ADRC, SOURCE = sys.argv[1:3]
GAMMA = "compensator.Gamma[diag(1,10)].value[1][1]"
R = "lq.R[0][0]"
failures = []


def expect(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what, file=sys.stderr)


def run(work, *args):
    p = subprocess.run([ADRC, *args], cwd=work, capture_output=True, text=True, timeout=300)
    print(f"$ adrc {' '.join(args)}  -> exit {p.returncode}")
    print(p.stdout[:3000], end="")
    print(p.stderr[:3000], end="", file=sys.stderr)
    return p


def expect_ok(p):
    expect(p.returncode == 0, f"exit code {p.returncode}, expected 0: {p.args}")


def expect_bad_input(p, *in_stderr):
    expect(p.returncode == 2, f"exit code {p.returncode}, expected 2 (bad input): {p.args}")
    expect(p.stdout == "", f"stdout must be empty on error, got {p.stdout[:200]!r}")
    expect(p.stderr.startswith("adrc: error: "), f"stderr must start with 'adrc: error: ', got {p.stderr!r}")
    for s in in_stderr:
        expect(s in p.stderr, f"stderr lacks {s!r}: {p.stderr!r}")


TEXT_COLUMNS = {"case", "disturbance", "status", "reason"}  # of a sweep table (studies/sweep.hpp)


def read_rows(path):
    """The CSV's rows as dicts, numbers as floats (NaN for empty)."""
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    for row in rows:
        for k, v in row.items():
            if k not in TEXT_COLUMNS:
                row[k] = float(v) if v != "" else math.nan
    return rows


def dominates(a, b):
    return all(x <= y for x, y in zip(a, b)) and any(x < y for x, y in zip(a, b))


def brute_front(points):
    """Indices of the non-dominated points (minimization)."""
    return [i for i, p in enumerate(points) if not any(dominates(q, p) for q in points)]


def knee(front):
    """Normalized over the front; 2 objectives: least sum (the farthest from the extremes' line) when
    some point is more than 1e-9 inside, else nearest the utopia point; first of equals."""
    k = len(front[0])
    lo = [min(p[j] for p in front) for j in range(k)]
    hi = [max(p[j] for p in front) for j in range(k)]
    norm = [[(p[j] - lo[j]) / (hi[j] - lo[j]) if hi[j] > lo[j] else 0.0 for j in range(k)] for p in front]
    if k == 2:
        d = [(1 - x - y) / math.sqrt(2) for x, y in norm]
        best = max(range(len(d)), key=lambda i: (d[i], -i))
        if d[best] > 1e-9:
            return best
    u = [-sum(v * v for v in n) for n in norm]
    return max(range(len(u)), key=lambda i: (u[i], -i))


def check_json_front(p, rows, objectives, keep):
    """The JSON report against the front of the rows that keep() accepts, recomputed here."""
    expect_ok(p)
    try:
        j = json.loads(p.stdout)
    except json.JSONDecodeError as e:
        expect(False, f"not JSON: {e}")
        return None
    sense = [(-1.0 if o.startswith("max:") else 1.0, o.split(":")[-1]) for o in objectives]
    cand = [r for r in rows if r["status"] == "ok" and keep(r) and not any(math.isnan(r[c]) for _, c in sense)]
    pts = [[s * r[c] for s, c in sense] for r in cand]
    ref = sorted((cand[i]["point"], cand[i]["disturbance"]) for i in brute_front(pts))
    got = [(f["point"], f["disturbance"]) for f in j["front"]]
    expect(sorted(got) == ref, f"front {sorted(got)} != brute force {ref}")
    expect(j["rows"] == len(rows), f"rows {j['rows']} != {len(rows)}")
    expect(j["candidates"] == len(cand), f"candidates {j['candidates']} != {len(cand)}")
    expect(j["dominated"] == len(cand) - len(ref), "dominated count")
    expect(j["rejected"]["total"] == len(rows) - len(cand), "rejected total")
    front_pts = [[s * f[c] for s, c in sense] for f in j["front"]]
    for a in front_pts:  # non-dominated among all candidates
        expect(not any(dominates(q, a) for q in pts), f"front point {a} is dominated")
    expect(front_pts == sorted(front_pts), "front not sorted by the objectives")
    expect(j["knee"] == knee(front_pts), f"knee {j['knee']} != {knee(front_pts)}")
    by_key = {(r["point"], r["disturbance"]): r for r in rows}
    for f in j["front"]:  # every column, the same numbers as the CSV (bit for bit)
        r = by_key[(f["point"], f["disturbance"])]
        for k, v in f.items():
            w = r[k]
            if isinstance(w, float) and math.isnan(w):
                expect(v is None, f"{k}: {v!r}, expected null")
            elif isinstance(w, float):
                expect(float(v) == w, f"{k}: {v!r} != {w!r}")
            else:
                expect(v == w, f"{k}: {v!r} != {w!r}")
    return j


def main():
    with tempfile.TemporaryDirectory(prefix="adrc-pareto-") as work:
        with open(os.path.join(SOURCE, "scenarios", "paper_case_study.toml")) as f:
            toml = f.read()
        toml, n = re.subn(r"(?m)^h = 1e-4", "h = 1e-3", toml)
        expect(n == 1, "the case study's h = 1e-4 line not found")
        with open(os.path.join(work, "cs.toml"), "w") as f:
            f.write(toml)
        p = run(work, "sweep", "cs.toml", "--case", "diag(1,10)", "--vary", f"{GAMMA}=0..100:6",
                "--vary", f"{R}=10..1000:5:log", "--csv", "t.csv", "--json", "t.json", "--quiet")
        expect_ok(p)
        if p.returncode != 0:
            return
        rows = read_rows(os.path.join(work, "t.csv"))
        expect(len(rows) == 60, f"{len(rows)} rows, expected 60")

        # Text.
        p = run(work, "pareto", "t.csv", "--minimize", "IAE,noise_to_u", "--where", "disturbance == sin")
        expect_ok(p)
        for s in ["objectives: minimize iae, minimize noise_to_u", "rows: 60, candidates: 30,",
                  "rejected: 30 (30 --where)", GAMMA, R, "case", "disturbance"]:
            expect(s in p.stdout, f"text lacks {s!r}")
        expect(sum(line.startswith("*") for line in p.stdout.splitlines()) == 1, "not one knee line marked *")

        # JSON, against the brute-force front; a constraint; a maximized objective; the JSON table.
        sin = lambda r: r["disturbance"] == "sin"
        check_json_front(run(work, "pareto", "t.csv", "--minimize", "iae,noise_to_u", "--where",
                             "disturbance == sin", "--json"), rows, ["iae", "noise_to_u"], sin)
        j = check_json_front(run(work, "pareto", "t.json", "--minimize", "iae,int_u2", "--subject-to",
                                 "Ms <= 1.35, max_abs_u <= 10", "--json"), rows, ["iae", "int_u2"],
                             lambda r: r["Ms"] <= 1.35 and r["max_abs_u"] <= 10)
        if j:
            expect(j["rejected"]["subject_to"] == sum(1 for r in rows if not r["Ms"] <= 1.35),
                   "subject_to count")
            expect(j["scenario"] == "paper_case_study", "scenario from the JSON table's meta")
        check_json_front(run(work, "pareto", "t.csv", "--minimize", "iae,max:disk_margin", "--where",
                             f"disturbance == pulse, {GAMMA} >= 20", "--json"), rows, ["iae", "max:disk_margin"],
                         lambda r: r["disturbance"] == "pulse" and r[GAMMA] >= 20)
        check_json_front(run(work, "pareto", "t.csv", "--minimize", "iae,int_u2,noise_to_u", "--json"), rows,
                         ["iae", "int_u2", "noise_to_u"], lambda r: True)

        # --out: the PNG and nothing else.
        before = set(os.listdir(work))
        p = run(work, "pareto", "t.csv", "--minimize", "iae,noise_to_u", "--where", "disturbance == sin",
                "--out", "front.png")
        expect_ok(p)
        expect("figure written to front.png" in p.stdout, "text lacks 'figure written to front.png'")
        png = os.path.join(work, "front.png")
        expect(os.path.isfile(png), "front.png not written")
        if os.path.isfile(png):
            with open(png, "rb") as f:
                expect(f.read(8) == b"\x89PNG\r\n\x1a\n", "front.png lacks the PNG signature")
        expect(set(os.listdir(work)) - before == {"front.png"}, f"left behind: {set(os.listdir(work)) - before}")
        p = run(work, "pareto", "t.csv", "--minimize", "iae,int_u2", "--label", GAMMA, "--out", "front3.png")
        expect_ok(p)

        # Bad input: exit 2, the token named.
        bad = [
            (["t.csv", "--minimize", "iae,foo"], ['objective "foo"', "the numeric columns are", "noise_to_u"]),
            (["t.csv", "--minimize", "iae,case"], ['objective "case": a text column']),
            (["t.csv", "--minimize", "iae,Ms", "--subject-to", "Ms <== 2"],
             ['--subject-to "Ms <== 2": unexpected "=" at 6, expected a number or a column']),
            (["t.csv", "--minimize", "iae,Ms", "--subject-to", "Ms <= 2, foo >= 1"],
             ['unknown column "foo" at 10']),
            (["t.csv", "--minimize", "iae,Ms", "--where", "case < 3"], ['"case" is a text at 1']),
            (["t.csv", "--minimize", "iae"], ['--minimize "iae": 1 objective; expected 2 or 3']),
            (["t.csv", "--minimize", "iae,ise,itae,Ms"], ['"iae,ise,itae,Ms": 4 objectives']),
            (["nofile.csv", "--minimize", "iae,Ms"], ["nofile.csv", "no such file"]),
            (["t.csv", "--minimize", "iae,Ms", "--subject-to", "Ms <= 0"],
             ["no candidate row", 'of 60 rows, 0 are not ok (status), --subject-to "Ms <= 0" removed 60']),
            (["t.csv", "--minimize", "iae,Ms", "--out", "nofolder/f.png"], ["nofolder"]),
            (["t.csv", "--minimize", "iae,Ms", "--label", "nope", "--out", "g.png"], ['no column "nope"']),
        ]
        for args, tokens in bad:
            expect_bad_input(run(work, "pareto", *args), *tokens)
        expect(not os.path.exists(os.path.join(work, "g.png")), "g.png written despite the error")
        p = run(work, "pareto", "t.csv")
        expect(p.returncode == 2 and "--minimize" in p.stderr, "a missing --minimize is not a usage error")


main()
if failures:
    print(f"{len(failures)} check(s) failed:", *failures, sep="\n  ", file=sys.stderr)
    sys.exit(1)
print("all pareto CLI checks passed")
