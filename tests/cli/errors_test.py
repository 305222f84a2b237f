#!/usr/bin/env python3
"""Every command's bad input leaves through the tool's one error path: exit 2,
nothing on stdout, one "adrc: error: " message naming the problem; never the
"unexpected" exit 1. The commands are read from `adrc --help`, so a new
command is checked without a line here.

usage: see cli_support.py."""
import os
import re

from cli_support import *  # noqa: F401,F403 (run, expect, write, ...)
import cli_support


def commands():
    p = run("--help")
    expect(p.returncode == 0, f"--help exit code {p.returncode}")
    section = p.stdout.split("Subcommands:", 1)[-1]
    return re.findall(r"^  ([a-z]+)\s", section, re.M)


def expect_refused(p, what):
    expect(p.returncode == 2, f"{what}: exit code {p.returncode}, expected 2 (bad input)")
    expect(p.stdout == "", f"{what}: stdout must be empty on error, got {p.stdout[:200]!r}")
    expect(p.stderr.startswith("adrc: error: "), f"{what}: stderr must start with 'adrc: error: ', got {p.stderr!r}")
    expect("unexpected" not in p.stderr, f"{what}: bad input reported as unexpected: {p.stderr!r}")


def check_every_command_refuses_bad_input():
    names = commands()
    expect(len(names) >= 10, f"--help lists {names}")
    garbage = write("garbage.toml", "\x00\xff = [[[\n")
    no_file = os.path.join(WORK, "no_such_file.toml")
    empty_dir = os.path.join(WORK, "empty_dir")
    os.makedirs(empty_dir, exist_ok=True)
    for name in names:
        expect_refused(run(name, "--no-such-option"), f"adrc {name} --no-such-option")
        # A missing and a malformed input: the positional for the commands that
        # take one, an option for those that do not.
        if name == "plants":
            expect_refused(run(name, no_file), f"adrc {name} FILE (takes none)")
            continue
        if name == "reproduce":
            expect_refused(run(name, "--no-write", "--no-figures", "--scenarios", empty_dir),
                           f"adrc {name} --scenarios EMPTY")
            continue
        extra = ["--minimize", "iae,int_u2"] if name == "pareto" else (
            ["--minimize", "iae", "--vary", "lq.R[0][0]=1..10"] if name == "tune" else [])
        for path, what in ((no_file, "a missing file"), (garbage, "a malformed file")):
            expect_refused(run(name, path, *extra), f"adrc {name} on {what}")


if __name__ == "__main__":
    cli_support.main(globals())
