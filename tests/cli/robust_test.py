#!/usr/bin/env python3
"""`adrc robust`: the Monte Carlo report against statistics recomputed here, shards, errors.

usage: see cli_support.py."""
import json
import math
import os
import subprocess
import sys

from cli_support import *  # noqa: F401,F403 (run, expect, the paths, ...)
import cli_support


UNCERTAIN_GAIN = """
[uncertainty]
samples = 16
method = "lhs"
seed = 5
[[uncertainty.parameter]]
key = "simulation.plant.b"
uniform = [8.0, 13.0]
"""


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


if __name__ == "__main__":
    cli_support.main(globals())
