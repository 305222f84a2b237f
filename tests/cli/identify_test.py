#!/usr/bin/env python3
"""adrc identify: the estimates against the true parameters of data written
here in closed form, the JSON, --out (a scenario that adrc design and adrc
robust accept), validation by experiment, and bad data (exit 2, the file,
line and column named, no --out file left)."""
import json
import math
import os

from cli_support import *  # noqa: F401,F403 (run, expect, the paths, ...)
import cli_support

K, T, L, Y0 = 1.5, 0.8, 0.237, 0.3


def step_csv(name, y0=Y0, a=2.0, n=200, h=0.05, ks=20, experiment=None):
    """A step of a at sample ks: y = y0 + K a (1 - exp(-(t - ts - L)/T)), exact."""
    ts = ks * h
    rows = ["t,u,y" + (",experiment" if experiment else "")]
    for k in range(n):
        t = k * h
        s = t - ts - L
        y = y0 + (K * a * (1 - math.exp(-s / T)) if s > 0 else 0.0)
        rows.append(f"{t!r},{a if k >= ks else 0.0!r},{y!r}" + (f",{experiment}" if experiment else ""))
    return write(name, "\n".join(rows) + "\n")


def check_identify_text_and_json():
    data = step_csv("step.csv")
    p = run("identify", data, "--model", "fopdt")
    expect_ok(p)
    contains(p, "model P1D", "Kp", "Tp1", "Td", "fit: 100% on the estimation data", "resid (N = 200")
    pj = run("identify", data, "--model", "P1D", "--json")
    expect_ok(pj)
    j = load_json(pj)
    if j:
        got = {e["name"]: e["value"] for e in j["parameters"]}
        # Noise-free closed-form data: exact to the fit's tolerances (1e-9 relative).
        for name, want in (("Kp", K), ("Tp1", T), ("Td", L)):
            expect(near(got[name], want, 1e-9), f"{name} = {got[name]!r}, true {want}")
        expect(near(j["experiments"][0]["initial"][0]["value"], Y0, 1e-9), "y0")
        expect(near(j["b0"], K / T, 1e-9), f"b0 = {j['b0']}, Kp/Tp1 = {K / T}")
        expect(len(j["residuals"]["autocorrelation"]) == 26, "resid lags 0..25")


def check_identify_out_scenario_runs_robust():
    base = step_csv("noisy.csv")
    # Noise so that the intervals are not zero: a deterministic pseudo-noise.
    with open(base) as f:
        lines = f.read().splitlines()
    noisy = [lines[0]] + [",".join(l.split(",")[:2] + [repr(float(l.split(",")[2]) + 0.01 * math.sin(7.3 * i * i))])
                          for i, l in enumerate(lines[1:])]
    data = write("noisy.csv", "\n".join(noisy) + "\n")
    out = os.path.join(WORK, "identified.toml")
    if os.path.exists(out):
        os.remove(out)
    p = run("identify", data, "--out", out, "--omega-c", "1.0")
    expect_ok(p)
    contains(p, "scenario written to " + out)
    expect(os.path.isfile(out), "--out file missing")
    if os.path.isfile(out):
        text = open(out).read()
        for s in ("[uncertainty]", "key = \"simulation.plant.Kp\"", "key = \"simulation.input_delay\"",
                  "input_delay =", "[simulation.plant.equations]", "not in the design model"):
            expect(s in text, f"scenario lacks {s!r}")
        expect_ok(run("design", out))
        r = run("robust", out, "--samples", "8")
        expect(r.returncode == 0, f"adrc robust on the identified scenario: exit {r.returncode}")


def check_identify_validate_by_experiment():
    a = step_csv("exp_a.csv", y0=0.3)
    b = step_csv("exp_b.csv", y0=-1.0, a=-1.0, ks=35)
    p = run("identify", a, b, "--validate-by", "experiment:1", "--json")
    expect_ok(p)
    j = load_json(p)
    if j:
        expect(j["validated"] and j["experiments"][1]["validation"], "experiment 1 validates")
        expect(j["fit_percent"] > 99.999, f"validation fit {j['fit_percent']}")
        expect(near(j["experiments"][1]["initial"][0]["value"], -1.0, 1e-8), "validation y0")
    # One file with an experiment column, split by time.
    rows = open(a).read().splitlines()
    both = ["t,u,y,experiment"] + [r + ",one" for r in rows[1:]]
    data = write("column.csv", "\n".join(both) + "\n")
    p = run("identify", data, "--validate-by", "time:6..9", "--json")
    expect_ok(p)


def check_identify_bad_data():
    out = os.path.join(WORK, "never.toml")
    cases = [
        ("t,u,y\n0,0,0\n0.1,1,nan\n0.2,1,1\n", ["bad.csv: line 3, column \"y\"", "expected a finite number"]),
        ("t,u,y\n0,0,0\n0.1,x,1\n", ["line 3, column \"u\"", "expected a number, got \"x\""]),
        ("t,u,y\n0,0,0\n0.2,1,1\n0.1,1,2\n", ["line 4, column \"t\"", "expected increasing time"]),
        ("t,v,w,z\n0,0,0,0\n", ["cannot tell the input and output"]),
        ("t,u,y\n" + "".join(f"{0.1 * k},1,{k}\n" for k in range(30)), ["the input is constant", "does not excite"]),
        ("t,u,y\n0,0,0\n0.1,1,1\n0.2,1,2\n", ["too few samples"]),
    ]
    for text, parts in cases:
        path = write("bad.csv", text)
        expect_bad_input(run("identify", path, "--out", out), *parts)
        expect(not os.path.exists(out), "--out written for bad data")
    expect_bad_input(run("identify", step_csv("ok.csv"), "--input", "v"), "missing column \"v\" (--input)")
    expect_bad_input(run("identify", step_csv("ok.csv"), "--model", "P9"), "--model \"P9\"")
    expect_bad_input(run("identify", os.path.join(WORK, "none.csv")), "cannot open")


if __name__ == "__main__":
    cli_support.main(globals())
