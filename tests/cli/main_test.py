#!/usr/bin/env python3
"""The tool itself: usage errors, --help, --version.

usage: see cli_support.py."""
import json
import math
import os
import subprocess
import sys

from cli_support import *  # noqa: F401,F403 (run, expect, the paths, ...)
import cli_support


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


if __name__ == "__main__":
    cli_support.main(globals())
