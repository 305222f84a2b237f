"""Monte Carlo over plant uncertainty (``adrc robust``) and its worst case.

The study kind "robust" (C++ ``adrc::studies::run_robust``,
include/adrc/studies/robust.hpp, and the report of robust_report.hpp) run
as :func:`adrc.study` runs any kind; ``worst_case`` (worst_case.hpp), whose
keywords are the tables ``ROBUST`` and ``WORST_CASE`` of _keywords.py,
filled into a ``RobustOverrides`` and a ``WorstCaseOptions``;
docs/robustness.md.
"""
import json as _json

from . import _adrc
from . import _keywords
from . import _study
from ._table import scenario_text


class RobustResult(_study.StudyResult):
    """The table of a Monte Carlo: one row per sample, Gamma case and disturbance case.

    The columns are a sweep's (:class:`SweepResult`): ``sample``, each sampled
    path, ``case``, ``disturbance``, ``status``, ``reason``, the loop columns
    (with ``stable_continuous``) and the metrics. :meth:`to_dict` is the
    report of ``adrc robust --json``: per case the probabilities of
    instability, divergence and saturation, and every column's mean,
    p5/p50/p95, worst sample and rank correlations.
    """

    _kind = "robust"

    def __repr__(self):
        return f"<RobustResult {self.meta.get('scenario', '')!r}: {len(self)} rows, {len(self.names)} columns>"

    def to_dict(self):
        """The report, as ``adrc robust --json`` prints it (null and "inf" as NaN and inf)."""
        return super().to_dict()

    def group(self, case, disturbance=""):
        """The report of one Gamma case (and disturbance case): a dict as in :meth:`to_dict`'s "cases"."""
        for g in self.to_dict()["cases"]:
            if g["case"] == case and g["disturbance"] == (disturbance or ""):
                return g
        raise KeyError(f"no group case={case!r}, disturbance={disturbance!r}")


def robust(scenario, *, samples=None, method=None, seed=None, case=None, disturbance=None, analysis=True,
           simulation=True, jobs=0, first=0, last=None, cache=None, source=None, executor=None, chunk_size=None,
           resume=None):
    """A Monte Carlo of the scenario's controllers over its ``[uncertainty]``, as ``adrc robust FILE``.

    Each Gamma case's controller is designed once for the scenario as
    written; each sample changes the true plant (and the run) only.

    Parameters
    ----------
    scenario : path or str
        A scenario file with an ``[uncertainty]`` table, or its TOML text.
    samples, method, seed : optional
        Override the table's N, ``"random"`` / ``"lhs"`` / ``"sobol"``, seed.
    case, disturbance : str, optional
        Only this Gamma case, only this disturbance case.
    analysis, simulation : bool
        The loop columns and the metric columns.
    jobs : int
        Threads (0: all cores; with an executor, per task, 0 meaning 1).
    first, last : int, optional
        Only the samples [first, last) (a shard; not with ``executor``).
    cache : path, optional
        A folder of finished samples (``--cache``): a re-run reads them.
    executor, chunk_size, resume
        As :func:`adrc.sweep`: chunks of samples on a
        ``concurrent.futures.Executor`` or a ``dask.distributed.Client``; the
        table is byte for byte the in-process one.

    Returns
    -------
    RobustResult
    """
    params = _study.kind_parameters("robust", {"samples": samples, "method": method, "seed": seed})
    return _study.run("robust", scenario, params, case=case, disturbance=disturbance, analysis=analysis,
                      simulation=simulation, jobs=jobs, first=first, last=last, cache=cache, source=source,
                      executor=executor, chunk_size=chunk_size, resume=resume, result=RobustResult)


def worst_case(scenario, column, *, case=None, disturbance=None, samples=None, method=None, seed=None,
               analysis=True, simulation=True, global_evaluations=0, local_evaluations=0, monte_carlo=None,
               source=None):
    """The plant of the uncertainty box that makes ``column`` worst, as ``adrc robust --worst-case``.

    ``monte_carlo``: a :class:`RobustResult` of the same scenario, whose
    worst sample seeds the local phase and is compared. Returns the report's
    dict: the worst plant (``parameters``), its ``value``, ``status``
    ("unstable" or "simulation" when the loop breaks there), ``monte_carlo``
    (``worse_by``) and the evaluations.
    """
    text, src = scenario_text(scenario, source)
    table = None if monte_carlo is None else monte_carlo._table
    given = {"samples": samples, "method": method, "seed": seed, "column": column, "case": case,
             "disturbance": disturbance, "analysis": analysis, "simulation": simulation,
             "global_evaluations": global_evaluations, "local_evaluations": local_evaluations}
    overrides = _keywords.fill(_adrc.RobustOverrides(), _keywords.ROBUST, given)
    options = _keywords.fill(_adrc.WorstCaseOptions(), _keywords.WORST_CASE, given)
    return _study.numbers(_json.loads(_adrc.worst_case(text, src, overrides, options, table)))
