#!/usr/bin/env python3
"""`adrc design`: the text and JSON reports of the shipped scenarios and bad input.

usage: see cli_support.py."""
import json
import math
import os
import subprocess
import sys

from cli_support import *  # noqa: F401,F403 (run, expect, the paths, ...)
import cli_support


def check_case_study_text():
    p = run("design", CASE_STUDY)
    expect_ok(p)
    contains(p, "0.449721", "0.318649", "480030", "1200.03", "6.4e+07", '"diag(1,100)"', "continuous")


def check_iwp_text():
    p = run("design", IWP)
    expect_ok(p)
    contains(p, "-1622.39", "-181.396", "spectral radius", "Ts = 0.001", '"[1,50]"')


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
    path = write("bad_unknown_key.toml", GOOD + "[simulate]\nT = 1\n")
    expect_bad_input(run("design", path), "bad_unknown_key.toml", "[simulate]", "unknown top-level key")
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


if __name__ == "__main__":
    cli_support.main(globals())
