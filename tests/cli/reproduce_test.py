#!/usr/bin/env python3
"""`adrc reproduce`: the paper's tables against their published values, the report folder.

usage: see cli_support.py."""
import json
import math
import os
import subprocess
import sys

from cli_support import *  # noqa: F401,F403 (run, expect, the paths, ...)
import cli_support


def check_reproduce():
    out = os.path.join(WORK, "report")
    subprocess.run(["rm", "-rf", out])
    p = run("reproduce", "--json", "--out", out)
    expect_progress(p)
    j = load_json(p)
    expect(sorted(j) == ["adrc_version", "table1", "table3"], f"top-level keys {sorted(j)}")
    for col, rows in PAPER_T1.items():
        for g, ref in rows.items():
            e = j["table1"][col][g]
            expect(e["paper"] == ref, f"table1 {col} {g}: paper {e['paper']} != {ref}")
            expect(near(e["diff_percent"], 100 * (e["ours"] - ref) / ref, 1e-9), f"diff of {col} {g}")
        if col == "sin":
            for g, ref in rows.items():
                tol = 0.15 if g == "diag(1,100)" else 0.05
                expect(near(j["table1"][col][g]["ours"], ref, tol), f"sin {g} not within {tol}")
    expect(sorted(j["table3"]) == sorted(PAPER_T3), f"table3 rows {sorted(j['table3'])}")
    # The pulse's width and amplitude in paper_iwp.toml were fitted to the conventional
    # row's two published figures (scripts/iwp_pulse_calibration.py): Table 3's IAE, to
    # 0.1% (the rounding of the amplitude to 5 digits), and Fig. 5's peak tilt, to 2%
    # (the rounding of the width to 1 ms; the figure itself is read off a plot).
    conv = j["table3"]["conventional"]
    expect(near(conv["ours"], PAPER_T3["conventional"], 1e-3),
           f"IWP calibration: conventional IAE {conv['ours']} vs Table 3's {PAPER_T3['conventional']} (rtol 1e-3)")
    expect(near(conv["peak_tilt"]["ours"], PAPER_FIG5["conventional"], 0.02),
           f"IWP calibration: conventional peak {conv['peak_tilt']['ours']} vs Fig. 5's {PAPER_FIG5['conventional']} "
           "(rtol 0.02)")
    for g, ref in PAPER_FIG5.items():
        expect(j["table3"][g]["peak_tilt"]["paper"] == ref, f"table3 {g}: Fig. 5 peak {j['table3'][g]['peak_tilt']}")
    # The Gamma rows are predictions (docs/reproduction.md): their IAE and peak ratios
    # to the conventional row are within 15% of the paper's (14% measured, the IAE of
    # [1,20]); with the 0.1 s pulse over T = 10 s they were 3x off.
    for g in ("[1,20]", "[1,50]"):
        row = j["table3"][g]
        for what, e in (("IAE", row), ("peak", row["peak_tilt"])):
            expect(near(e["ours_ratio"], e["paper_ratio"], 0.15),
                   f"table3 {g}: {what} ratio {e['ours_ratio']:.3f} vs the paper's {e['paper_ratio']:.3f} (rtol 0.15)")
    # The reading of before, kept as scenarios/examples/paper_iwp_pulse_0p1s.toml: a 0.1 s
    # pulse at t = 1 s, T = 10 s, the amplitude fitted to the conventional IAE only.
    p = run("run", IWP_PULSE_0P1S, "--json")
    expect_progress(p)
    alt = {c["Gamma"]: c for c in load_json(p)["cases"]}
    expect(near(alt["conventional"]["iae"][0], PAPER_T3["conventional"], 1e-3),
           f"{IWP_PULSE_0P1S}: conventional IAE {alt['conventional']['iae'][0]} (rtol 1e-3)")
    expect(near(alt["conventional"]["peak_abs_e"][0], 0.0277, 0.01),
           f"{IWP_PULSE_0P1S}: conventional peak {alt['conventional']['peak_abs_e'][0]}, documented 0.0277")
    for f in ["README.md", "tables.json", "fig1.png", "fig2.png", "fig5.png", "figures.gp",
              "traces/paper_iwp/1_20__pulse.csv"]:
        path = os.path.join(out, f)
        expect(os.path.isfile(path) and os.path.getsize(path) > 0, f"report lacks {f}")
    for f in ["fig1.png", "fig2.png", "fig5.png"]:
        with open(os.path.join(out, f), "rb") as fh:
            expect(fh.read(8) == b"\x89PNG\r\n\x1a\n", f"{f} is not a PNG")
    with open(os.path.join(out, "tables.json")) as fh:
        expect(json.load(fh) == j, "tables.json differs from --json")
    leftovers = [n for n in os.listdir(WORK) if n.startswith("report.")]
    expect(not leftovers, f"staging folders left behind: {leftovers}")


def check_reproduce_text():
    p = run("reproduce", "--no-write")
    expect_progress(p)
    contains(p, "Table 1", "Table 3", "Fig. 5", "Remark 2", "diag(1,100)", "[1,50]", "paper", "ours", "diff")


def check_reproduce_atomic():
    keep = os.path.join(WORK, "keep")
    subprocess.run(["rm", "-rf", keep])
    os.makedirs(keep)
    write("keep/marker", "previous report")
    bad = os.path.join(WORK, "badscen")
    os.makedirs(bad, exist_ok=True)
    iwp = open(os.path.join(SOURCE, IWP)).read()
    write("badscen/paper_case_study.toml", open(os.path.join(SOURCE, CASE_STUDY)).read())
    bad_iwp = iwp.replace("t1 = 1.527}", "t1 = 1.00001}")  # a pulse narrower than h
    expect(bad_iwp != iwp, "paper_iwp.toml's pulse is not t1 = 1.527: update the bad copy")
    write("badscen/paper_iwp.toml", bad_iwp)
    p = run("reproduce", "--out", keep, "--scenarios", bad)
    expect_bad_input_progress(p, "pulse")
    expect(sorted(os.listdir(keep)) == ["marker"], f"the old report was touched: {os.listdir(keep)}")
    leftovers = [n for n in os.listdir(WORK) if n.startswith("keep.")]
    expect(not leftovers, f"staging folders left behind: {leftovers}")
    p = run("reproduce", "--out", os.path.join(WORK, "no", "such", "dir"))
    expect_bad_input(p, "does not exist")


if __name__ == "__main__":
    cli_support.main(globals())
