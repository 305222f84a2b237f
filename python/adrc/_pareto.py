"""Pareto fronts of result tables (``adrc pareto``).

C++ ``adrc::studies::pareto_front`` (include/adrc/studies/pareto.hpp) and
``pareto_json`` (include/adrc/report/pareto_report.hpp); docs/pareto.md. The
keywords are the table ``PARETO`` of _keywords.py, filled into a
``ParetoOptions``.
"""
import json as _json
import os as _os

import numpy as _np

from . import _adrc
from . import _keywords
from ._table import SweepResult, read_table

_WHICH = ("front", "dominated", "candidates", "rejected")


class ParetoResult:
    """The Pareto front of a result table, as ``adrc pareto`` computes it.

    Attributes
    ----------
    front : ndarray of int
        The rows of ``table`` on the front, sorted by the objectives (as
        minimized: a maximized one negated; the first objective first).
    knee : int
        The row of the knee (docs/pareto.md); ``front[knee_index]``.
    knee_index : int
        Its position in ``front``.
    candidates, dominated : ndarray of int
        The candidate rows, and those not on the front, in table order.
    rejected : dict
        The counts of ``adrc pareto --json``: ``total``, ``not_ok``,
        ``where``, ``subject_to``, ``objective_missing``, and
        ``where_by_comparison`` / ``subject_to_by_comparison`` (a list of
        ``{"comparison": ..., "rows": ...}``, the first comparison that failed).
    rejected_rows : list of (int, str, str or None)
        Each rejected row, its reason (``"not ok"``, ``"--where"``,
        ``"--subject-to"``, ``"objective missing"``) and the comparison that
        failed (``None`` for the first and last).
    objectives : list of (str, str)
        The objectives' columns as the table names them, and ``"minimize"``
        or ``"maximize"``.
    columns : list of str
        The objectives' columns.
    table : SweepResult
        The table the front is of.
    """

    def __init__(self, table, r):
        self.table = table
        self._json = r["json"]
        d = self.to_dict()
        self.objectives = [(o["column"], o["sense"]) for o in d["objectives"]]
        self.columns = [c for c, _ in self.objectives]
        self.front = _np.asarray(d["front_rows"], dtype=_np.intp)
        self.knee_index = int(d["knee"])
        self.knee = int(self.front[self.knee_index])
        self.candidates = _np.asarray(r["candidates"], dtype=_np.intp)
        self.dominated = _np.asarray(r["dominated"], dtype=_np.intp)
        self.rejected = d["rejected"]
        self.rejected_rows = [tuple(x) for x in r["rejected"]]

    def __len__(self):
        return len(self.front)

    def __repr__(self):
        return (f"<ParetoResult {', '.join(self.columns)}: {len(self.front)} of {len(self.candidates)} "
                f"candidates on the front, knee row {self.knee}>")

    def indices(self, which="front"):
        """The rows of ``which``: "front", "dominated", "candidates" or "rejected" (table order)."""
        if which == "rejected":
            return _np.asarray([x[0] for x in self.rejected_rows], dtype=_np.intp)
        if which not in _WHICH:
            raise ValueError(f"which = {which!r}: expected one of {', '.join(map(repr, _WHICH))}")
        return getattr(self, which)

    def rows(self, which="front"):
        """Those rows of ``table`` (:meth:`indices`) as a SweepResult (the same columns and meta)."""
        return self.table.select(self.indices(which))

    def values(self, which="front"):
        """The objectives of those rows, an (n, 2 or 3) float array (as the table holds them, not negated)."""
        rows = self.indices(which)
        return _np.column_stack([self.table[c][rows] for c in self.columns]).reshape(len(rows), len(self.columns))

    def front_frame(self):
        """The front's rows as a pandas DataFrame, indexed by their rows in ``table`` (needs pandas)."""
        df = self.rows("front").to_pandas()
        df.index = self.front
        return df

    def to_dict(self):
        """The object of ``adrc pareto --json`` (the same JSON; its ``source`` is the table's file, if any)."""
        return _json.loads(self._json)


def pareto(results, minimize, subject_to=None, where=None):
    """The Pareto front of a result table, as ``adrc pareto RESULTS --minimize ...``.

    Parameters
    ----------
    results : SweepResult or path
        A table of :func:`sweep`, or a CSV or JSON file of ``adrc sweep``.
    minimize : str or sequence of str
        2 or 3 numeric columns: ``"iae,int_u2"`` or ``["iae", "int_u2"]``;
        ``"max:disk_margin"`` maximizes one. Names match case-sensitively,
        then case-insensitively when unique.
    subject_to : str, optional
        Constraints every candidate meets, e.g. ``"disk_margin >= 0.5, Ms <= 2"``
        (the grammar of docs/pareto.md).
    where : str, optional
        A filter applied first, same grammar, e.g. ``"disturbance == sin"``.

    Returns
    -------
    ParetoResult

    Raises
    ------
    TableError
        An unknown objective or constraint column (naming it and listing the
        numeric columns), a constraint that does not parse (naming the token
        and its position), not 2 or 3 objectives, or no candidate row left
        (saying how many rows each filter removed), as the CLI.
    TypeError
        ``results`` is neither a SweepResult nor a path; a non-str objective or constraint.

    Notes
    -----
    The GIL is released while the front is computed.
    """
    if isinstance(results, SweepResult):
        table = results
    elif isinstance(results, (str, _os.PathLike)):
        table = read_table(results)
    else:
        raise TypeError(f"results must be an adrc.SweepResult or a result table's path, got {type(results).__name__}")
    given = _keywords.plain(_keywords.PARETO, {"minimize": minimize, "where": where, "subject_to": subject_to})
    options = _keywords.fill(_adrc.ParetoOptions(), _keywords.PARETO, given)
    r = _adrc.pareto(table._table, options, table.source or "<table>")
    return ParetoResult(table, r)
