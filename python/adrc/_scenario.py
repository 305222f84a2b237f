"""Scenario files: :func:`load_scenario`, :func:`parse_scenario`,
:func:`run_scenario` and the paper's :func:`reproduce` (C++
include/adrc/scenario/scenario.hpp, include/adrc/studies/run.hpp, reproduce.hpp;
docs/scenarios.md).
"""

import json as _json
import os as _os

from . import _adrc
from ._adrc import Scenario
from ._result import ScenarioRun


def as_scenario(s):
    """A Scenario as is, or the scenario file at a path."""
    if isinstance(s, Scenario):
        return s
    if isinstance(s, (str, _os.PathLike)):
        return load_scenario(s)
    raise TypeError(f"expected a Scenario or a scenario file path, got {type(s).__name__}")


def load_scenario(path):
    """Load a scenario file (TOML, docs/scenarios.md); C++ ``adrc::scenario::load_scenario``.

    Parameters
    ----------
    path : str or os.PathLike

    Returns
    -------
    Scenario
        ``name``, ``cases`` [(name, Gamma)], ``disturbances`` (names),
        ``options`` (SimOptions, settable), ``plant``, ``true_plant``,
        ``reference``, ``designs()``, ``select(gamma=[...], disturbance=[...])``.

    Raises
    ------
    ScenarioError
        With the file, the key, the value and the line.
    """
    return _adrc.load_scenario(_os.fspath(path))


def parse_scenario(text, source="<string>"):
    """Parse scenario TOML text; see :func:`load_scenario`.

    Parameters
    ----------
    text : str
    source : str
        Name used in error messages.

    Returns
    -------
    Scenario
    """
    return _adrc.parse_scenario(str(text), str(source))


def run_scenario(scenario, record=True, progress=False):
    """Every Gamma case under every disturbance case of a scenario.

    C++ ``adrc::studies::run_scenario`` (include/adrc/studies/run.hpp), the
    same runs as ``adrc run FILE``. The GIL is released while it runs.

    Parameters
    ----------
    scenario : Scenario or path
    record : bool
        Record traces (at the scenario's ``record_every``, or every step if 0).
    progress : bool
        Print the CLI's progress lines on stderr.

    Returns
    -------
    ScenarioRun
        ``results`` (list of Result, gamma-major, each with ``gamma``,
        ``case`` and ``label``), ``designs``, ``cell(gamma, case)``.
    """
    s = as_scenario(scenario)
    if record and s.has_simulation and s.options.record_every == 0:
        o = s.options
        o.record_every = 1
        s = s.select()
        s.options = o
    return ScenarioRun(_adrc.run_scenario(s, bool(record), bool(progress)))


def reproduce(out=None, figures=True, scenario_dir=None, progress=False):
    """The paper's Tables 1 and 3 and Figs. 1, 2 and 5, as ``adrc reproduce``.

    Calls the C++ ``adrc::report::reproduce`` (include/adrc/report/reproduce.hpp).

    Parameters
    ----------
    out : str, optional
        Report folder, written atomically; ``None`` writes nothing.
    figures : bool
        Render the PNGs with gnuplot when writing.
    scenario_dir : str, optional
        Read paper_*.toml from here instead of the compiled-in copies.
    progress : bool
        Print the CLI's progress lines on stderr.

    Returns
    -------
    Reproduction
        ``text`` (the tables as the CLI prints them), ``json`` (dict),
        ``json_text``, ``markdown``, ``case_study`` and ``iwp`` (ScenarioRun).
    """
    r = _adrc.reproduce("" if scenario_dir is None else _os.fspath(scenario_dir),
                        "" if out is None else _os.fspath(out), bool(figures), bool(progress))
    return Reproduction(r)


class Reproduction:
    """The result of :func:`reproduce`."""

    def __init__(self, r):
        self.text = r["text"]
        self.json_text = r["json"]
        self.json = _json.loads(r["json"])
        self.markdown = r["markdown"]
        self.case_study = ScenarioRun(r["case_study"])
        self.iwp = ScenarioRun(r["iwp"])

    def __repr__(self):
        return f"Reproduction({len(self.case_study.results) + len(self.iwp.results)} simulations)"

