"""Tuning a box of scenario numbers (``adrc tune``).

C++ ``adrc::studies::tune`` (include/adrc/studies/tune.hpp) and ``tune_json``
(include/adrc/report/tune_report.hpp); docs/tuning.md. The keywords are the
table ``TUNE`` of _keywords.py, filled into a ``TuneOptions`` with the
objective and the variables.
"""
import json as _json
import numbers as _numbers

from . import _adrc
from . import _keywords
from ._table import SweepResult, scenario_text, write_text


class TuneResult:
    """The best point ``adrc tune`` found.

    Attributes
    ----------
    feasible : bool
        Some evaluated point ran ("ok") and met the constraints. When not, the
        fields of the best point (``x``, ``objective``, ``row``,
        ``tuned_toml``) are those of the ok point closest to feasibility (least
        total violation), as the CLI's ``--json`` reports it, or ``None`` if no
        point ran.
    x : dict
        ``{path: value}`` of the best feasible point, in the order of ``vary``.
    objective : float
        Its objective, as the column holds it (not negated when maximized).
    objective_column : str
        The objective's column, as the sweep table names it.
    sense : str
        ``"minimize"`` or ``"maximize"``.
    subject_to : str
        The constraints ("" for none).
    variables : list of (str, float, float, bool)
        Each path, its box (lo, hi) and whether it was searched in log10.
    row : dict
        The best point's row of the sweep table, ``{column: float or str}``.
    evaluations : dict
        ``total``, ``global``, ``local`` (distinct runs), ``failed`` (status
        not "ok"), ``infeasible``.
    stop : dict
        Why each phase stopped: ``{"global": "DIRECT-L: MAXEVAL_REACHED",
        "local": "COBYLA: XTOL_REACHED"}``.
    tuned_toml : str
        The scenario with ``x`` set (the original with only those numbers changed).
    history : SweepResult
        Every evaluation's row, in evaluation order.
    """

    def __init__(self, r):
        self._json = r["json"]
        d = self.to_dict()
        self.feasible = d["feasible"]
        self.objective_column = d["objective"]
        self.sense = d["sense"]
        self.subject_to = d["subject_to"]
        self.variables = [(v["key"], v["lo"], v["hi"], v["log"]) for v in d["variables"]]
        self.evaluations = d["evaluations"]
        self.stop = d["stop"]
        self.history = SweepResult(r["history"])
        self.x = self.objective = self.row = self.tuned_toml = None
        if d["variables"][0]["value"] is not None:  # some point ran
            self.x = {v["key"]: float(v["value"]) for v in d["variables"]}
            self.objective = float(r["objective"])
            best = SweepResult(r["row"])
            self.row = {n: (str(best[n][0]) if best[n].dtype == object else float(best[n][0])) for n in best.names}
            self.tuned_toml = r["tuned_toml"]

    def __repr__(self):
        if not self.feasible:
            return f"<TuneResult {self.objective_column}: no feasible point in {self.evaluations['total']} evaluations>"
        xs = ", ".join(f"{k} = {v:.8g}" for k, v in self.x.items())
        return (f"<TuneResult {self.objective_column} = {self.objective:.6g} at {xs} "
                f"({self.evaluations['total']} evaluations)>")

    def write(self, path):
        """Write the tuned scenario to ``path`` atomically (as ``adrc tune --out``); return its text.

        Raises
        ------
        ValueError
            No feasible point was found (there is no tuned scenario).
        """
        if not self.feasible:
            raise ValueError(f"no feasible point in {self.evaluations['total']} evaluations: no tuned scenario to write")
        return write_text(self.tuned_toml, path)

    def to_dict(self):
        """The object of ``adrc tune --json`` (the same JSON, without ``wrote``)."""
        return _json.loads(self._json)


def _number(v, what):
    """v as a float; a TypeError naming it otherwise."""
    if isinstance(v, bool) or not isinstance(v, _numbers.Real):
        raise TypeError(f"{what} must be a number, got {type(v).__name__}")
    return float(v)


def _variables(vary):
    if not isinstance(vary, dict):
        raise TypeError(f"vary must be a dict {{path: (lo, hi)}}, got {type(vary).__name__}")
    out = []
    for key, spec in vary.items():
        if not isinstance(key, str):
            raise TypeError(f"vary: a path must be a str, got {type(key).__name__}")
        if isinstance(spec, str):
            out.append(f"{key}={spec}")
            continue
        if not isinstance(spec, (tuple, list)) or len(spec) not in (2, 3):
            raise ValueError(f"vary[{key!r}] = {spec!r}: expected (lo, hi), (lo, hi, 'log') or 'LO..HI[:log]'")
        lo, hi = (_number(v, f"vary[{key!r}][{i}]") for i, v in enumerate(spec[:2]))
        if len(spec) == 3 and spec[2] != "log":
            raise ValueError(f"vary[{key!r}][2] = {spec[2]!r}: expected 'log' (or give only (lo, hi))")
        out.append(f"{key}={lo!r}..{hi!r}" + (":log" if len(spec) == 3 else ""))
    return out


def tune(scenario, vary, minimize=None, maximize=None, subject_to=None, case=None, disturbance=None,
         global_evals=0, local_evals=0, *, source=None):
    """The point of a box of scenario numbers that minimizes (or maximizes) a
    column of the sweep table under constraints, as ``adrc tune``.

    NLopt's DIRECT-L over the box, then COBYLA with the constraints (BOBYQA
    without them) from its best point; log-scaled variables are searched in
    log10; every evaluation is one sweep point (docs/tuning.md).

    Parameters
    ----------
    scenario : path or str
        A scenario file, or its TOML text (a str holding a newline).
    vary : dict
        ``{path: box}``: a numeric path of the scenario (as :func:`sweep`'s)
        and its box, ``(lo, hi)``, ``(lo, hi, "log")`` or the CLI's
        ``"LO..HI"`` / ``"LO..HI:log"``. At least one.
    minimize, maximize : str
        The objective: a numeric column of the sweep table (``iae``,
        ``int_u2``, ``disk_margin``, ...). Exactly one of them.
    subject_to : str, optional
        Constraints, e.g. ``"disk_margin >= 0.5, Ms <= 2"`` (docs/pareto.md).
    case, disturbance : str, optional
        The Gamma case and the disturbance case (needed when the file has
        several: each point must give one row).
    global_evals, local_evals : int
        The budgets of the phases; 0: 40 per variable and at least 60, 30 per
        variable and at least 40.
    source : str, optional
        The scenario's name in messages (default: the path, or "<string>").

    Returns
    -------
    TuneResult
        Also when no point is feasible (``feasible`` is False).

    Raises
    ------
    ScenarioError
        No variable, an unknown path (listing the paths), a bad box (LO >= HI,
        not finite, LO <= 0 for log), a variable given twice, an unknown case,
        a point giving several rows: before anything runs.
    TableError
        An unknown objective or constraint column (naming it), a constraint
        that does not parse (naming the token).
    ValueError, TypeError
        Neither or both of minimize and maximize; a box that is not a pair;
        a negative budget.

    Notes
    -----
    The GIL is released while it runs; Ctrl-C is seen only when it returns.
    """
    if (minimize is None) == (maximize is None):
        raise ValueError("tune: give exactly one objective, minimize='iae' or maximize='disk_margin'")
    objective = minimize if maximize is None else maximize
    if not isinstance(objective, str):
        raise TypeError(f"the objective must be a column name (str), got {type(objective).__name__}")
    if subject_to is not None and not isinstance(subject_to, str):
        raise TypeError(f"subject_to must be a str (e.g. 'disk_margin >= 0.5'), got {type(subject_to).__name__}")
    text, src = scenario_text(scenario, source)
    variables = _variables(vary)
    o = _keywords.fill(_adrc.TuneOptions(), _keywords.TUNE,
                       {"subject_to": subject_to, "case": case, "disturbance": disturbance,
                        "global_evals": global_evals, "local_evals": local_evals})
    o.variables = [_adrc.TuneVariable.parse(v) for v in variables]
    o.objective, o.maximize = objective, maximize is not None
    return TuneResult(_adrc.tune(text, src, o))
