"""adrc.tune: the best point of a box of scenario numbers, as ``adrc tune``.

Independent values: the best feasible point of a 25 x 25 grid over the same
box (adrc.sweep), the tuned scenario run again on its own, and the CLI's own
``--json``, ``--out`` and ``--history`` of the same problem.
"""
import json
import subprocess

import numpy as np
import pytest

import adrc

GAMMA22 = "compensator.Gamma[diag(1,10)].value[1][1]"
R = "lq.R[0][0]"
CASE = dict(case="diag(1,10)", disturbance="sin")


@pytest.fixture(scope="module")
def scenario_file(scenarios, tmp_path_factory):
    """The case study with h = 1e-3 and T = 2 (fast)."""
    text = (scenarios / "paper_case_study.toml").read_text()
    text = text.replace("h = 1e-4", "h = 1e-3").replace("T = 10.0", "T = 2.0")
    path = tmp_path_factory.mktemp("tune") / "cs.toml"
    path.write_text(text)
    return path


@pytest.fixture(scope="module")
def tuned(scenario_file):
    return adrc.tune(scenario_file, {GAMMA22: (0, 100), R: (1, 1000, "log")}, minimize="iae",
                     subject_to="disk_margin >= 1.0", **CASE)


def test_at_least_as_good_as_a_grid(scenario_file, tuned):
    grid = adrc.sweep(scenario_file, {GAMMA22: np.linspace(0, 100, 25), R: np.logspace(0, 3, 25)}, **CASE)
    feasible = grid.ok() & (grid["disk_margin"] >= 1.0)
    best = grid["iae"][feasible].min()
    assert tuned.feasible
    assert tuned.objective <= best * 1.01
    assert tuned.evaluations["total"] < len(grid)
    assert tuned.row["disk_margin"] >= 1.0 and tuned.row["iae"] == tuned.objective
    assert tuned.row[GAMMA22] == tuned.x[GAMMA22] and tuned.row[R] == tuned.x[R]
    assert 0 <= tuned.x[GAMMA22] <= 100 and 1 <= tuned.x[R] <= 1000
    e = tuned.evaluations
    assert e["total"] == e["global"] + e["local"] == len(tuned.history) and e["failed"] == 0
    assert tuned.objective_column == "iae" and tuned.sense == "minimize"
    assert tuned.stop["local"].startswith("COBYLA: ")
    assert tuned.variables == [(GAMMA22, 0.0, 100.0, False), (R, 1.0, 1000.0, True)]


def test_the_tuned_scenario_reproduces_the_objective(tuned, tmp_path):
    path = tmp_path / "tuned.toml"
    assert tuned.write(path) == tuned.tuned_toml == path.read_text()
    again = adrc.sweep(path, **CASE)
    assert len(again) == 1 and again["iae"][0] == tuned.objective
    assert again["disk_margin"][0] == tuned.row["disk_margin"]


def test_to_dict_is_the_cli_json(scenario_file, tuned, cli, tmp_path):
    out, hist = tmp_path / "cli.toml", tmp_path / "h.csv"
    p = subprocess.run([cli, "tune", str(scenario_file), "--case", CASE["case"], "--disturbance", CASE["disturbance"],
                        "--minimize", "iae", "--subject-to", "disk_margin >= 1.0", "--vary", f"{GAMMA22}=0..100",
                        "--vary", f"{R}=1..1000:log", "--json", "--out", str(out), "--history", str(hist)],
                       check=True, capture_output=True, text=True)
    cli_json = json.loads(p.stdout)
    assert cli_json.pop("wrote") == str(out)
    assert tuned.to_dict() == cli_json
    assert tuned.tuned_toml == out.read_text()
    assert tuned.history.to_csv() == hist.read_text()


def test_maximize_without_constraints(scenario_file):
    r = adrc.tune(scenario_file, {GAMMA22: "0..100"}, maximize="disk_margin", **CASE)
    grid = adrc.sweep(scenario_file, {GAMMA22: np.linspace(0, 100, 21)}, **CASE)
    assert r.stop["local"].startswith("BOBYQA: ") and r.sense == "maximize"
    assert r.objective >= grid["disk_margin"].max()
    assert r.to_dict()["value"] == r.objective


def test_infeasible(scenario_file):
    r = adrc.tune(scenario_file, {GAMMA22: (0, 100)}, minimize="iae", subject_to="disk_margin >= 100",
                  global_evals=10, local_evals=5, **CASE)
    assert not r.feasible
    assert r.evaluations["infeasible"] == r.evaluations["total"] == len(r.history)
    # the point closest to feasibility: the largest disk margin evaluated (to the
    # round-off of the violation 100 - margin, ~1.4e-14); the budget is a hard limit
    assert r.row["disk_margin"] == pytest.approx(r.history["disk_margin"].max(), abs=1e-13)
    assert r.evaluations["global"] <= 10 and r.evaluations["local"] <= 5
    assert r.to_dict()["value"] == r.objective == r.row["iae"]
    with pytest.raises(ValueError, match="no feasible point"):
        r.write("never.toml")


def test_bad_input(scenario_file):
    def tune(vary=None, **kw):
        kw = {"minimize": "iae", **CASE, **kw}
        return adrc.tune(scenario_file, {GAMMA22: (0, 100)} if vary is None else vary, **kw)

    with pytest.raises(adrc.TableError, match='objective "nope": no such numeric column; the numeric columns are'):
        tune(minimize="nope")
    with pytest.raises(adrc.TableError, match='"disk_margin >== 1": unexpected "=" at 15'):
        tune(subject_to="disk_margin >== 1")
    with pytest.raises(adrc.TableError, match='unknown column "nope" at 1'):
        tune(subject_to="nope >= 1")
    with pytest.raises(adrc.ScenarioError, match="tune needs a free parameter"):
        tune(vary={})
    with pytest.raises(adrc.ScenarioError, match="empty box: LO = 5, HI = 1"):
        tune(vary={GAMMA22: (5, 1)})
    with pytest.raises(adrc.ScenarioError, match="a log range needs LO > 0, got LO = 0"):
        tune(vary={R: (0, 1, "log")})
    with pytest.raises(adrc.ScenarioError, match='HI "inf" is not a finite number'):
        tune(vary={R: (1, float("inf"))})
    with pytest.raises(adrc.ScenarioError, match=r'unknown path "lq.Q\[7\]\[0\]"'):
        tune(vary={"lq.Q[7][0]": (1, 2)})
    with pytest.raises(adrc.ScenarioError, match="one row per point, got 8"):
        tune(case=None, disturbance=None)
    with pytest.raises(ValueError, match="exactly one objective"):
        tune(maximize="disk_margin")
    with pytest.raises(ValueError, match=r"vary\['lq.R\[0\]\[0\]'\]\[2\] = 'lin'"):
        tune(vary={R: (1, 10, "lin")})
    with pytest.raises(ValueError, match="expected \\(lo, hi\\)"):
        tune(vary={R: (1,)})
    with pytest.raises(TypeError, match="must be a number"):
        tune(vary={R: ("1", 10)})
    with pytest.raises(ValueError, match="global_evals = -1"):
        tune(global_evals=-1)
