"""The package's layout (issue 25, part 5): one module per topic, each
importable alone, none importing another in a cycle or changing another at
import time; ``__init__`` only re-exports; the public API as it was before
the split (names and signatures read from the 1,188-line ``__init__.py`` it
replaced, hard-coded here); no hand-written file over 600 lines."""

import ast
import inspect
import json
import pathlib
import subprocess
import sys

import pytest

import adrc

PACKAGE = pathlib.Path(adrc.__file__).resolve().parent
REPO = pathlib.Path(__file__).resolve().parents[2]
SOURCE = REPO / "python" / "adrc"

# dir(adrc)'s public names before the split (and `plot`, loaded on first use).
PUBLIC = [
    "CaseAnalysis", "Controller", "Design", "DesignError", "EquationError", "Error", "Fault", "IncompleteRun",
    "LoopAnalysis", "LoopSystems", "OutputError", "ParetoResult", "PlantModel", "PlantSpec", "Reference", "Result",
    "RobustResult", "STATUS_INPUT_FAULT", "STATUS_SATURATED", "STATUS_STATE_FAULT", "Scenario", "ScenarioError",
    "ScenarioRun", "Signal", "SimError", "SimOptions", "StabilityMargins", "StateSpace", "SweepResult",
    "TableError", "TuneResult", "acker", "analyze", "bandwidth_poles", "c2d", "callable_plant", "care",
    "case_study_model", "ctrb", "dare", "design", "dlqr", "equations", "freqresp", "frequency_grid", "h2norm",
    "hinfnorm", "iwp_model", "load_scenario", "lqr", "margins", "obsv", "pareto", "parse_scenario", "place",
    "place_result", "plant_model", "plants", "poles", "read_table", "reproduce", "robust", "run_scenario",
    "simulate", "sweep", "tune", "worst_case",
] + ["StudyResult", "study"] + [  # added since: any study kind of the registry (_study.py)
    "DataError", "IdentifyResult", "identify",  # identification (_identify.py)
    "STATUS_DISENGAGED", "STATUS_RATE_LIMITED"]  # the runtime core's transfer and rate limit (issue 27)

ALL = [
    "Error", "DesignError", "ScenarioError", "SimError", "OutputError", "EquationError",
    "care", "dare", "lqr", "dlqr", "place", "place_result", "acker", "ctrb", "obsv", "c2d",
    "bandwidth_poles", "plant_model", "case_study_model", "iwp_model", "plants",
    "design", "Design", "PlantModel", "Controller",
    "Signal", "Reference", "PlantSpec", "SimOptions", "Fault", "simulate", "Result", "equations", "callable_plant",
    "Scenario", "load_scenario", "parse_scenario", "run_scenario", "ScenarioRun",
    "reproduce",
    "StateSpace", "freqresp", "hinfnorm", "h2norm", "poles", "frequency_grid", "margins",
    "StabilityMargins", "analyze", "CaseAnalysis", "LoopAnalysis", "LoopSystems",
    "study", "StudyResult", "sweep", "SweepResult", "read_table", "TableError", "IncompleteRun",
    "pareto", "ParetoResult", "tune", "TuneResult",
    "robust", "RobustResult", "worst_case",
    "identify", "IdentifyResult", "DataError",
]

# The signatures of the Python functions before the split.
SIGNATURES = {
    "care": "(A, B, Q, R=None, *, return_residual=False)",
    "dare": "(A, B, Q, R=None, *, return_residual=False)",
    "lqr": "(*args)",
    "dlqr": "(*args)",
    "place": "(A, B, p)",
    "acker": "(A, B, p)",
    "ctrb": "(A, B)",
    "obsv": "(A, C)",
    "c2d": "(A, B, Ts, method='zoh')",
    "bandwidth_poles": "(omega_o, count)",
    "plant_model": "(A, Bu, Bf=None, C=None)",
    "case_study_model": "()",
    "iwp_model": "(**params)",
    "plants": "()",
    "equations": "(states, inputs, dx, y, disturbances=(), parameters=None)",
    "callable_plant": "(f, n, m, p=0, output=None, r=1)",
    "design": "(plant, Q, R, observer=None, Gamma=None, Ts=None, *, L=None, u_min=None, u_max=None, "
              "acts_on='estimate', discretization='euler', form='predictor', model=None, operating_point=None, "
              "Bf=None)",
    "simulate": "(plant, design=None, *, T=None, h=None, integrator=None, rtol=None, atol=None, mode=None, "
                "one_sample_delay=None, input_delay=None, x0=None, xhat0=None, disturbance=None, "
                "output_noise=None, state_noise=None, reference=None, record_every=None, settle=None, "
                "settle_absolute=None, divergence_bound=None, faults=None, gamma=None, case=None)",
    "load_scenario": "(path)",
    "parse_scenario": "(text, source='<string>')",
    "run_scenario": "(scenario, record=True, progress=False)",
    "reproduce": "(out=None, figures=True, scenario_dir=None, progress=False)",
    "freqresp": "(sys, w)",
    "hinfnorm": "(sys)",
    "h2norm": "(sys)",
    "poles": "(sys)",
    "frequency_grid": "(sys)",
    "margins": "(sys, grid=None)",
    "analyze": "(scenario, case=None)",
    "read_table": "(path)",
    "sweep": "(scenario, vary=None, *, combine='product', case=None, disturbance=None, analysis=True, "
             "simulation=True, jobs=0, first=0, last=None, cache=None, source=None, executor=None, "
             "chunk_size=None, resume=None)",
    "study": "(kind, scenario, *, case=None, disturbance=None, analysis=True, simulation=True, jobs=0, first=0, "
             "last=None, cache=None, source=None, executor=None, chunk_size=None, resume=None, **parameters)",
    "robust": "(scenario, *, samples=None, method=None, seed=None, case=None, disturbance=None, analysis=True, "
              "simulation=True, jobs=0, first=0, last=None, cache=None, source=None, executor=None, "
              "chunk_size=None, resume=None)",
    "worst_case": "(scenario, column, *, case=None, disturbance=None, samples=None, method=None, seed=None, "
                  "analysis=True, simulation=True, global_evaluations=0, local_evaluations=0, monte_carlo=None, "
                  "source=None)",
    "pareto": "(results, minimize, subject_to=None, where=None)",
    "identify": "(data, model='fopdt', *, input=None, output=None, time='t', validate_by=None, initial=None, "
                "multi_start=True, lags=25, omega_c=0.0, omega_o=0.0)",
    "tune": "(scenario, vary, minimize=None, maximize=None, subject_to=None, case=None, disturbance=None, "
            "global_evals=0, local_evals=0, *, source=None)",
}

MODULES = sorted(p.stem for p in SOURCE.glob("*.py") if p.stem != "__init__")


def test_public_names_as_before():
    assert sorted(n for n in dir(adrc) if not n.startswith("_") and n != "plot") == sorted(PUBLIC)
    assert adrc.__all__ == ALL
    assert adrc.plot.__name__ == "adrc.plot"  # the module-level __getattr__
    with pytest.raises(AttributeError, match="no attribute 'nothing'"):
        adrc.nothing  # noqa: B018


@pytest.mark.parametrize("name", sorted(SIGNATURES))
def test_signatures_as_before(name):
    assert str(inspect.signature(getattr(adrc, name))) == SIGNATURES[name]


def test_public_names_keep_the_package_name():
    for name in ("Error", "DesignError", "ScenarioError", "SimError", "OutputError", "EquationError", "TableError"):
        assert getattr(adrc, name).__module__ == "adrc", name
    assert "Parameters\n----------" in adrc.Controller.__doc__
    assert "Parameters\n----------" in adrc.StateSpace.__doc__


def _module_imports(path):
    """The adrc modules a module imports at its top level (not in functions)."""
    out = set()
    for node in ast.parse(path.read_text()).body:
        if isinstance(node, ast.ImportFrom) and node.level == 1:
            if node.module:
                out.add(node.module.split(".")[0])
            else:
                out.update(a.name for a in node.names)
        elif isinstance(node, ast.Import):
            out.update(a.name.split(".")[1] for a in node.names if a.name.startswith("adrc."))
    return out - {"_adrc"}


def test_no_import_cycle():
    graph = {m: _module_imports(SOURCE / f"{m}.py") for m in MODULES}
    state = {}

    def visit(m, path):
        if state.get(m) == "done":
            return
        assert state.get(m) != "open", f"import cycle: {' -> '.join(path + [m])}"
        state[m] = "open"
        for d in sorted(graph.get(m, ())):
            visit(d, path + [m])
        state[m] = "done"

    for m in MODULES:
        visit(m, [])


def test_init_only_reexports():
    tree = ast.parse((SOURCE / "__init__.py").read_text())
    for node in tree.body:
        if isinstance(node, ast.Expr) and isinstance(node.value, ast.Constant):
            continue  # the docstring
        if isinstance(node, ast.ImportFrom) and node.level == 1:
            continue
        if isinstance(node, ast.Assign) and [t.id for t in node.targets] == ["__all__"]:
            continue
        if isinstance(node, ast.FunctionDef) and node.name == "__getattr__":
            continue
        pytest.fail(f"__init__.py line {node.lineno}: {ast.dump(node)[:80]} (only re-exports)")


# Run in a fresh interpreter with the package `adrc` an empty stub (its
# __path__ only), so that importing adrc.<name> runs that module and what it
# imports, and nothing of __init__.py. argv: the module, then the modules to
# import first. Prints the adrc modules loaded, and those whose globals (or,
# for adrc._adrc, whose classes' attributes) changed while the module ran.
_PROBE = r"""
import importlib, json, sys, types
pkg = types.ModuleType("adrc")
pkg.__path__ = [sys.argv[1]]
sys.modules["adrc"] = pkg
import adrc._adrc

def shallow(v):
    if isinstance(v, dict):
        return ("dict", tuple(sorted((repr(k), id(x)) for k, x in v.items())))
    if isinstance(v, (list, set)):
        return ("seq", tuple(sorted(id(x) for x in v)))
    return id(v)

def snapshot():
    out = {}
    for name, mod in list(sys.modules.items()):
        if name.startswith("adrc.") and mod is not None:
            out[name] = {k: shallow(v) for k, v in vars(mod).items() if k not in ("__builtins__",)}
    for k, c in vars(adrc._adrc).items():
        if isinstance(c, type):
            out[f"adrc._adrc.{k} (class)"] = {a: id(x) for a, x in vars(c).items()}
    return out

for dep in sys.argv[3:]:
    importlib.import_module(dep)
before = snapshot()
importlib.import_module(sys.argv[2])
after = snapshot()
changed = sorted(k for k, v in before.items() if after.get(k) != v)
loaded = [n for n in sys.modules if n.startswith("adrc.") and n != sys.argv[2]]
print(json.dumps({"loaded": loaded, "changed": changed}))
"""


def _probe(module, first=()):
    p = subprocess.run([sys.executable, "-c", _PROBE, str(PACKAGE), module, *first],
                       capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, f"import {module} alone:\n{p.stderr}"
    return json.loads(p.stdout.splitlines()[-1])


@pytest.mark.parametrize("name", MODULES)
def test_each_module_imports_alone_and_changes_no_other(name):
    module = f"adrc.{name}"
    deps = [d for d in _probe(module)["loaded"] if d != "adrc._adrc"]
    changed = _probe(module, deps)["changed"]
    assert changed == [], f"importing {module} changed {changed}"


def test_no_hand_written_file_over_600_lines():
    files = [*SOURCE.glob("*.py"), *(REPO / "src" / "python").glob("*.[ch]pp"), *(REPO / "tests" / "python").glob("*.py")]
    long = {str(f.relative_to(REPO)): n for f in files if (n := len(f.read_text().splitlines())) > 600}
    assert long == {}
