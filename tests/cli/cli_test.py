#!/usr/bin/env python3
"""CLI checks of `adrc`, one per CTest test (tests/cli/CMakeLists.txt).

usage: cli_test.py ADRC SOURCE_DIR WORK_DIR CHECK PROJECT_VERSION

The binary runs in SOURCE_DIR, on the paths the README uses
(scenarios/paper_case_study.toml). Exit status 0 = check passed.
"""
import json
import os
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


def check_case_study_text():
    p = run("design", CASE_STUDY)
    expect_ok(p)
    contains(p, "0.449721", "0.318649", "480030", "1200.03", "6.4e+07", '"diag(1,100)"', "continuous")


def check_iwp_text():
    p = run("design", IWP)
    expect_ok(p)
    contains(p, "-1622.39", "-181.396", "spectral radius", "Ts = 0.001", '"[1,50]"')


def load_json(p):
    try:
        return json.loads(p.stdout)
    except json.JSONDecodeError as e:
        failures.append(f"stdout is not one JSON document: {e}")
        return None


def check_case_study_json():
    p = run("design", "--json", CASE_STUDY)
    expect_ok(p)
    d = load_json(p)
    if d is None:
        return
    expect(d["scenario"] == "paper_case_study", "scenario")
    expect(d["source"] == CASE_STUDY, "source")
    expect(d["sampled"] is False and d["Ts"] is None, "continuous: sampled false, Ts null")
    expect(near(d["K_lq"][0][0], 0.44972058, 1e-6) and near(d["K_lq"][0][1], 0.31864928, 1e-6), "K_lq")
    expect(near(d["L"][1][0], 480030.025625, 1e-9), "L")
    expect([c["name"] for c in d["designs"]] == ["conventional", "diag(1,1)", "diag(1,10)", "diag(1,100)"],
           "design names")
    for c in d["designs"]:
        expect(c["G"] is None, "G null when Gamma acts on the estimate")
        expect("spectral_radius" not in c and "sampled_closed_loop_poles" not in c, "no sampled keys")
        expect(len(c["closed_loop_poles"]) == 5 and all(len(z) == 2 for z in c["closed_loop_poles"]),
               "closed_loop_poles as [re, im]")


def check_iwp_json():
    p = run("design", "--json", IWP)
    expect_ok(p)
    d = load_json(p)
    if d is None:
        return
    for key in ("scenario", "source", "sampled", "Ts", "K_lq", "L", "observer_poles", "designs"):
        expect(key in d, f"top-level key {key}")
    expect(d["sampled"] is True and d["Ts"] == 0.001, "sampled at 1 ms")
    expect(near(d["K_lq"][0][0], -1622.389, 1e-5) and near(d["K_lq"][0][1], -181.396, 1e-5), "K_lq")
    expect(d["L"] == [[60.0], [1100.0], [6000.0]], "L")
    expect(len(d["designs"]) == 3, "three designs")
    for c in d["designs"]:
        for key in ("name", "Gamma", "Gamma_effective", "K_lq", "L", "F", "G", "observer_poles",
                    "closed_loop_poles", "slowest_rate", "sampled_closed_loop_poles", "spectral_radius",
                    "sampled_slowest_rate", "checks", "warnings"):
            expect(key in c, f"design key {key}")
        expect(c["G"] is not None, "G set when Gamma acts on the measured state")
        rho = max(abs(complex(re, im)) for re, im in c["sampled_closed_loop_poles"])
        expect(near(c["spectral_radius"], rho, 1e-12), "spectral_radius = max |sampled pole|")
    expect(d["designs"][1]["Gamma"] == [[1.0, 0.0], [1.0, 20.0]], "Gamma [1,20]")


def check_missing_file():
    expect_bad_input(run("design", "no/such/scenario.toml"), "no/such/scenario.toml", "no such file")
    expect_bad_input(run("design", "--json", "no/such/scenario.toml"), "no such file")


def check_bad_scenario():
    path = write("bad_unknown_key.toml", GOOD + "[simulation]\nT = 1\n")
    expect_bad_input(run("design", path), "bad_unknown_key.toml", "[simulation]", "unknown top-level key")
    path = write("bad_syntax.toml", GOOD.replace("R = [[100]]", "R = [[100]"))
    expect_bad_input(run("design", "--json", path), "bad_syntax.toml", "invalid TOML at line 10")
    path = write("bad_nan.toml", GOOD.replace("[0.025, 0.025]", "[nan, 0.025]"))
    expect_bad_input(run("design", path), "[plant] A", "nan", "line 3")


def check_bad_design_json():
    # The first Gamma case designs, the second is rejected: still no JSON at all.
    text = GOOD + '[[compensator.Gamma]]\nname = "h"\nvalue = [[1, 0], [0, 1]]\n'
    ok = write("two_cases.toml", text)
    expect_ok(run("design", "--json", ok))
    bad = write("bad_observer.toml", text.replace("poles = [-400, -400, -400]", "poles = [-400, -400, 1]"))
    expect_bad_input(run("design", "--json", bad), "bad_observer.toml", 'Gamma case "g"', "poles must be stable")
    expect_bad_input(run("design", bad), "poles must be stable")
    lq = write("bad_r.toml", text.replace("R = [[100]]", "R = [[0]]"))
    expect_bad_input(run("design", "--json", lq), "bad_r.toml", "R must be symmetric positive definite")


def check_usage():
    expect_bad_input(run())
    expect_bad_input(run("design"), "FILE")
    expect_bad_input(run("design", CASE_STUDY, "--bogus"))
    expect_bad_input(run("simulate", CASE_STUDY))


def check_help():
    p = run("--help")
    expect_ok(p)
    contains(p, "design", "Usage")
    p = run("design", "--help")
    expect_ok(p)
    contains(p, "--json", "FILE")


def check_version():
    p = run("--version")
    expect_ok(p)
    expect(p.stdout.strip() == f"adrc {VERSION}",
           f"--version prints {p.stdout.strip()!r}, expected 'adrc {VERSION}' (CMake project version)")


CHECKS = {
    "CaseStudyText": check_case_study_text,
    "IwpText": check_iwp_text,
    "CaseStudyJson": check_case_study_json,
    "IwpJson": check_iwp_json,
    "MissingFile": check_missing_file,
    "BadScenario": check_bad_scenario,
    "BadDesignJson": check_bad_design_json,
    "Usage": check_usage,
    "Help": check_help,
    "Version": check_version,
}

if CHECK not in CHECKS:
    sys.exit(f"unknown check {CHECK!r}; known: {', '.join(CHECKS)}")
CHECKS[CHECK]()
for f in failures:
    print(f"FAILED: {f}", file=sys.stderr)
sys.exit(1 if failures else 0)
