"""The package around the bindings: plots, `python3 -m adrc reproduce` against
the CLI, docstrings."""

import inspect
import json
import os
import re
import subprocess
import sys

import numpy as np
import pytest

import adrc
import adrc.plot


@pytest.fixture(scope="module")
def run(scenarios):
    return adrc.run_scenario(scenarios / "paper_case_study.toml")


def test_response_and_compare_figures(run, tmp_path):
    r = run.cell("diag(1,10)", "pulse")
    fig = adrc.plot.response(r)
    assert len(fig.axes) == 3
    np.testing.assert_array_equal(fig.axes[0].lines[0].get_ydata(), r.y[:, 0])
    fig.savefig(tmp_path / "response.png")
    pulse = [run.cell(g, "pulse") for g in run.gammas]
    fig = adrc.plot.compare(pulse)
    assert len(fig.axes) == 2 and len(fig.axes[0].get_lines()) == len(pulse) + 1  # + the zero line
    assert fig.axes[0].get_legend().get_texts()[0].get_text().startswith("conventional")
    fig.savefig(tmp_path / "compare.png")
    assert (tmp_path / "compare.png").stat().st_size > 10_000
    with pytest.raises(ValueError, match="trace"):
        adrc.plot.response(adrc.run_scenario(run_scenario_path(), record=False).results[0])
    with pytest.raises(TypeError):
        adrc.plot.response(42)


def run_scenario_path():
    from conftest import SCENARIOS
    return SCENARIOS / "paper_case_study.toml"


def test_python_m_adrc_reproduce_equals_cli(cli, tmp_path):
    env = dict(os.environ)
    args = ["reproduce", "--json", "--no-write"]
    py = subprocess.run([sys.executable, "-m", "adrc"] + args, capture_output=True, text=True, env=env)
    c = subprocess.run([cli] + args, capture_output=True, text=True)
    assert py.returncode == c.returncode == 0, py.stderr
    assert py.stdout == c.stdout
    # The same progress lines; the simulations run in parallel, so in any order
    # of completion (the [k/11] counter goes with whichever finishes k-th).
    def progress(err):
        return sorted(re.sub(r"^adrc: \[\d+/", "adrc: [", line) for line in err.splitlines())
    assert progress(py.stderr) == progress(c.stderr)
    assert "table1" in json.loads(py.stdout)
    # The text form with a report folder (no figures: gnuplot is optional).
    outp, outc = tmp_path / "py", tmp_path / "cli"
    py = subprocess.run([sys.executable, "-m", "adrc", "reproduce", "--no-figures", "--out", str(outp)],
                        capture_output=True, text=True, env=env)
    c = subprocess.run([cli, "reproduce", "--no-figures", "--out", str(outc)], capture_output=True, text=True)
    assert py.returncode == c.returncode == 0, py.stderr
    assert py.stdout.replace(str(outp), "OUT") == c.stdout.replace(str(outc), "OUT")
    assert (outp / "tables.json").read_text() == (outc / "tables.json").read_text()
    # Bad input: the same message and exit code.
    py = subprocess.run([sys.executable, "-m", "adrc", "reproduce", "--no-write", "--scenarios",
                         str(tmp_path / "none")], capture_output=True, text=True, env=env)
    c = subprocess.run([cli, "reproduce", "--no-write", "--scenarios", str(tmp_path / "none")],
                       capture_output=True, text=True)
    assert py.returncode == c.returncode == 2
    assert py.stderr.splitlines()[-1] == c.stderr.splitlines()[-1]


def test_reproduce_api():
    r = adrc.reproduce()
    assert set(r.json) >= {"table1", "table3"}
    assert len(r.case_study.results) == 8 and len(r.iwp.results) == 3
    # The same C++ runs as run_scenario: the same metrics, bit for bit.
    run = adrc.run_scenario(run_scenario_path(), record=False)
    np.testing.assert_array_equal(r.case_study.table("iae"), run.table("iae"))
    assert "Table 1" in r.text


PUBLIC_FUNCTIONS = ["care", "dare", "lqr", "dlqr", "place", "acker", "ctrb", "obsv", "c2d",
                    "bandwidth_poles", "plant_model", "case_study_model", "iwp_model", "design",
                    "simulate", "load_scenario", "parse_scenario", "run_scenario", "reproduce", "plants",
                    "equations", "callable_plant"]


@pytest.mark.parametrize("name", PUBLIC_FUNCTIONS)
def test_numpydoc_docstrings(name):
    doc = inspect.getdoc(getattr(adrc, name))
    assert doc and "Returns\n-------" in doc, name
    if inspect.signature(getattr(adrc, name)).parameters:
        assert "Parameters\n----------" in doc, name


def test_classes_documented():
    assert "Parameters\n----------" in adrc.Controller.__doc__
    assert "Attributes\n----------" in inspect.getdoc(adrc.Result)
    for f in (adrc.plot.response, adrc.plot.compare):
        assert "Returns\n-------" in inspect.getdoc(f)
    assert adrc.__version__
    assert adrc.DesignError.__module__ == "adrc"


def test_example_script_runs(repo, tmp_path):
    out = tmp_path / "fig.png"
    p = subprocess.run([sys.executable, str(repo / "examples" / "python" / "case_study.py"), str(out)],
                       capture_output=True, text=True, cwd=tmp_path)
    assert p.returncode == 0, p.stderr
    assert out.stat().st_size > 10_000
    assert p.stdout.count("IAE") == 4
