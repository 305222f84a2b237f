#!/usr/bin/env python3
"""CLI checks of `adrc`, one per CTest test (tests/cli/CMakeLists.txt).

usage: cli_test.py ADRC SOURCE_DIR WORK_DIR CHECK PROJECT_VERSION

The binary runs in SOURCE_DIR, on the paths the README uses
(scenarios/paper_case_study.toml). Exit status 0 = check passed.
"""
import json
import math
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


# ---------------------------------------------------------------- run / reproduce

PAPER_T1 = {
    "sin": {"conventional": 1.845e-02, "diag(1,1)": 1.592e-02, "diag(1,10)": 6.447e-03, "diag(1,100)": 9.459e-04},
    "pulse": {"conventional": 1.567e-03, "diag(1,1)": 1.285e-03, "diag(1,10)": 4.342e-04, "diag(1,100)": 4.468e-05},
}
PAPER_T3 = {"conventional": 0.02755, "[1,20]": 0.01244, "[1,50]": 0.007699}
# Fig. 5: "about 0.055 for conventional ADRC but 0.03 and 0.015 for the proposed method".
PAPER_FIG5 = {"conventional": 0.055, "[1,20]": 0.03, "[1,50]": 0.015}
IWP_PULSE_0P1S = "scenarios/examples/paper_iwp_pulse_0p1s.toml"


def expect_progress(p):
    expect(p.returncode == 0, f"exit code {p.returncode}, expected 0")
    lines = [l for l in p.stderr.splitlines() if l]
    expect(all(l.startswith("adrc: [") or l.endswith("simulations done") for l in lines),
           f"stderr must hold only progress lines, got {p.stderr[:400]!r}")


def check_run_json():
    p = run("run", CASE_STUDY, "--json")
    expect_progress(p)
    j = load_json(p)
    cases = {(c["Gamma"], c["disturbance"]): c for c in j["cases"]}
    expect(len(cases) == 8, f"expected 4 Gamma x 2 disturbances, got {sorted(cases)}")
    # Published values (Table 1, sin column): within 5% (15% for diag(1,100)), the
    # agreement the simulation issue expects of a faithful reproduction.
    for g, ref in PAPER_T1["sin"].items():
        tol = 0.15 if g == "diag(1,100)" else 0.05
        iae = cases[(g, "sin")]["iae"][0]
        expect(near(iae, ref, tol), f"sin IAE {g}: {iae} vs paper {ref} (rtol {tol})")
    for c in j["cases"]:
        expect(c["max_abs_u"][0] <= 10.0, f"|u| <= 10 violated: {c['max_abs_u']}")
        expect(c["steps"] >= 100000, f"expected >= T/h = 1e5 steps, got {c['steps']}")


def check_run_text():
    p = run("run", IWP)
    expect_progress(p)
    contains(p, "paper_iwp", "sampled at Ts = 0.001 s", "conventional", "[1,20]", "[1,50]", "IAE")


def check_run_csv():
    out = os.path.join(WORK, "csv")
    subprocess.run(["rm", "-rf", out])
    p = run("run", CASE_STUDY, "--csv", out)
    expect_progress(p)
    path = os.path.join(out, "traces", "paper_case_study", "diag_1_10__pulse.csv")
    expect(os.path.isfile(path), f"missing {path}")
    if os.path.isfile(path):
        with open(path) as f:
            rows = f.read().splitlines()
        expect(rows[0] == "t,y,e,ehat1,ehat2,ehat3,u,d,saturated", f"header {rows[0]!r}")
        # record_every = 10 at h = 1e-4: t = 0, 1 ms, ..., 10 s, plus the pulse edges are
        # grid points of the regular grid (0.1 and 0.5 are multiples of 1 ms).
        expect(len(rows) == 1 + 10001, f"expected 10001 data rows, got {len(rows) - 1}")
        last = rows[-1].split(",")
        expect(float(last[0]) == 10.0, f"last t {last[0]}")
        d = {float(r.split(",")[0]): float(r.split(",")[7]) for r in rows[1:]}
        expect(d.get(0.1) == 1.0 and d.get(0.499) == 1.0 and d.get(0.5) == 0.0 and d.get(0.099) == 0.0,
               "d must be the pulse 1 on [0.1, 0.5)")


def check_run_errors():
    base = open(os.path.join(SOURCE, CASE_STUDY)).read()
    no_sim = base.split("[simulation]")[0]
    expect_bad_input(run("run", write("nosim.toml", no_sim)), "no [simulation] table")
    wide = base.replace("h = 1e-4", "h = 0.5")
    expect_bad_input(run("run", write("wide.toml", wide)), "[[simulation.disturbance]] 1 terms",
                     "larger than the pulse width", "h = 0.5")
    x0 = base.replace("record_every = 10 ", "x0 = [0.0, 0.0, 0.0]\nrecord_every = 10 ")
    expect_bad_input(run("run", write("x0.toml", x0)), "[simulation] x0", "expected 2 entries", "line")
    # A state beyond divergence_bound must stop the run with a message naming the
    # time, never print a table; the ESO's e^3 tracks d = 2 sin t, beyond 1e-3 at once.
    tight = base.replace("record_every = 10 ", "divergence_bound = 1e-3\nrecord_every = 10 ")
    p = run("run", write("tight.toml", tight))
    expect_bad_input_progress(p, "diverged at t =", "bound 0.001")
    sampled = open(os.path.join(SOURCE, "scenarios/paper_case_study_sampled.toml")).read()
    expect_bad_input(run("run", write("ts.toml", sampled.replace("h = 1e-4", "h = 3e-4"))),
                     "integer multiple of h")


def expect_bad_input_progress(p, *in_stderr):
    expect(p.returncode == 2, f"exit code {p.returncode}, expected 2 (bad input)")
    expect(p.stdout == "", f"stdout must be empty on error, got {p.stdout[:200]!r}")
    expect("adrc: error: " in p.stderr, f"stderr lacks 'adrc: error: ': {p.stderr!r}")
    for s in in_stderr:
        expect(s in p.stderr, f"stderr lacks {s!r}")


def check_reproduce():
    out = os.path.join(WORK, "report")
    subprocess.run(["rm", "-rf", out])
    p = run("reproduce", "--json", "--out", out)
    expect_progress(p)
    j = load_json(p)
    expect(sorted(j) == ["table1", "table3"], f"top-level keys {sorted(j)}")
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


def check_plants():
    # `adrc plants` is the registry; docs/scenarios.md holds its output between
    # the markers, so a new plant file must also regenerate the docs.
    p = run("plants")
    expect_ok(p)
    with open(os.path.join(SOURCE, "docs", "scenarios.md"), encoding="utf-8") as f:
        doc = f.read()
    begin, end = "<!-- plants:begin -->\n", "<!-- plants:end -->"
    expect(begin in doc and end in doc, "docs/scenarios.md lacks the plants markers")
    section = doc[doc.index(begin) + len(begin):doc.index(end)]
    expect(section == p.stdout, "docs/scenarios.md's plant section differs from `adrc plants`; "
                                "regenerate it (docs/plants.md)")
    p = run("plants", "--json")
    expect_ok(p)
    plants = json.loads(p.stdout)
    names = [q["name"] for q in plants]
    expect(names == sorted(names) and {"case_study", "iwp"} <= set(names), f"plant names {names}")
    for q in plants:
        for key in ("parameters", "states", "inputs", "outputs", "disturbances", "measured"):
            expect(key in q, f"{q['name']}: no {key}")
        expect(len(q["outputs"]) >= 1 and len(q["inputs"]) >= 1, f"{q['name']}: channels")
        expect(f"### `{q['name']}`" in section, f"{q['name']} missing from the docs")


def check_examples():
    # Every scenario of scenarios/examples/ designs and runs: a table row per
    # Gamma case and disturbance case.
    folder = os.path.join(SOURCE, "scenarios", "examples")
    files = sorted(f for f in os.listdir(folder) if f.endswith(".toml"))
    expect(len(files) >= 3, f"scenarios/examples/ has {len(files)} scenarios")
    for f in files:
        path = os.path.join("scenarios", "examples", f)
        p = run("design", path)
        expect_ok(p)
        p = run("run", path, "--json")
        expect_progress(p)
        cases = load_json(p)["cases"]
        expect(len(cases) >= 1, f"{f}: no cases")
        for c in cases:
            expect(all(v >= 0 for v in c["iae"]) and c["iae"][0] > 0, f"{f}: IAE {c['iae']}")
    # --out: traces and one PNG per disturbance case, written atomically.
    out = os.path.join(WORK, "examples-out")
    if os.path.exists(out):
        import shutil
        shutil.rmtree(out)
    p = run("run", os.path.join("scenarios", "examples", files[0]), "--out", out)
    expect_progress(p)
    pngs = [n for n in os.listdir(out) if n.endswith(".png")] if os.path.isdir(out) else []
    expect(len(pngs) >= 1, f"--out wrote no figure: {os.listdir(out) if os.path.isdir(out) else 'no folder'}")
    for n in pngs:
        with open(os.path.join(out, n), "rb") as fh:
            expect(fh.read(8) == b"\x89PNG\r\n\x1a\n", f"{n} is not a PNG")


def check_web_case_study_step():
    # scenarios/examples/web_case_study.toml (the web tuner's default) is the
    # sampled case study with RK4 at h = Ts = 1 ms instead of 0.1 ms: every
    # IAE within 1e-6 relative of the h = 0.1 ms file's (measured 1.8e-7, the
    # pulse at diag(1,10)), and the rest of the report the same.
    fast = load_json(run("run", "scenarios/examples/web_case_study.toml", "--json"))["cases"]
    fine = load_json(run("run", "scenarios/paper_case_study_sampled.toml", "--json"))["cases"]
    expect(len(fast) == len(fine) == 8, f"{len(fast)} and {len(fine)} cases")
    for a, b in zip(fast, fine):
        expect((a["Gamma"], a["disturbance"]) == (b["Gamma"], b["disturbance"]), f"{a['Gamma']} vs {b['Gamma']}")
        rel = abs(a["iae"][0] / b["iae"][0] - 1)
        expect(rel <= 1e-6, f"{a['Gamma']}, {a['disturbance']}: IAE {a['iae'][0]} vs {b['iae'][0]} (rel {rel:.2e})")
        expect(a["slowest_rate"] == b["slowest_rate"], f"{a['Gamma']}: the same design")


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
    expect_bad_input(run("sweep", f, "--vary", "lq.R[0][0]=1,2", "--combine", "diagonal"), "--combine")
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


def check_gnu_parallel_robust():
    # tools/sweep_parallel.sh with ADRC_STUDY=robust: adrc robust's shards under
    # GNU parallel, merged, equal the unsharded table. Skipped (77) without parallel.
    import shutil
    if not shutil.which("parallel"):
        print("GNU parallel not installed: skipped")
        sys.exit(77)
    f = fast_case_study(UNCERTAIN_GAIN)
    opts = ["--case", "diag(1,10)", "--disturbance", "pulse"]
    whole = os.path.join(WORK, "par_robust_whole.json")
    expect_ok(run("robust", f, *opts, "-q", "--table", whole))
    out = os.path.join(WORK, "par_robust")
    subprocess.run(["rm", "-rf", out])
    p = subprocess.run(["sh", os.path.join(SOURCE, "tools", "sweep_parallel.sh"), ADRC, "3", "2", out, f, *opts],
                       cwd=SOURCE, capture_output=True, text=True, timeout=300, env={**os.environ, "ADRC_STUDY": "robust"})
    print(p.stdout[-2000:], p.stderr[-2000:])
    expect(p.returncode == 0, f"sweep_parallel.sh exit {p.returncode}")
    merged = os.path.join(out, "merged.json")
    expect(os.path.exists(merged) and open(merged, "rb").read() == open(whole, "rb").read(),
           "the merged robust table is not the unsharded one")


UNCERTAIN_GAIN = """
[uncertainty]
samples = 16
method = "lhs"
seed = 5
[[uncertainty.parameter]]
key = "simulation.plant.b"
uniform = [8.0, 13.0]
"""


def percentile(sorted_values, q):
    """numpy.percentile's default (linear), written out: an independent check of the report's."""
    at = q * (len(sorted_values) - 1)
    k = int(math.floor(at))
    if k + 1 >= len(sorted_values):
        return sorted_values[k]
    return sorted_values[k] + (sorted_values[k + 1] - sorted_values[k]) * (at - k)


def check_robust():
    # adrc robust: the text and JSON reports, the statistics recomputed here
    # from the --csv table, and --worst-case at the box's edge (IAE falls as
    # the true gain b rises: docs/robustness.md).
    f = fast_case_study(UNCERTAIN_GAIN)
    base = ["robust", f, "--case", "diag(1,10)", "--disturbance", "sin", "-q"]
    csv_path = os.path.join(WORK, "robust.csv")
    p = run(*base, "--csv", csv_path)
    expect_ok(p)
    contains(p, "16 samples (lhs, seed 5)", "case \"diag(1,10)\", disturbance \"sin\"", "P(unstable) = 0",
             "P(diverged) = 0", "simulation.plant.b (-1.00)", "wrote " + csv_path)
    p = run(*base, "--json")
    expect_ok(p)
    j = json.loads(p.stdout)
    expect(j["samples"] == 16 and j["method"] == "lhs" and j["seed"] == 5, f"meta {j['samples']} {j['method']}")
    expect(len(j["cases"]) == 1, f"{len(j['cases'])} groups")
    rows = read_csv_rows(csv_path)
    expect(len(rows) == 16, f"{len(rows)} rows")
    iae = sorted(float(r["iae"]) for r in rows)
    st = j["cases"][0]["columns"]["iae"]
    # the mean of 16 numbers: a few roundings; the percentiles: one interpolation
    expect(near(st["mean"], sum(iae) / 16, 1e-14), f"mean {st['mean']} vs {sum(iae) / 16}")
    for key, q in (("p5", 0.05), ("p50", 0.5), ("p95", 0.95)):
        expect(near(st[key], percentile(iae, q), 1e-14), f"{key} {st[key]} vs {percentile(iae, q)}")
    expect(st["worst"] == iae[-1], f"worst {st['worst']} vs {iae[-1]}")
    worst_row = rows[int(st["worst_sample"])]
    expect(float(worst_row["iae"]) == iae[-1], "worst_sample does not attain the worst")
    expect(float(worst_row["simulation.plant.b"]) == min(float(r["simulation.plant.b"]) for r in rows),
           "the worst IAE is not at the least gain")
    p = run(*base, "--worst-case", "iae", "--json")
    expect_ok(p)
    w = json.loads(p.stdout)["worst_case"]
    expect(abs(w["parameters"]["simulation.plant.b"] - 8.0) < 5e-3, f"worst case at b = {w['parameters']}")
    expect(w["monte_carlo"]["worse_by"] >= 0, f"worse_by {w['monte_carlo']}")
    # --out: an ECDF and a scatter per --metrics column and disturbance case, and the table
    out = os.path.join(WORK, "robust-out")
    p = run("robust", f, "--metrics", "iae,disk_margin", "-q", "--out", out)
    expect_ok(p)
    names = sorted(os.listdir(out)) if os.path.isdir(out) else []
    want = sorted([f"{m}_{d}_{k}.png" for m in ("iae", "disk_margin") for d in ("sin", "pulse")
                   for k in ("ecdf", "scatter")] + ["robust_figures.gp", "samples.csv"])
    expect(names == want, f"--out wrote {names}")
    for n in names:
        if n.endswith(".png"):
            with open(os.path.join(out, n), "rb") as fh:
                expect(fh.read(8) == b"\x89PNG\r\n\x1a\n", f"{n} is not a PNG")
    p = run("robust", f, "--case", "diag(1,10)", "-q", "--worst-case", "disk_margin", "--no-simulation")
    expect_ok(p)
    contains(p, "worst case of disk_margin (smallest)", "simulation.plant.b = 13")


def check_robust_shards():
    # adrc robust --shard K/N --table, adrc merge, adrc robust --from: the
    # merged table is the unsharded one byte for byte, and so is the report.
    f = fast_case_study(UNCERTAIN_GAIN)
    base = ["robust", f, "--case", "conventional", "--disturbance", "pulse", "-q"]
    whole = os.path.join(WORK, "robust_whole.json")
    p = run(*base, "--table", whole)
    expect_ok(p)
    report = p.stdout.replace("wrote " + whole + "\n", "")
    parts = []
    for k in range(3):
        part = os.path.join(WORK, f"robust_shard{k}.json")
        expect_ok(run(*base, "--shard", f"{k}/3", "--table", part))
        parts.append(part)
    merged = os.path.join(WORK, "robust_merged.json")
    expect_ok(run("merge", parts[2], parts[0], parts[1], "--json", merged))
    expect(open(merged, "rb").read() == open(whole, "rb").read(), "the merged table is not the whole one")
    p = run(*base, "--from", merged)
    expect_ok(p)
    expect(p.stdout == report, "the report from the merged table differs")
    # another seed's shard is refused, naming the seed
    other = os.path.join(WORK, "robust_other.json")
    expect_ok(run(*base, "--seed", "6", "--shard", "1/3", "--table", other))
    expect_bad_input(run("merge", parts[0], other, parts[2], "--json", "-"), "\"seed\" differs")
    expect_bad_input(run("merge", parts[0], parts[2], "--json", "-"), "are in no table")


def check_robust_errors():
    def variant(extra, name):  # fast_case_study writes one file per check
        path = os.path.join(WORK, name)
        os.replace(fast_case_study(extra), path)
        return path

    f = variant(UNCERTAIN_GAIN, "robust_errors.toml")
    expect_bad_input(run("robust", variant("", "robust_none.toml"), "-q"), "no [uncertainty] table")
    lq = variant(UNCERTAIN_GAIN.replace("simulation.plant.b", "lq.R[0][0]").replace("uniform = [8.0, 13.0]",
                                                                                           "relative = 0.2"), "robust_lq.toml")
    expect_bad_input(run("robust", lq, "-q"), "\"lq.R[0][0]\" is in [lq]")
    expect_bad_input(run("robust", f, "--method", "halton", "-q"), "--method \"halton\"")
    expect_bad_input(run("robust", f, "--shard", "3/3", "-q"), "expected 0 <= K < N = 3")
    expect_bad_input(run("robust", f, "--samples", "0", "-q"), "--samples")
    expect_bad_input(run("robust", f, "--from", os.path.join(WORK, "none.json"), "-q"), "none.json")
    expect_bad_input(run("robust", f, "--metrics", "iae,bogus", "-q", "--case", "g"), "--case \"g\": no such Gamma case")
    expect_bad_input(run("robust", f, "--worst-case", "iae", "-q", "--no-simulation"), "4 Gamma cases")
    # --worst-case is checked before the Monte Carlo runs, and no table is left behind
    table = os.path.join(WORK, "robust_errors_table.csv")
    expect_bad_input(run("robust", f, "--worst-case", "iaee", "--case", "conventional", "--disturbance", "sin",
                         "--csv", table, "-q"), "\"iaee\" is not a numeric column")
    expect(not os.path.exists(table), "a refused --worst-case left the table behind")
    # --from: a table of another Monte Carlo (another seed) is refused, naming the field
    other = os.path.join(WORK, "robust_other_seed.json")
    p = run("robust", f, "--seed", "6", "--no-simulation", "--case", "conventional", "--table", other, "-q")
    expect(p.returncode == 0, p.stderr[-300:])
    expect_bad_input(run("robust", f, "--from", other, "-q"), "the table's seed (6) is not the scenario's (5)")
    bad_T = variant(UNCERTAIN_GAIN.replace("simulation.plant.b", "simulation.T").replace(
        "uniform = [8.0, 13.0]", "uniform = [-2.0, -1.0]"), "robust_bad_T.toml")
    p = run("robust", bad_T, "-q", "--case", "conventional", "--disturbance", "sin")
    expect(p.returncode == 3, f"every sample refused: exit {p.returncode}, expected 3")
    expect("no sample of the Monte Carlo could be evaluated; invalid: 16 rows" in p.stderr, p.stderr[-300:])


CHECKS = {
    "Analyze": check_analyze,
    "AnalyzeOut": check_analyze_out,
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
    "RunJson": check_run_json,
    "RunText": check_run_text,
    "RunCsv": check_run_csv,
    "RunErrors": check_run_errors,
    "Reproduce": check_reproduce,
    "ReproduceText": check_reproduce_text,
    "ReproduceAtomic": check_reproduce_atomic,
    "Plants": check_plants,
    "Examples": check_examples,
    "WebCaseStudyStep": check_web_case_study_step,
    "Sweep": check_sweep,
    "SweepErrors": check_sweep_errors,
    "SweepInterrupt": check_sweep_interrupt,
    "Shards": check_shards,
    "GnuParallel": check_gnu_parallel,
    "Tune": check_tune,
    "TuneErrors": check_tune_errors,
    "Robust": check_robust,
    "RobustShards": check_robust_shards,
    "RobustErrors": check_robust_errors,
    "GnuParallelRobust": check_gnu_parallel_robust,
}

if CHECK not in CHECKS:
    sys.exit(f"unknown check {CHECK!r}; known: {', '.join(CHECKS)}")
CHECKS[CHECK]()
for f in failures:
    print(f"FAILED: {f}", file=sys.stderr)
sys.exit(1 if failures else 0)
