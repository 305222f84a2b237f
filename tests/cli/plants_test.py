#!/usr/bin/env python3
"""`adrc plants`: the builtin plants, as Markdown and JSON.

usage: see cli_support.py."""
import json
import math
import os
import subprocess
import sys

from cli_support import *  # noqa: F401,F403 (run, expect, the paths, ...)
import cli_support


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


if __name__ == "__main__":
    cli_support.main(globals())
