"""Shared fixtures of the Python suite (run by CTest, tests/python/CMakeLists.txt,
with PYTHONPATH pointing at the build tree's package and ADRC_CLI at the CLI)."""

import os
import pathlib

import matplotlib
import pytest

matplotlib.use("Agg")

REPO = pathlib.Path(__file__).resolve().parents[2]
SCENARIOS = REPO / "scenarios"


@pytest.fixture(scope="session")
def repo():
    return REPO


@pytest.fixture(scope="session")
def scenarios():
    return SCENARIOS


@pytest.fixture(scope="session")
def cli():
    """Path of the C++ CLI ``adrc``; tests that compare against it skip without it."""
    path = os.environ.get("ADRC_CLI")
    if not path or not os.path.exists(path):
        pytest.skip("ADRC_CLI not set (CTest sets it to the built adrc)")
    return path


def short_robust_case_study(scenarios, T, samples):
    """scenarios/examples/robust_case_study.toml with T and samples replaced (each exactly once)."""
    import re
    t = (scenarios / "examples" / "robust_case_study.toml").read_text()
    for a, b in (("T = 10.0", f"T = {T}"), ("samples = 1000", f"samples = {samples}")):
        t, n = re.subn(rf"^{re.escape(a)}(?=\s|$)", lambda m: b, t, flags=re.M)
        assert n == 1, a
    return t
