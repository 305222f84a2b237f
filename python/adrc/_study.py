"""Any study kind of the C++ registry (include/adrc/report/study_kinds.hpp):
:func:`study` and its :class:`StudyResult`.

A kind is its C++ kernel and report; its parameters (``_adrc.study_kinds()``)
are this function's keywords beside the options every study shares, so a new
kind needs no Python of its own. :func:`adrc.sweep` and :func:`adrc.robust`
are the same path with their parameters spelled out (and numpy sequences for
the sweep's axes).
"""
import json as _json
import operator as _operator

from . import _adrc
from . import _executor
from . import _keywords
from ._table import SweepResult, scenario_text


def _number(v):
    """The reports' JSON numbers: "inf"/"-inf" are infinities, null is NaN."""
    if v is None:
        return float("nan")
    if v == "inf":
        return float("inf")
    if v == "-inf":
        return float("-inf")
    return v


def numbers(x):
    """A report's JSON with its infinities and NaN (spelled "inf", "-inf", null) as floats."""
    if isinstance(x, dict):
        return {k: numbers(v) for k, v in x.items()}
    if isinstance(x, list):
        return [numbers(v) for v in x]
    if x is None or x in ("inf", "-inf"):
        return _number(x)
    return x


class StudyResult(SweepResult):
    """The table of a study (:class:`SweepResult`'s columns) and its kind's report.

    ``kind`` is the study kind, ``parameters`` the kind's parameters it ran
    with (the report reads the ones it needs).
    """

    _kind = None  # a subclass of one kind names it

    def __init__(self, table, source=None, kind=None, parameters=None):
        super().__init__(table, source)
        self.kind = kind or self._kind
        self.parameters = dict(parameters or {})

    def __repr__(self):
        return (f"<{type(self).__name__} {self.kind} {self.meta.get('scenario', '')!r}: {len(self)} rows, "
                f"{len(self.names)} columns>")

    def _report(self):
        return _adrc.study_report(self.kind, self._table, _executor.parameters(self.parameters))

    def report(self):
        """The kind's report as text: what ``adrc <kind>`` prints after the table."""
        return self._report()[0]

    def to_dict(self):
        """The kind's report as data (null and "inf" as NaN and inf)."""
        return numbers(_json.loads(self._report()[1]))


def parameter(kind, p, v):
    """A parameter's plain value for the kernel, checked as its type (the registry's) says."""
    name, t = p["name"], p["type"]
    if t in ("count", "integer"):
        if isinstance(v, bool):
            raise TypeError(f"{kind}: {name} must be an int, got bool")
        try:
            k = _operator.index(v)
        except TypeError:
            raise TypeError(f"{kind}: {name} must be an int, got {type(v).__name__}") from None
        low = 1 if t == "count" else 0
        if k < low:
            raise ValueError(f"{kind}: {name} = {k}: expected an integer >= {low}")
        return k
    if t == "text":
        if not isinstance(v, str):
            raise TypeError(f"{kind}: {name} must be a str, got {type(v).__name__}")
        return v
    values = [v] if isinstance(v, str) else list(v)
    for i, x in enumerate(values):
        if not isinstance(x, str):
            raise TypeError(f"{kind}: {name}[{i}] must be a str, got {type(x).__name__}")
    return values


def kind_parameters(kind, given):
    """The kind's parameters among ``given`` (None ones left out), checked; TypeError for another keyword."""
    known = {p["name"]: p for p in _executor.study(kind)["parameters"]}
    for name in given:
        if name not in known:
            raise TypeError(f"study({kind!r}) got an unexpected keyword argument {name!r}; the parameters of "
                            f"{kind} are {', '.join(known) or 'none'}")
    return {k: parameter(kind, known[k], v) for k, v in given.items() if v is not None}


def run(kind, scenario, params, *, case, disturbance, analysis, simulation, jobs, first, last, cache, source,
        executor, chunk_size, resume, result=StudyResult):
    """The study's ``result``: the shared options as keywords, the kind's parameters checked already."""
    text, src = scenario_text(scenario, source)
    options = _keywords.plain(_keywords.STUDY, {"case": case, "disturbance": disturbance, "analysis": analysis,
                                                "simulation": simulation, "cache": cache})
    options.update(params)
    t = _executor.run_study(kind, text, src, options, jobs=jobs, first=first, last=last, executor=executor,
                            chunk_size=chunk_size, resume=resume)
    return result(t, kind=kind, parameters=params)


def study(kind, scenario, *, case=None, disturbance=None, analysis=True, simulation=True, jobs=0, first=0,
          last=None, cache=None, source=None, executor=None, chunk_size=None, resume=None, **parameters):
    """Run a study of any kind of the registry, as ``adrc <kind> FILE``.

    Parameters
    ----------
    kind : str
        A study kind: ``adrc._adrc.study_kinds()`` lists them ("sweep",
        "robust", ...), each with its parameters.
    scenario : path or str
        A scenario file, or its TOML text (a str holding a newline).
    case, disturbance, analysis, simulation, jobs, first, last, cache, executor, chunk_size, resume
        As :func:`adrc.sweep`: the cases and columns, the threads, a shard,
        the cache of finished points, and chunks on an executor or a Dask
        cluster (the table is byte for byte the in-process one).
    **parameters
        The kind's own parameters (``samples=100`` for "robust",
        ``vary=["lq.R[0][0]=1,10"]`` for "sweep"): an int for a count or an
        integer, a str for a text, a list of str for a list.

    Returns
    -------
    StudyResult
        The table, with :meth:`StudyResult.report` and :meth:`StudyResult.to_dict`.
    """
    params = kind_parameters(kind, parameters)
    return run(kind, scenario, params, case=case, disturbance=disturbance, analysis=analysis, simulation=simulation,
               jobs=jobs, first=first, last=last, cache=cache, source=source, executor=executor,
               chunk_size=chunk_size, resume=resume)
