#!/usr/bin/env python3
"""`adrc analyze`: the loop analysis as text and JSON, and its --out folder.

usage: see cli_support.py."""
import json
import math
import os
import subprocess
import sys

from cli_support import *  # noqa: F401,F403 (run, expect, the paths, ...)
import cli_support


def check_analyze():
    # `adrc analyze`: every shipped scenario analyses; the paper's loops are
    # stable with positive margins; a sampled section exactly when [sampling]
    # gives Ts; --case picks one; an unknown case names the ones that exist.
    folders = [os.path.join(SOURCE, "scenarios"), os.path.join(SOURCE, "scenarios", "examples")]
    for folder in folders:
        for f in sorted(n for n in os.listdir(folder) if n.endswith(".toml")):
            path = os.path.relpath(os.path.join(folder, f), SOURCE)
            p = run("analyze", path, "--json")
            expect_ok(p)
            for c in load_json(p)["cases"]:
                loop = c["continuous"]
                expect(len(loop["input_margins"]) >= 1 and len(loop["output_margins"]) >= 1, f"{f}: margins")
                if loop["stable"]:
                    expect(loop["Ms"]["value"] >= 1 - 1e-9, f"{f}: Ms {loop['Ms']} below 1")
    for path, sampled in ((CASE_STUDY, False), (IWP, True)):
        p = run("analyze", path, "--json")
        expect_ok(p)
        for c in load_json(p)["cases"]:
            expect(("sampled" in c) == sampled, f"{path} {c['name']}: sampled section")
            for loop in [c["continuous"]] + ([c["sampled"]] if sampled else []):
                m = loop["input_margins"][0]
                # Both plants are open-loop unstable: a gain margin may be a lower one (< 1).
                expect(loop["stable"] and m["phase_margin"] > 0 and abs(math.log(m["gain_margin"])) > 0.1,
                       f"{path} {c['name']}: {m['phase_margin']} deg, GM {m['gain_margin']}")
                expect(0 < m["disk_margin"] < 2, f"{path} {c['name']}: disk margin {m['disk_margin']}")
    p = run("analyze", CASE_STUDY, "--case", "diag(1,10)")
    expect_ok(p)
    contains(p, 'Gamma case "diag(1,10)"', "input 0: GM", "PM", "disk margin", "noise -> u", "bandwidth")
    expect('"conventional"' not in p.stdout, "--case printed other cases")
    expect_bad_input(run("analyze", CASE_STUDY, "--case", "nope"), '"nope"', '"conventional"')
    expect_bad_input(run("analyze", "no/such/file.toml"), "no/such/file.toml")


def check_analyze_out():
    # `adrc analyze --out DIR`: the CSVs of every case and loop kind and the
    # Bode, Nyquist and sensitivity PNGs, written atomically; stdout is the
    # text of `adrc analyze` with one more line; --json is unchanged.
    out = os.path.join(WORK, "analysis")
    subprocess.run(["rm", "-rf", out])
    plain = run("analyze", IWP)
    expect_ok(plain)
    p = run("analyze", IWP, "--out", out)
    expect_ok(p)
    expect(p.stdout == plain.stdout + f"figures and data written to {out}\n",
           "stdout is not analyze's text plus the written-to line")
    cases = [c["name"] for c in load_json(run("analyze", IWP, "--json"))["cases"]]
    slugs = {"conventional": "conventional", "[1,20]": "1_20", "[1,50]": "1_50"}
    expect(sorted(cases) == sorted(slugs), f"cases {cases}")
    expected = {"loop_figures.gp"}
    for kind in ("continuous", "sampled"):
        expected |= {f"{fig}_{kind}.png" for fig in ("bode", "nyquist", "sensitivity")}
        expected |= {f"{slugs[c]}_{kind}.csv" for c in cases}
    got = set(os.listdir(out)) if os.path.isdir(out) else set()
    expect(got == expected, f"files {sorted(got)}, expected {sorted(expected)}")
    for f in sorted(expected & got):
        with open(os.path.join(out, f), "rb") as fh:
            data = fh.read()
        if f.endswith(".png"):
            expect(data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 20000, f"{f} is not a full PNG")
        elif f.endswith(".csv"):
            lines = data.decode().splitlines()
            header = lines[0].split(",")
            expect(header[:3] == ["w [rad/s]", "|L| [1]", "phase L [deg]"], f"{f}: header {header[:3]}")
            expect(len(lines) > 500, f"{f}: {len(lines)} lines")
            rows = [[float(x) for x in line.split(",")] for line in lines[1:]]
            expect(all(len(r) == len(header) for r in rows), f"{f}: ragged rows")
            w = [r[0] for r in rows]
            expect(all(a < b for a, b in zip(w, w[1:])), f"{f}: w not increasing")
            if "_sampled" in f:
                expect(w[-1] <= math.pi / 0.001 * (1 + 1e-9), f"{f}: beyond the Nyquist frequency")
    # The |L| = 1 crossing at the reported phase-margin frequency is a row.
    j = load_json(run("analyze", IWP, "--json"))
    for c in j["cases"]:
        for kind in ("continuous", "sampled"):
            m = c[kind]["input_margins"][0]
            path = os.path.join(out, f"{slugs[c['name']]}_{kind}.csv")
            if not os.path.isfile(path):
                continue
            with open(path) as fh:
                rows = [[float(x) for x in line.split(",")] for line in fh.read().splitlines()[1:]]
            hit = [r for r in rows if abs(r[0] - m["pm_frequency"]) <= 1e-9 * m["pm_frequency"]]
            expect(len(hit) == 1 and abs(hit[0][1] - 1) <= 1e-9,
                   f"{c['name']} {kind}: |L| at the PM frequency {m['pm_frequency']}: {hit[:1]}")
    leftovers = [n for n in os.listdir(WORK) if n.startswith("analysis.")]
    expect(not leftovers, f"staging folders left behind: {leftovers}")
    # JSON with --out: the same JSON, nothing appended.
    pj = run("analyze", IWP, "--json", "--out", out)
    expect_ok(pj)
    expect(load_json(pj) == j, "--json output changed by --out")
    # A failure leaves nothing: a missing parent folder, before any output.
    expect_bad_input(run("analyze", IWP, "--out", os.path.join(WORK, "no", "such", "dir")), "does not exist")
    expect(not os.path.exists(os.path.join(WORK, "no")), "a folder was created for a failed --out")


if __name__ == "__main__":
    cli_support.main(globals())
