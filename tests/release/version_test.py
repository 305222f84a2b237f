#!/usr/bin/python3
"""Release.VersionAgrees: every place adrc states its version states the one of
CMakeLists.txt's project(adrc VERSION ...), which CMake passed as --version.

usage: version_test.py --version V --source DIR --adrc EXE
                       [--zip ZIP] [--man-dir DIR] [--python-dir DIR]

The places, each failure naming it:
- the project() line of CMakeLists.txt (CMake's PROJECT_VERSION: a stale
  build tree shows here);
- pyproject.toml declares the version dynamic (no second copy), and the
  metadata pip builds (setuptools' PEP 517 hook, as `pip install .` calls it;
  setup.py reads the project() line) has Version: V;
- `adrc --version` prints "adrc V";
- Python: adrc.__version__ and `python3 -m adrc --version` (with --python-dir);
- the Arduino zip's library.properties and library.json, and the generated
  example gains headers' "Generator: adrc V" (with --zip);
- the man pages' .TH (with --man-dir);
- the JSON outputs: "adrc_version" at the top of design, analyze, run,
  reproduce, pareto, tune and robust --json, and in the meta of the result
  tables (sweep --json, merge --json, robust --table, tune --history).
"""
import argparse
import json
import os
import pathlib
import re
import subprocess
import sys
import tempfile
import tomllib
import zipfile

problems = []


def fail(msg):
    problems.append(msg)


def same(where, got, want):
    print(f"{where}: {got}")
    if got != want:
        fail(f"{where}: {got!r}, not the project's {want!r}")


def run(*args, cwd=None, env=None):
    p = subprocess.run(list(map(str, args)), cwd=cwd, env=env, capture_output=True, text=True, timeout=300)
    if p.returncode != 0:
        fail(f"{' '.join(map(str, args))}: exit {p.returncode}: {p.stderr.strip()[:400]}")
    return p.stdout


def zip_versions(path, version):
    with zipfile.ZipFile(path) as z:
        lines = z.read("adrc/library.properties").decode().splitlines()
        props = dict(line.split("=", 1) for line in lines if "=" in line)
        same("Arduino zip library.properties version", props.get("version"), version)
        same("Arduino zip library.json version", json.loads(z.read("adrc/library.json")).get("version"), version)
        for n in sorted(n for n in z.namelist() if n.endswith("_gains.h")):
            g = re.search(r"Generator: adrc (\S+)", z.read(n).decode())
            same(f"Arduino zip {n} Generator", g.group(1) if g else None, version)


def json_outputs(adrc, src, tmp, version):
    cs, sel = "scenarios/paper_case_study.toml", ["--case", "diag(1,10)", "--disturbance", "sin"]
    vary = ["--vary", "lq.R[0][0]=10..100:3"]
    t = {k: tmp / f"{k}.json" for k in ["sweep", "merge", "robust_table", "tune_history"]}
    reports = {
        "design --json": run(adrc, "design", cs, "--json", cwd=src),
        "analyze --json": run(adrc, "analyze", cs, "--json", cwd=src),
        "run --json": run(adrc, "run", cs, "--json", cwd=src),
        "reproduce --json": run(adrc, "reproduce", "--json", "--no-write", "--no-figures", cwd=src),
    }
    run(adrc, "sweep", cs, *sel, *vary, "--json", t["sweep"], cwd=src)
    run(adrc, "merge", t["sweep"], "--json", t["merge"], cwd=src)
    reports["pareto --json"] = run(adrc, "pareto", t["sweep"], "--minimize", "iae,int_u2", "--json", cwd=src)
    reports["tune --json"] = run(adrc, "tune", cs, *sel, "--minimize", "iae", "--vary", "lq.R[0][0]=10..100",
                                 "--global-evals", "4", "--local-evals", "2", "--history", t["tune_history"],
                                 "--json", cwd=src)
    reports["robust --json"] = run(adrc, "robust", "scenarios/examples/robust_case_study.toml", "--samples", "4",
                                   "-q", "--table", t["robust_table"], "--json", cwd=src)
    for what, text in reports.items():
        try:
            same(f"adrc {what}: adrc_version", json.loads(text).get("adrc_version") if text else None, version)
        except json.JSONDecodeError as e:
            fail(f"adrc {what}: not JSON ({e})")
    for what, path in t.items():
        meta = json.loads(path.read_text()).get("meta", {}) if path.is_file() else {}
        same(f"{what.replace('_', ' ')} table: meta.adrc_version", meta.get("adrc_version"), version)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    for a in ["--version", "--source", "--adrc"]:
        ap.add_argument(a, required=True)
    ap.add_argument("--zip")
    ap.add_argument("--man-dir")
    ap.add_argument("--python-dir")
    o = ap.parse_args()
    v, src = o.version, pathlib.Path(o.source)

    m = re.search(r"^project\(\s*adrc\s+VERSION\s+(\S+?)[\s)]", (src / "CMakeLists.txt").read_text(), re.MULTILINE)
    same("CMakeLists.txt project(adrc VERSION ...)", m.group(1) if m else None, v)

    project = tomllib.loads((src / "pyproject.toml").read_text())["project"]
    if "version" in project:
        fail(f"pyproject.toml: a static version = {project['version']!r} (it must be dynamic, read by setup.py)")
    if "version" not in project.get("dynamic", []):
        fail("pyproject.toml: [project] dynamic does not list \"version\"")
    with tempfile.TemporaryDirectory() as tmp:
        code = ("import sys; from setuptools import build_meta as b; "
                "print(b.prepare_metadata_for_build_wheel(sys.argv[1]))")
        out = run(sys.executable, "-c", code, tmp, cwd=src).strip().splitlines()
        meta = pathlib.Path(tmp) / (out[-1] if out else "none") / "METADATA"
        got = re.search(r"^Version: (\S+)", meta.read_text(), re.MULTILINE) if meta.is_file() else None
        same("pip metadata (setup.py) Version", got.group(1) if got else None, v)

    same("adrc --version", run(o.adrc, "--version").strip(), f"adrc {v}")
    if o.python_dir:
        env = dict(os.environ, PYTHONPATH=o.python_dir)
        same("python: adrc.__version__", run(sys.executable, "-c", "import adrc; print(adrc.__version__)",
                                              env=env).strip(), v)
        same("python3 -m adrc --version", run(sys.executable, "-m", "adrc", "--version", env=env).strip(),
             f"adrc {v}")
    else:
        print("note: no --python-dir (the Python module is not built): adrc.__version__ not checked")

    for opt, what in [("zip", "the Arduino zip"), ("man_dir", "the man pages")]:
        if not getattr(o, opt):
            print(f"note: no --{opt.replace('_', '-')}: {what} not checked (not built in this configuration)")
    if o.zip:
        zip_versions(o.zip, v)

    if o.man_dir:
        for page in sorted(pathlib.Path(o.man_dir).glob("*.1")):
            th = re.search(r'^\.TH .*"\S+ (\S+)" "[^"]*"\s*$', page.read_text(), re.MULTILINE)
            same(f"man page {page.name} .TH", th.group(1) if th else None, v)

    with tempfile.TemporaryDirectory() as tmp:
        json_outputs(o.adrc, src, pathlib.Path(tmp), v)

    if problems:
        print("\n".join(f"FAIL: {p}" for p in problems))
        sys.exit(1)
    print(f"every place says {v}")


if __name__ == "__main__":
    main()
