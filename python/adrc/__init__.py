"""adrc: Active Disturbance Rejection Control for numpy users.

A thin layer over the C++ library (Kang, Paek & Rim (2022), "A Novel Design
of Disturbance Compensator in ADRC"): every number comes from the same C++
code the command-line tool ``adrc`` and the embedded runtime use.

Design functions follow python-control's names and conventions:
:func:`lqr`, :func:`dlqr`, :func:`care`, :func:`dare`, :func:`place`,
:func:`acker`, :func:`ctrb`, :func:`obsv`, :func:`c2d`; the ADRC design is
:func:`design`, the runtime controller :class:`Controller`, simulation
:func:`simulate` and :func:`run_scenario`, figures :mod:`adrc.plot`; the
loop analysis :func:`analyze` (as ``adrc analyze``), with :class:`StateSpace`,
:func:`freqresp`, :func:`hinfnorm`, :func:`h2norm` and :func:`margins`.

Plants: the builtins of the registry (:func:`plants`), a :class:`PlantModel`
(an LTI truth), equations given as strings (:func:`equations`) or a Python
function (:func:`callable_plant`); :func:`design` takes the design model of
any of them (analytic, or linearized at an operating point).

Errors of the C++ library arrive as :class:`DesignError`,
:class:`ScenarioError`, :class:`SimError`, :class:`EquationError`
(subclasses of :class:`Error`, a ``ValueError``) with the C++ message; a
wrong shape or dtype is a ``ValueError`` or ``TypeError`` raised before C++
is called.
"""

# Only re-exports: one module per topic (python-control's layout), each
# importable alone; the C++ option structs the keywords fill are bound in
# src/python/bind_options.cpp and filled from the tables of _keywords.py.
from ._adrc import (__version__, Error, DesignError, ScenarioError, SimError, OutputError, EquationError,
                    TableError, PlantModel, Design, Controller, Signal, Reference, PlantSpec, SimOptions, Fault,
                    Scenario, STATUS_SATURATED, STATUS_INPUT_FAULT, STATUS_STATE_FAULT, STATUS_RATE_LIMITED,
                    STATUS_DISENGAGED)
from ._riccati import care, dare, lqr, dlqr
from ._place import place, place_result, acker, bandwidth_poles
from ._lti import ctrb, obsv, c2d
from ._plants import plant_model, case_study_model, iwp_model, plants, equations, callable_plant
from ._design import design
from ._simulate import simulate
from ._result import Result, ScenarioRun
from ._scenario import load_scenario, parse_scenario, run_scenario, reproduce
from ._analysis import (StateSpace, StabilityMargins, LoopAnalysis, LoopSystems, CaseAnalysis,
                        freqresp, hinfnorm, h2norm, poles, frequency_grid, margins, analyze)
from ._table import SweepResult, read_table
from ._executor import IncompleteRun
from ._study import StudyResult, study
from ._sweep import sweep
from ._pareto import ParetoResult, pareto
from ._tune import TuneResult, tune
from ._robust import RobustResult, robust, worst_case
from ._identify import IdentifyResult, identify, DataError

__all__ = [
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


def __getattr__(name):
    if name == "plot":  # lazy: matplotlib is slow to import and optional
        import importlib
        return importlib.import_module(".plot", __name__)
    raise AttributeError(f"module 'adrc' has no attribute '{name}'")
