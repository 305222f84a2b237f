"""adrc.study: any kind of the C++ registry (include/adrc/report/study_kinds.hpp)
through one path, with the kind's parameters as keywords.

Independent references: each kind's table against its own function
(adrc.sweep, adrc.robust) and against the CLI's `adrc <kind>` (its table
file and its report on stdout), byte for byte; a process pool's chunks
against the in-process run; the parameters' checks against the registry's
types.
"""
import concurrent.futures as cf
import subprocess

import pytest

import adrc
from conftest import short_robust_case_study
from adrc import _adrc, _executor


@pytest.fixture(scope="module")
def text(scenarios):
    """The robust case study, short (T = 1 s, 6 samples), with a [sweep] table of two points."""
    t = short_robust_case_study(scenarios, 1.0, 6)
    return t + '\n[sweep]\n[[sweep.vary]]\nkey = "observer.poles[0]"\nvalues = [-300.0, -400.0]\n'


def test_the_registry_describes_every_kind():
    kinds = _adrc.study_kinds()
    assert [k["name"] for k in kinds] == ["sweep", "robust"]
    assert sorted(_executor.KINDS) == sorted(k["name"] for k in kinds)
    for k in kinds:
        assert k["unit"] and k["index"] and k["table"].startswith("[") and k["description"]
        for p in k["parameters"]:
            assert p["type"] in ("count", "integer", "text", "texts"), p
    robust = _executor.study("robust")
    assert [p["name"] for p in robust["parameters"]] == ["samples", "method", "seed", "metrics"]
    assert robust["failing"] == ["invalid", "design", "analysis"]


@pytest.mark.parametrize("kind, params, named", [
    ("sweep", {}, lambda text, **kw: adrc.sweep(text, **kw)),
    ("sweep", {"vary": ["lq.R[0][0]=1,10"], "combine": "zip"},
     lambda text, **kw: adrc.sweep(text, {"lq.R[0][0]": [1.0, 10.0]}, combine="zip", **kw)),
    ("robust", {"samples": 3, "method": "sobol", "seed": 5},
     lambda text, **kw: adrc.robust(text, samples=3, method="sobol", seed=5, **kw)),
])
def test_each_kind_runs_as_its_own_function(text, kind, params, named):
    kw = {"case": "diag(1,10)", "disturbance": "sin", "source": "s.toml"}
    r = adrc.study(kind, text, **kw, **params)
    assert isinstance(r, adrc.StudyResult) and r.kind == kind
    assert r.to_csv() == named(text, **kw).to_csv()


def test_reports_are_the_clis(text, tmp_path, cli):
    f = tmp_path / "s.toml"
    f.write_text(text)
    for kind, args, params in (("sweep", [], {}), ("robust", ["--samples", "4", "--metrics", "iae, Ms"],
                                                   {"samples": 4, "metrics": "iae, Ms"})):
        table = tmp_path / f"{kind}.csv"
        p = subprocess.run([cli, kind, str(f), "--case", "diag(1,10)", "-q", "--csv", str(table), *args],
                           capture_output=True, text=True, check=True)
        r = adrc.study(kind, str(f), case="diag(1,10)", **params)
        assert r.to_csv() == table.read_text(), kind
        assert p.stdout == r.report() + f"wrote {table}\n", kind
    assert adrc.study("robust", str(f), samples=4).to_dict()["cases"]  # the report as data


def test_a_process_pool_gives_the_in_process_table(text):
    whole = adrc.study("robust", text, samples=5, case="conventional", simulation=False)
    with cf.ProcessPoolExecutor(2) as ex:
        chunked = adrc.study("robust", text, samples=5, case="conventional", simulation=False, executor=ex,
                             chunk_size=2)
    assert chunked.to_json() == whole.to_json()


def test_bad_parameters_name_the_kind_and_the_parameter(text):
    with pytest.raises(ValueError, match="unknown study kind 'identify'; known: robust, sweep"):
        adrc.study("identify", text)
    with pytest.raises(TypeError, match=r"study\('robust'\) got an unexpected keyword argument 'sample'; the "
                                        r"parameters of robust are samples, method, seed, metrics"):
        adrc.study("robust", text, sample=3)
    with pytest.raises(TypeError, match="robust: samples must be an int, got float"):
        adrc.study("robust", text, samples=2.5)
    with pytest.raises(TypeError, match="robust: samples must be an int, got bool"):
        adrc.study("robust", text, samples=True)
    with pytest.raises(ValueError, match="robust: samples = 0: expected an integer >= 1"):
        adrc.study("robust", text, samples=0)
    with pytest.raises(TypeError, match="robust: method must be a str, got int"):
        adrc.study("robust", text, method=1)
    with pytest.raises(TypeError, match=r"sweep: vary\[1\] must be a str, got int"):
        adrc.study("sweep", text, vary=["lq.R[0][0]=1", 2])
    with pytest.raises(adrc.ScenarioError, match='sweep: combine "dot": expected "product" or "zip"'):
        adrc.study("sweep", text, combine="dot")
    with pytest.raises(adrc.ScenarioError, match=r"--method \"halton\""):
        adrc.study("robust", text, method="halton")
