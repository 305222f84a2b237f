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
