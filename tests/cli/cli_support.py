#!/usr/bin/env python3
"""What the CLI checks of `adrc` share (tests/cli/*_test.py: one file per
command, one CTest test per check_* function, tests/cli/CMakeLists.txt).

usage: <command>_test.py ADRC SOURCE_DIR WORK_DIR CHECK PROJECT_VERSION

CHECK is the CamelCase of a check_* function's name (CaseStudyText:
check_case_study_text). The binary runs in SOURCE_DIR, on the paths the README
uses (scenarios/paper_case_study.toml). Exit status 0 = check passed.
"""
import json
import math
import os
import re
import subprocess
import sys

ADRC, SOURCE, WORK, CHECK, VERSION = sys.argv[1:6]
CASE_STUDY = "scenarios/paper_case_study.toml"
IWP = "scenarios/paper_iwp.toml"

failures = []

def run(*args):
    p = subprocess.run([ADRC, *args], cwd=SOURCE, capture_output=True, text=True, timeout=120)
    print(f"$ adrc {' '.join(args)}  -> exit {p.returncode}")
    print(p.stdout[:4000], end="")
    print(p.stderr[:4000], end="", file=sys.stderr)
    return p


def expect(cond, what):
    if not cond:
        failures.append(what)


def expect_ok(p):
    expect(p.returncode == 0, f"exit code {p.returncode}, expected 0")
    expect(p.stderr == "", f"stderr not empty: {p.stderr!r}")


def expect_bad_input(p, *in_stderr):
    expect(p.returncode == 2, f"exit code {p.returncode}, expected 2 (bad input)")
    expect(p.stdout == "", f"stdout must be empty on error, got {p.stdout[:200]!r}")
    expect(p.stderr.startswith("adrc: error: "), f"stderr must start with 'adrc: error: ', got {p.stderr!r}")
    for s in in_stderr:
        expect(s in p.stderr, f"stderr lacks {s!r}")


def contains(p, *strings):
    for s in strings:
        expect(s in p.stdout, f"stdout lacks {s!r}")


def near(a, b, rtol):
    return abs(a - b) <= rtol * abs(b)


def write(name, text):
    path = os.path.join(WORK, name)
    with open(path, "w") as f:
        f.write(text)
    return path


GOOD = """name = "cli"
[plant]
A = [[0, 1], [0.025, 0.025]]
B_u = [[0], [10]]
B_f = [[0], [1]]
C = [[1, 0]]
[lq]
Q = [[20, 0], [0, 1]]
R = [[100]]
[observer]
poles = [-400, -400, -400]
[compensator]
[[compensator.Gamma]]
name = "g"
value = [[0, 0], [0, 0]]
"""


def load_json(p):
    try:
        return json.loads(p.stdout)
    except json.JSONDecodeError as e:
        failures.append(f"stdout is not one JSON document: {e}")
        return None


def expect_progress(p):
    expect(p.returncode == 0, f"exit code {p.returncode}, expected 0")
    lines = [l for l in p.stderr.splitlines() if l]
    expect(all(l.startswith("adrc: [") or l.endswith("simulations done") for l in lines),
           f"stderr must hold only progress lines, got {p.stderr[:400]!r}")


def expect_bad_input_progress(p, *in_stderr):
    expect(p.returncode == 2, f"exit code {p.returncode}, expected 2 (bad input)")
    expect(p.stdout == "", f"stdout must be empty on error, got {p.stdout[:200]!r}")
    expect("adrc: error: " in p.stderr, f"stderr lacks 'adrc: error: ': {p.stderr!r}")
    for s in in_stderr:
        expect(s in p.stderr, f"stderr lacks {s!r}")


def fast_case_study(extra=""):
    """The case study at h = 1e-3, T = 2 s: a sweep point takes milliseconds."""
    with open(os.path.join(SOURCE, CASE_STUDY)) as f:
        text = f.read()
    text = text.replace("h = 1e-4", "h = 1e-3").replace("T = 10.0", "T = 2.0")
    return write(f"fast_case_study_{CHECK}.toml", text + extra)  # one per check: the checks run in parallel


def read_csv_rows(path):
    import csv
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


GAMMA22 = "compensator.Gamma[diag(1,10)].value[1][1]"


def percentile(sorted_values, q):
    """numpy.percentile's default (linear), written out: an independent check of the report's."""
    at = q * (len(sorted_values) - 1)
    k = int(math.floor(at))
    if k + 1 >= len(sorted_values):
        return sorted_values[k]
    return sorted_values[k] + (sorted_values[k + 1] - sorted_values[k]) * (at - k)


PAPER_T1 = {
    "sin": {"conventional": 1.845e-02, "diag(1,1)": 1.592e-02, "diag(1,10)": 6.447e-03, "diag(1,100)": 9.459e-04},
    "pulse": {"conventional": 1.567e-03, "diag(1,1)": 1.285e-03, "diag(1,10)": 4.342e-04, "diag(1,100)": 4.468e-05},
}


PAPER_T3 = {"conventional": 0.02755, "[1,20]": 0.01244, "[1,50]": 0.007699}


# Fig. 5: "about 0.055 for conventional ADRC but 0.03 and 0.015 for the proposed method".
PAPER_FIG5 = {"conventional": 0.055, "[1,20]": 0.03, "[1,50]": 0.015}


IWP_PULSE_0P1S = "scenarios/examples/paper_iwp_pulse_0p1s.toml"


def main(checks):
    """Runs the check CHECK names among the check_* functions of `checks` (a module's globals())."""
    name = "check_" + re.sub(r"(?<!^)(?=[A-Z])", "_", CHECK).lower()
    fn = checks.get(name)
    if not callable(fn):
        known = sorted(k[6:] for k, v in checks.items() if k.startswith("check_") and callable(v))
        sys.exit(f"unknown check {CHECK!r} ({name}); known: {', '.join(known)}")
    fn()
    for f in failures:
        print(f"FAILED: {f}", file=sys.stderr)
    sys.exit(1 if failures else 0)
