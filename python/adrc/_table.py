"""Result tables: :class:`SweepResult` (C++ ``ResultTable``,
include/adrc/studies/result_table.hpp) and :func:`read_table`, the tables of
:func:`adrc.sweep`, :func:`adrc.robust` and the CLI's ``adrc sweep``; the
text helpers the studies share.
"""
import json as _json
import os as _os

import numpy as _np

from . import _adrc


class SweepResult:
    """The result table of a sweep: one row per point, Gamma case and disturbance case.

    ``columns`` maps each column name to a float64 array (NaN: missing) or,
    for the text columns (``case``, ``disturbance``, ``status``, ``reason``),
    an object array of str, in the table's order (``names``). ``meta`` is
    the table's meta object (scenario, source, axes, combine, points).
    ``t["iae"]`` is ``t.columns["iae"]``; ``len(t)`` the number of rows.
    ``source`` is the file :func:`read_table` read it from (else ``None``).
    """

    def __init__(self, table, source=None):
        self._table = table
        self.source = source
        self.names = list(table.names)
        self.columns = {}
        for n in self.names:
            v = table.column(n)
            self.columns[n] = _np.array(v, dtype=object) if table.is_text(n) else v
        self.meta = _json.loads(table.meta)

    def __len__(self):
        return self._table.rows

    def __getitem__(self, name):
        try:
            return self.columns[name]
        except KeyError:
            raise KeyError(f"no column {name!r}; the columns are: {', '.join(self.names)}") from None

    def __repr__(self):
        return f"<SweepResult {self.meta.get('scenario', '')!r}: {len(self)} rows, {len(self.names)} columns>"

    def ok(self):
        """A boolean mask of the rows whose status is "ok"."""
        return self.columns["status"] == "ok" if "status" in self.columns else _np.ones(len(self), bool)

    def failures(self):
        """[(status, rows, first reason)] of the failed rows, as ``adrc sweep`` reports them."""
        return [tuple(f) for f in self._table.failures()]

    def to_pandas(self):
        """The table as a pandas DataFrame (needs pandas: Debian python3-pandas)."""
        try:
            import pandas
        except ImportError as e:
            raise ImportError("SweepResult.to_pandas() needs pandas (Debian: python3-pandas); "
                              "the columns are in .columns without it") from e
        return pandas.DataFrame({n: self.columns[n] for n in self.names})

    def to_csv(self, path=None):
        """The CSV text of ``adrc sweep --csv``; written atomically to ``path`` if given."""
        return write_text(self._table.to_csv(), path)

    def to_json(self, path=None):
        """The JSON text of ``adrc sweep --json``; written atomically to ``path`` if given."""
        return write_text(self._table.to_json(), path)

    def select(self, rows):
        """The same columns and meta with only these rows (indices, in this order)."""
        return SweepResult(self._table.select([int(r) for r in rows]), self.source)


def write_text(text, path):
    """Write text to path atomically (a temporary file, then rename); return text. No path: only return it."""
    if path is None:
        return text
    path = _os.fspath(path)
    tmp = f"{path}.tmp-{_os.getpid()}"
    try:
        with open(tmp, "w", newline="") as f:
            f.write(text)
        _os.replace(tmp, path)
    finally:
        if _os.path.exists(tmp):
            _os.remove(tmp)
    return text


def scenario_text(scenario, source):
    """(text, source) of a scenario given as a file path or as TOML text (a str holding a newline)."""
    if isinstance(scenario, str) and "\n" in scenario:
        return scenario, source or "<string>"
    path = _os.fspath(scenario)
    with open(path, newline="") as f:
        return f.read(), source or path


def read_table(path):
    """A result table from a CSV or JSON file of ``adrc sweep`` (numbers read back bit for bit)."""
    path = _os.fspath(path)
    with open(path, newline="") as f:
        return SweepResult(_adrc.read_table(f.read(), path), path)
