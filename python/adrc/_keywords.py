"""The keywords of the public functions, each defined once.

A :class:`Keyword` is a keyword's name, the field of the C++ option object it
sets (the structs bound as classes by src/python/bind_options.cpp:
``SimOptions``, ``StudyOptions``, ``RobustOverrides``, ``WorstCaseOptions``,
``TuneOptions``, ``ParetoOptions``) and its check, which raises the
keyword's TypeError or ValueError and returns the field's value. A function
fills one option object from a table (:func:`fill`) and passes it to C++
whole. A keyword given as ``None`` leaves the field's C++ default.

:data:`SIMULATE` is also :func:`adrc.simulate`'s signature
(:func:`with_keywords`) and the source of the defaults in its docstring
(:func:`defaults`).

The studies that run in chunks (:mod:`adrc._executor`) carry their options
as plain values (:func:`plain`: the checked values, str, bool, int, float
and lists of them, which pickle), and each worker fills the native object
from them.
"""

import inspect as _inspect
import numbers as _numbers
import operator as _operator
import warnings as _warnings

from . import _arrays
from ._adrc import Fault, Reference, Signal, StudyOptions


class Keyword:
    """A keyword: its ``name``, the option object's ``field`` it sets and its ``check(value, name)``."""

    __slots__ = ("name", "check", "field")

    def __init__(self, name, check, field=None):
        self.name = name
        self.check = check
        self.field = name if field is None else field

    def __repr__(self):
        return f"Keyword({self.name!r} -> {self.field!r})"


# ------------------------------------------------------------------ checks

def real(v, name):
    return _arrays.real_scalar(v, name)


def text(v, name):
    return str(v)


def flag(v, name):
    return bool(v)


def integer(v, name):
    return int(v)


def count(v, name):
    """An int >= 0 (bool and float refused)."""
    try:
        k = _operator.index(v)
    except TypeError:
        raise TypeError(f"{name} must be an int, got {type(v).__name__}") from None
    if k < 0:
        raise ValueError(f"{name} must be >= 0, got {v}")
    return k


def values(v, name):
    return list(_arrays.vector(v, name))


def signals(x, name, kind=Signal):
    """A list of kind (a Signal, or a Reference): one, or a list of them; None is none."""
    if x is None:
        return []
    if isinstance(x, kind):
        return [x]
    try:
        out = list(x)
    except TypeError:
        out = [x]
    for s in out:
        if not isinstance(s, kind):
            raise TypeError(f"{name} must be a {kind.__name__} or a list of {kind.__name__}s (one per channel), "
                            f"got {type(s).__name__}")
    return out


def references(x, name):
    return signals(x, name, Reference)


def faults(v, name="faults"):
    """Fault objects, or dicts of Fault's keywords (the [[simulation.fault]] keys)."""
    if isinstance(v, (Fault, dict)):
        v = [v]
    out = []
    for i, f in enumerate(v):
        if isinstance(f, Fault):
            out.append(f)
        elif isinstance(f, dict):
            try:
                out.append(Fault(**f))
            except TypeError as e:
                raise TypeError(f"{name}[{i}]: {e}") from None
        else:
            raise TypeError(f"{name}[{i}]: expected an adrc.Fault or a dict, got {type(f).__name__}")
    return out


MODES = ("auto", "continuous", "sampled")


def mode(v, name):
    m = str(v)
    if m == "automatic":
        _warnings.warn("simulate: mode='automatic' is spelled 'auto' (as in scenario files and the CLI)",
                       DeprecationWarning, stacklevel=4)  # mode <- fill <- simulate <- the caller
    m = "auto" if m == "automatic" else m
    if m not in MODES:
        raise ValueError(f"mode must be one of {', '.join(repr(k) for k in MODES)}, got '{m}'")
    return m


def constraint(expr, name):
    """None or a constraint list's text (docs/pareto.md)."""
    if expr is None or isinstance(expr, str):
        return expr
    raise TypeError(f"{name} must be a str (e.g. 'disk_margin >= 0.5, Ms <= 2'), got {type(expr).__name__}")


def objectives(minimize, name):
    """Pareto objectives: a str ("iae,int_u2") or a list of column names, as one str."""
    if isinstance(minimize, str):
        return minimize
    if not isinstance(minimize, (list, tuple)):
        raise TypeError(f"{name} must be a str ('iae,int_u2') or a list of column names, "
                        f"got {type(minimize).__name__}")
    for i, m in enumerate(minimize):
        if not isinstance(m, str):
            raise TypeError(f"{name}[{i}] must be a column name (str), got {type(m).__name__}")
    return ",".join(minimize)


def budget(v, name):
    """An evaluation budget: an int >= 0 (0: the default)."""
    if isinstance(v, bool) or not isinstance(v, _numbers.Integral):
        raise TypeError(f"{name} must be an int, got {type(v).__name__}")
    if v < 0:
        raise ValueError(f"{name} = {v}: expected >= 0 (0: the default budget)")
    return int(v)


# ------------------------------------------------------------------ tables

#: adrc.simulate -> SimOptions (include/adrc/sim/options.hpp), in the signature's order.
SIMULATE = (
    Keyword("T", real), Keyword("h", real), Keyword("integrator", text), Keyword("rtol", real),
    Keyword("atol", real), Keyword("mode", mode), Keyword("one_sample_delay", flag),
    Keyword("input_delay", real), Keyword("x0", values), Keyword("xhat0", values),
    Keyword("disturbance", signals), Keyword("output_noise", signals), Keyword("state_noise", signals),
    Keyword("reference", references), Keyword("record_every", count), Keyword("settle", real, "settle_relative"),
    Keyword("settle_absolute", real), Keyword("divergence_bound", real), Keyword("faults", faults),
)

#: every study (adrc.study, adrc.sweep, adrc.robust) -> StudyOptions (include/adrc/studies/options.hpp);
#: jobs, first and last are the chunk's (study_options). A kind's own parameters are the registry's.
STUDY = (
    Keyword("case", text, "case_name"), Keyword("disturbance", text), Keyword("analysis", flag),
    Keyword("simulation", flag), Keyword("cache", text),
)

#: adrc.worst_case -> RobustOverrides (include/adrc/studies/robust.hpp).
ROBUST = (Keyword("samples", integer), Keyword("method", text), Keyword("seed", integer))

#: adrc.worst_case -> WorstCaseOptions (include/adrc/studies/worst_case.hpp).
WORST_CASE = (
    Keyword("column", text), Keyword("case", text, "case_name"), Keyword("disturbance", text),
    Keyword("analysis", flag), Keyword("simulation", flag), Keyword("global_evaluations", integer),
    Keyword("local_evaluations", integer),
)

#: adrc.tune -> TuneOptions (include/adrc/studies/tune.hpp); the objective and the variables are set
#: by tune itself (minimize/maximize, the boxes).
TUNE = (
    Keyword("subject_to", constraint, "constraints"), Keyword("case", text, "case_name"),
    Keyword("disturbance", text), Keyword("global_evals", budget, "global_evaluations"),
    Keyword("local_evals", budget, "local_evaluations"),
)

#: adrc.pareto -> ParetoOptions (include/adrc/studies/pareto.hpp); the setters parse.
PARETO = (Keyword("minimize", objectives), Keyword("where", constraint), Keyword("subject_to", constraint))


# ------------------------------------------------------------------ filling

def plain(table, given):
    """The checked values of the keywords of ``table`` in ``given`` (a dict), None ones left out, in table order."""
    return {k.name: k.check(given[k.name], k.name) for k in table if given.get(k.name) is not None}


def fill(options, table, given):
    """Set the field of each keyword of ``table`` given (not None) in ``given`` on ``options``; return it.

    The keywords are checked and set in the table's order; keys of ``given``
    not in ``table`` are not looked at (:func:`check_known` refuses them).
    """
    for k in table:
        v = given.get(k.name)
        if v is not None:
            setattr(options, k.field, k.check(v, k.name))
    return options


def check_known(fn, table, given):
    """Python's TypeError for a keyword of ``given`` that ``table`` does not have."""
    names = {k.name for k in table}
    for name in given:
        if name not in names:
            raise TypeError(f"{fn}() got an unexpected keyword argument '{name}'")


def defaults(options, table):
    """``{keyword: the field's value}`` of a default-constructed option object (the C++ defaults)."""
    return {k.name: getattr(options, k.field) for k in table}


def with_keywords(table):
    """Decorator: give ``fn(..., *, own=..., **options)`` the signature with the keywords of
    ``table`` (keyword-only, default None) before its own keyword-only parameters."""
    def wrap(fn):
        sig = _inspect.signature(fn)
        P = _inspect.Parameter
        head = [p for p in sig.parameters.values() if p.kind in (P.POSITIONAL_ONLY, P.POSITIONAL_OR_KEYWORD)]
        own = [p for p in sig.parameters.values() if p.kind == P.KEYWORD_ONLY]
        table_kw = [P(k.name, P.KEYWORD_ONLY, default=None) for k in table]
        fn.__signature__ = sig.replace(parameters=head + table_kw + own)
        return fn
    return wrap


def study_options(options, jobs, first, last):
    """The StudyOptions of a sweep's or a Monte Carlo's run of the points [first, last) (last None: to the end)."""
    o = fill(StudyOptions(), STUDY, options)
    o.jobs, o.first = int(jobs), int(first)
    if last is not None:
        o.last = int(last)
    return o
