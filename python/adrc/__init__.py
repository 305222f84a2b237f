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

import operator as _operator
import os as _os
import warnings as _warnings

import numpy as _np

from . import _adrc
from . import _arrays
from ._result import Result, ScenarioRun
from ._sweep import SweepResult, sweep, read_table
from ._executor import IncompleteRun
from ._pareto import ParetoResult, pareto
from ._tune import TuneResult, tune
from ._robust import RobustResult, robust, worst_case
from ._analysis import (StateSpace, StabilityMargins, LoopAnalysis, LoopSystems, CaseAnalysis,
                        freqresp, hinfnorm, h2norm, poles, frequency_grid, margins, analyze)

__version__ = _adrc.__version__

Error = _adrc.Error
DesignError = _adrc.DesignError
ScenarioError = _adrc.ScenarioError
SimError = _adrc.SimError
OutputError = _adrc.OutputError
EquationError = _adrc.EquationError
TableError = _adrc.TableError
for _e in (Error, DesignError, ScenarioError, SimError, OutputError, EquationError, TableError):
    _e.__module__ = "adrc"

PlantModel = _adrc.PlantModel
Design = _adrc.Design
place_result = _adrc.place_result  # PlaceResult: K, poles, pole_error, cond, method (docs/place.md)
Controller = _adrc.Controller
Signal = _adrc.Signal
Reference = _adrc.Reference
PlantSpec = _adrc.PlantSpec
SimOptions = _adrc.SimOptions
Fault = _adrc.Fault
Scenario = _adrc.Scenario
STATUS_SATURATED = _adrc.STATUS_SATURATED
STATUS_INPUT_FAULT = _adrc.STATUS_INPUT_FAULT
STATUS_STATE_FAULT = _adrc.STATUS_STATE_FAULT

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
    "sweep", "SweepResult", "read_table", "TableError", "IncompleteRun",
    "pareto", "ParetoResult", "tune", "TuneResult",
    "robust", "RobustResult", "worst_case",
]


def _split_sys(name, args, count):
    """python-control's fn(sys, ...) form: a first argument with .A and .B."""
    if len(args) == count - 1 and hasattr(args[0], "A") and hasattr(args[0], "B"):
        return (args[0].A, args[0].B) + tuple(args[1:])
    if len(args) != count:
        raise TypeError(f"{name}() takes {count} arguments (A, B, ...), or a system and "
                        f"{count - 2} more; got {len(args)}")
    return args


def _ab(A, B):
    A = _arrays.matrix(A, "A", "square")
    B = _arrays.matrix(B, "B", "column")
    return A, B


# ---------------------------------------------------------------- Riccati, LQR

def _riccati(solve, A, B, Q, R, return_residual):
    A, B = _ab(A, B)
    Q = _arrays.matrix(Q, "Q", "square")
    R = _np.eye(B.shape[1]) if R is None else _arrays.matrix(R, "R", "square")
    X, L, G, res = solve(A, B, Q, R)
    return (X, L, G, res) if return_residual else (X, L, G)

def care(A, B, Q, R=None, *, return_residual=False):
    """Solve the continuous algebraic Riccati equation (eq. 8 of the paper).

    ``A'X + XA - XBR^{-1}B'X + Q = 0``, by SLICOT SB02OD with Newton
    refinement; the solution is verified (residual, symmetry, Hurwitz closed
    loop) before it is returned (C++: ``adrc::design::care``,
    include/adrc/design/care.hpp).

    Parameters
    ----------
    A : array_like, (n, n)
    B : array_like, (n, m); a 1-D array is one column
    Q : array_like, (n, n), symmetric; indefinite is allowed (scipy's
        ``solve_continuous_are``, MATLAB's ``icare``): the equation is solved
        whenever a stabilizing solution exists
    R : array_like, (m, m) or scalar, symmetric positive definite; default identity
    return_residual : bool, optional
        Also return the relative Riccati residual.

    Returns
    -------
    X : ndarray, (n, n)
        The stabilizing solution.
    L : ndarray, (n,), complex
        Closed-loop eigenvalues, eig(A - B G).
    G : ndarray, (m, n)
        The gain R^{-1} B' X.
    residual : float
        Only if ``return_residual``.

    Raises
    ------
    DesignError
        Q not symmetric, R not PD, no stabilizing solution (e.g. (A, B) not
        stabilizable, or Hamiltonian eigenvalues on the imaginary axis), or a
        check failed.

    Notes
    -----
    python-control's ``care`` returns the same triple ``(X, L, G)``.
    """
    return _riccati(_adrc.care, A, B, Q, R, return_residual)


def dare(A, B, Q, R=None, *, return_residual=False):
    """Solve the discrete algebraic Riccati equation.

    ``A'XA - X - A'XB(R + B'XB)^{-1}B'XA + Q = 0`` (C++:
    ``adrc::design::dare``, include/adrc/design/care.hpp).

    Parameters
    ----------
    A : array_like, (n, n)
    B : array_like, (n, m); a 1-D array is one column
    Q : array_like, (n, n), symmetric; indefinite is allowed (scipy's
        ``solve_discrete_are``): solved whenever a stabilizing solution exists
    R : array_like, (m, m) or scalar, symmetric positive definite; default identity
    return_residual : bool, optional

    Returns
    -------
    X : ndarray, (n, n)
    L : ndarray, (n,), complex
        Closed-loop eigenvalues, eig(A - B G), inside the unit circle.
    G : ndarray, (m, n)
        The gain (R + B'XB)^{-1} B'XA.
    residual : float
        Only if ``return_residual``.

    Raises
    ------
    DesignError
    """
    return _riccati(_adrc.dare, A, B, Q, R, return_residual)


def lqr(*args):
    """Linear-quadratic regulator, ``u = -K x`` (eq. 8: ``K = R^{-1} B' P``).

    ``K, P, poles = lqr(A, B, Q, R)`` or ``lqr(sys, Q, R)`` for any object with
    ``A`` and ``B`` attributes (a python-control ``StateSpace``). C++:
    ``adrc::design::lqr`` (include/adrc/design/lqr.hpp).

    Parameters
    ----------
    A : array_like, (n, n)
    B : array_like, (n, m); a 1-D array is one column (SISO)
    Q : array_like, (n, n), symmetric positive semidefinite (the LQ cost
        needs it: an indefinite Q is refused, naming its smallest eigenvalue;
        :func:`care` solves the Riccati equation of any symmetric Q)
    R : array_like, (m, m) or scalar, symmetric positive definite

    Returns
    -------
    K : ndarray, (m, n)
        State-feedback gain.
    P : ndarray, (n, n)
        Solution of the CARE.
    poles : ndarray, (n,), complex
        eig(A - B K).

    Raises
    ------
    DesignError
        With the C++ message, e.g. R not positive definite.

    Examples
    --------
    >>> import numpy as np, adrc
    >>> K, P, E = adrc.lqr([[0, 1], [1/40, 1/40]], [0, 10], np.diag([20, 1]), 100)
    >>> np.round(K, 4)
    array([[0.4497, 0.3186]])
    """
    A, B, Q, R = _split_sys("lqr", args, 4)
    A, B = _ab(A, B)
    K, P, E, _ = _adrc.lqr(A, B, _arrays.matrix(Q, "Q", "square"), _arrays.matrix(R, "R", "square"))
    return K, P, E


def dlqr(*args):
    """Discrete linear-quadratic regulator, ``u[k] = -K x[k]``.

    ``K = (R + B'PB)^{-1} B'PA`` from the DARE; ``dlqr(A, B, Q, R)`` or
    ``dlqr(sys, Q, R)``. C++: ``adrc::design::dlqr``.

    Parameters
    ----------
    A : array_like, (n, n)
    B : array_like, (n, m); a 1-D array is one column
    Q : array_like, (n, n)
    R : array_like, (m, m) or scalar

    Returns
    -------
    K : ndarray, (m, n)
    P : ndarray, (n, n)
    poles : ndarray, (n,), complex
        eig(A - B K), inside the unit circle.

    Raises
    ------
    DesignError
    """
    A, B, Q, R = _split_sys("dlqr", args, 4)
    A, B = _ab(A, B)
    K, P, E, _ = _adrc.dlqr(A, B, _arrays.matrix(Q, "Q", "square"), _arrays.matrix(R, "R", "square"))
    return K, P, E


# ------------------------------------------------------------ pole placement

def place(A, B, p):
    """Pole placement, ``eig(A - B K) = p``.

    One input: SLICOT SB01BD (the gain is unique). Several inputs: the robust
    eigenstructure assignment of Kautsky, Nichols & Van Dooren (method 0,
    which maximizes the conditioning of the closed-loop eigenvectors) and
    SB01BD both run, and the result with the better verified accuracy is
    returned; :func:`place_result` also gives the achieved poles, the
    eigenvector condition number and the method (docs/place.md).

    Parameters
    ----------
    A : array_like, (n, n)
    B : array_like, (n, m); a 1-D array is one column
    p : array_like, (n,)
        Desired poles; complex ones in conjugate pairs. Repeated poles are
        allowed (unlike ``scipy.signal.place_poles``).

    Returns
    -------
    K : ndarray, (m, n)

    Raises
    ------
    DesignError
        Uncontrollable pair, poles not closed under conjugation, or the
        placed poles not matched (tolerance ``kPlaceRtol``, place.hpp).
    """
    A, B = _ab(A, B)
    return _adrc.place(A, B, _arrays.complex_vector(p, "p"))


def acker(A, B, p):
    """Pole placement by Ackermann's formula (SISO).

    Parameters
    ----------
    A : array_like, (n, n)
    B : array_like, (n, 1) or (n,)
    p : array_like, (n,)

    Returns
    -------
    K : ndarray, (1, n)

    Raises
    ------
    DesignError
    """
    A, B = _ab(A, B)
    return _adrc.acker(A, B, _arrays.complex_vector(p, "p"))


def ctrb(A, B):
    """Controllability matrix ``[B, AB, ..., A^{n-1}B]``.

    Parameters
    ----------
    A : array_like, (n, n)
    B : array_like, (n, m); a 1-D array is one column

    Returns
    -------
    ndarray, (n, n m)
    """
    A, B = _ab(A, B)
    return _adrc.ctrb(A, B)


def obsv(A, C):
    """Observability matrix ``[C; CA; ...; CA^{n-1}]``.

    Parameters
    ----------
    A : array_like, (n, n)
    C : array_like, (r, n); a 1-D array is one row

    Returns
    -------
    ndarray, (n r, n)
    """
    A = _arrays.matrix(A, "A", "square")
    return _adrc.obsv(A, _arrays.matrix(C, "C", "row"))


def c2d(A, B, Ts, method="zoh"):
    """Discretize ``x' = A x + B u`` at period ``Ts``.

    Parameters
    ----------
    A : array_like, (n, n)
    B : array_like, (n, m); a 1-D array is one column
    Ts : float
        Sample period, > 0.
    method : {'zoh', 'euler'}
        Zero-order hold (one matrix exponential, Van Loan) or forward Euler.

    Returns
    -------
    Ad : ndarray, (n, n)
    Bd : ndarray, (n, m)

    Notes
    -----
    python-control's ``c2d`` takes a system; this takes its matrices.
    """
    A, B = _ab(A, B)
    return _adrc.c2d(A, B, _arrays.real_scalar(Ts, "Ts"), str(method))


def bandwidth_poles(omega_o, count):
    """Observer poles all at ``-omega_o`` (bandwidth parametrization, Gao 2003).

    Parameters
    ----------
    omega_o : float
        Observer bandwidth, > 0.
    count : int
        Number of poles (n + q for the ESO).

    Returns
    -------
    ndarray, (count,), complex
    """
    return _adrc.bandwidth_poles(_arrays.real_scalar(omega_o, "omega_o"), int(count))


# ---------------------------------------------------------------- models

def plant_model(A, Bu, Bf=None, C=None):
    """The plant model of eq. (1): ``x' = A x + B_u u + B_f f``, ``y = C x``.

    Parameters
    ----------
    A : array_like, (n, n)
    Bu : array_like, (n, m); a 1-D array is one column
    Bf : array_like, (n, q), optional
        The channels the extended states stand for; default ``I_n`` (the
        paper's full form, 2n ESO states). The paper's examples use the input
        channel only, e.g. ``[0, 1]``.
    C : array_like, (r, n); a 1-D array is one row. Required.

    Returns
    -------
    PlantModel
    """
    A = _arrays.matrix(A, "A", "square")
    Bu = _arrays.matrix(Bu, "Bu", "column")
    Bf = _np.eye(A.shape[0]) if Bf is None else _arrays.matrix(Bf, "Bf", "column")
    if C is None:
        raise TypeError("plant_model: C is required")
    return _adrc.PlantModel(A, Bu, Bf, _arrays.matrix(C, "C", "row"))


def case_study_model():
    """The case study's design model, eqs. (16)-(17).

    ``A = [[0, 1], [1/40, 1/40]]``, ``B_u = [0; 10]`` (the nominal gain; the
    true plant has 10.5), ``B_f = [0; 1]``, ``C = [1, 0]``.

    Returns
    -------
    PlantModel
    """
    return _adrc.plant_model("case_study")


def iwp_model(**params):
    """The inertia wheel pendulum's linear model, eq. (20) with Table 2.

    Parameters
    ----------
    **params : float
        Overrides of Table 2: m_b, m_w, l_b, l, C_b, C_w, I_b, I_w, g.

    Returns
    -------
    PlantModel
    """
    return _adrc.plant_model("iwp", **params)


def plants():
    """The builtin plants of the registry, one dict each.

    Each has ``name``, ``description``, ``reference``, ``parameters`` (a list of
    dicts with ``name``, ``unit``, ``description``, ``default``, ``range``,
    ``min``, ``max``, ``choices``, ``derived``), the channels ``states``,
    ``inputs``, ``outputs``, ``disturbances`` and ``measured`` (dicts with
    ``name``, ``unit``, ``description``) and ``analytic_model`` (whether it has
    an analytic design model). Use a name with :func:`design`,
    :func:`simulate` and ``PlantSpec.builtin(name, **parameters)``.

    Returns
    -------
    list of dict
        One per builtin, sorted by name (the C++ registry,
        include/adrc/sim/plant_registry.hpp).
    """
    return _adrc.plants()


def _builtin_names():
    return _adrc.plant_names()


def _names(x, what):
    """A list of symbol names: a str is one name."""
    if isinstance(x, str):
        return [x]
    try:
        out = list(x)
    except TypeError:
        raise TypeError(f"equations: {what} must be a list of names, got {type(x).__name__}") from None
    for k, v in enumerate(out):
        if not isinstance(v, str):
            raise TypeError(f"equations: {what}[{k}] must be a str, got {type(v).__name__}")
    return out


def equations(states, inputs, dx, y, disturbances=(), parameters=None):
    """A plant given as equations: ``dx_i/dt = f_i(t, x, u, d)``, ``y_j = h_j(x)``.

    The expressions are compiled once, here, by muparser (C++
    ``adrc::sim::equation_plant``, include/adrc/sim/equations.hpp, the same
    code as a scenario's ``[plant.equations]``): ``+ - * / ^``, comparisons,
    ``c ? a : b``, ``sin cos tan asin acos atan atan2 sinh cosh tanh exp ln
    log log2 log10 sqrt abs sign rint min max sum avg``, the constants
    ``_pi`` and ``_e``; the symbols are the states, inputs, disturbances and
    parameters by name, and ``t`` (time, in ``dx`` only).

    Parameters
    ----------
    states : list of str
        State names, in order (a str is one name).
    inputs : list of str
        Input names.
    dx : list of str or dict
        One expression per state, in the order of ``states``, or a dict
        ``{state: expression}`` with every state.
    y : list of str
        Output expressions of the states and parameters (a str is one output).
    disturbances : list of str, optional
        Disturbance input names (the channels of ``simulate(disturbance=...)``).
    parameters : dict, optional
        ``{name: value}``; :meth:`PlantSpec.with_parameters` changes them.

    Returns
    -------
    PlantSpec
        Named ``'equations'``; its channels are the names given. It has no
        analytic design model: :func:`design` linearizes it (at
        ``operating_point``, default zero).

    Raises
    ------
    EquationError
        Any fault of the text (syntax, an unknown symbol or function, a
        reserved name, a wrong number of equations), naming the equation
        (``dx.x2``, ``outputs[0]``), the 0-based position and the token. A
        non-finite value during a simulation raises it too, naming the
        equation, t and the values.

    Examples
    --------
    >>> import adrc
    >>> p = adrc.equations(["x1", "x2"], ["u"],
    ...                    ["x2", "(x1 + x2 + sin(x1) + sin(x2)) / 40 + d + b * u"],
    ...                    ["x1"], disturbances=["d"], parameters={"b": 10.5})
    >>> p.n, p.m, p.p, p.r
    (2, 1, 1, 1)
    """
    st = _names(states, "states")
    if isinstance(dx, dict):
        for k in dx:
            if k not in st:
                raise ValueError(f"equations: dx['{k}'] is not a state; the states: {', '.join(st)}")
        missing = [k for k in st if k not in dx]
        if missing:
            raise ValueError(f"equations: dx has no equation for state {', '.join(missing)} (one per state)")
        texts = [dx[k] for k in st]
    elif isinstance(dx, str):
        texts = [dx]
    else:
        try:
            texts = list(dx)
        except TypeError:
            raise TypeError("equations: dx must be a list of expressions or a dict {state: expression}, "
                            f"got {type(dx).__name__}") from None
    for k, v in enumerate(texts):
        if not isinstance(v, str):
            label = f"dx.{st[k]}" if k < len(st) else f"dx[{k}]"
            raise TypeError(f"equations: {label} must be a str, got {type(v).__name__}")
    params = []
    if parameters is not None:
        if not isinstance(parameters, dict):
            raise TypeError(f"equations: parameters must be a dict {{name: value}}, "
                            f"got {type(parameters).__name__}")
        for k, v in parameters.items():
            if not isinstance(k, str):
                raise TypeError(f"equations: parameter names must be str, got {type(k).__name__}")
            params.append((k, _arrays.real_scalar(v, f"parameters['{k}']")))
    return _adrc.equations(st, _names(inputs, "inputs"), texts, _names(y, "y"),
                           _names(disturbances, "disturbances"), params, "adrc.equations")


def _count(v, name, low):
    try:
        k = _operator.index(v)
    except TypeError:
        raise TypeError(f"callable_plant: {name} must be an int, got {type(v).__name__}") from None
    if k < low:
        raise ValueError(f"callable_plant: {name} must be >= {low}, got {k}")
    return k


def callable_plant(f, n, m, p=0, output=None, r=1):
    """A plant given as a Python function ``dx = f(t, x, u, d)``.

    The simulation calls ``f`` at every integrator stage (4 times per RK4
    step) from C++, taking the GIL for each call: a simulation of a callable
    plant does not run in parallel with other Python threads. The cost per
    call is in docs/python.md.

    Parameters
    ----------
    f : callable
        ``f(t, x, u, d)`` with ``t`` a float and ``x`` (n,), ``u`` (m,),
        ``d`` (p,) fresh float64 arrays (f may keep them); returns ``dx`` of
        shape (n,): an array, list or tuple of finite reals.
    n, m : int
        Number of states and inputs (a simulation needs n <= 12, m <= 4).
    p : int, optional
        Number of disturbance inputs (<= 8), the channels of
        ``simulate(disturbance=...)``.
    output : callable, optional
        ``y = output(x)`` of shape (r,); default ``y = x[:r]`` (computed in
        C++, no Python call).
    r : int, optional
        Number of outputs (<= 4 to simulate).

    Returns
    -------
    PlantSpec
        Named ``'callable'``, channels ``x1..``, ``u1..``, ``y1..``,
        ``d1..``; no analytic design model (:func:`design` linearizes it).

    Raises
    ------
    TypeError, ValueError
        ``f`` or ``output`` not callable, bad sizes.

    Notes
    -----
    An exception raised in ``f`` or ``output`` ends the simulation with
    :class:`SimError` naming the call (``f(t = ..., x = [...], ...)``), the
    exception and the line that raised it, chained from the original (its
    traceback is kept; ``KeyboardInterrupt`` is re-raised as it is). A
    result of the wrong shape, a non-number or a non-finite value raises
    :class:`SimError` naming the call and the entry.

    Examples
    --------
    >>> import math, adrc
    >>> def f(t, x, u, d):
    ...     return [x[1], (x[0] + x[1] + math.sin(x[0]) + math.sin(x[1])) / 40 + d[0] + 10.5 * u[0]]
    >>> p = adrc.callable_plant(f, n=2, m=1, p=1)
    """
    if not callable(f):
        raise TypeError(f"callable_plant: f must be callable, got {type(f).__name__}")
    if output is not None and not callable(output):
        raise TypeError(f"callable_plant: output must be callable or None, got {type(output).__name__}")
    return _adrc.callable_plant(f, _count(n, "n", 1), _count(m, "m", 1), _count(p, "p", 0), output,
                                _count(r, "r", 1))


def _operating_point(op, spec):
    """(x, u, d) from None, a dict with keys x, u, d, or a tuple (x, u, d); missing parts are None (zero)."""
    if op is None:
        return None, None, None
    if isinstance(op, dict):
        for k in op:
            if k not in ("x", "u", "d"):
                raise ValueError(f"operating_point: unknown key '{k}', expected 'x', 'u', 'd'")
        parts = [op.get("x"), op.get("u"), op.get("d")]
    elif isinstance(op, (tuple, list)) and len(op) == 3:
        parts = list(op)
    else:
        raise TypeError("operating_point must be a dict {'x': ..., 'u': ..., 'd': ...} or a tuple (x, u, d), "
                        f"got {type(op).__name__}" + (f" of length {len(op)}" if isinstance(op, (tuple, list)) else ""))
    sizes = (spec.n, spec.m, spec.p)
    return tuple(None if v is None else _arrays.vector(v, f"operating_point {k}", size)
                 for v, k, size in zip(parts, "xud", sizes))


def _plant(plant, model=None, operating_point=None, Bf=None):
    """The design model: a PlantModel as is, a builtin's or a PlantSpec's design model."""
    options = model is not None or operating_point is not None or Bf is not None
    if isinstance(plant, PlantModel) or (isinstance(plant, (tuple, list)) and len(plant) == 4):
        if options:
            raise ValueError("design: model, operating_point and Bf apply to a builtin or a PlantSpec; "
                             "a PlantModel is a design model already")
        return plant if isinstance(plant, PlantModel) else plant_model(*plant)
    if isinstance(plant, str):
        if plant not in _builtin_names():
            raise ValueError(f"plant must be a builtin {_builtin_names()}, a PlantSpec, a PlantModel or "
                             f"(A, Bu, Bf, C), got '{plant}'")
        if not options:
            return _adrc.plant_model(plant)
        plant = PlantSpec.builtin(plant)
    if isinstance(plant, PlantSpec):
        x, u, d = _operating_point(operating_point, plant)
        bf = None if Bf is None else _arrays.matrix(Bf, "Bf", "column")
        return plant.design_model("" if model is None else str(model), x, u, d, bf)
    raise TypeError("plant must be a PlantModel, a builtin's name, a PlantSpec or a tuple (A, Bu, Bf, C), "
                    f"got {type(plant).__name__}")


# ---------------------------------------------------------------- ADRC design

def design(plant, Q, R, observer=None, Gamma=None, Ts=None, *, L=None, u_min=None, u_max=None,
           acts_on="estimate", discretization="euler", form="predictor", model=None,
           operating_point=None, Bf=None):
    """The error-based ADRC design of the paper, eqs. (3)-(8).

    LQ feedback from the CARE, the GESO gain L, the compensator
    ``u_D = Pi(-Gamma e^ - e^_{n+1..})`` with ``Pi = (B_u'B_u)^{-1}B_u'``, and
    the total feedback ``u = sat(-F e^ - G x)``; every assumption is checked.
    C++: ``adrc::design::design`` (include/adrc/design/design.hpp).

    Parameters
    ----------
    plant : PlantModel, str, PlantSpec or tuple (A, Bu, Bf, C)
        A design model, or a plant whose design model is used: a builtin's
        name (:func:`plants`), or a :class:`PlantSpec` (a builtin with
        parameters, :func:`equations`, :func:`callable_plant`).
    Q : array_like, (n, n)
        LQ state weight, >= 0.
    R : array_like, (m, m) or scalar
        LQ input weight, > 0.
    observer : float or array_like
        A number is the observer bandwidth omega_o (all n + q poles at
        -omega_o); an array gives the n + q poles of ``A~ - L C~``.
    Gamma : array_like, (n, n), optional
        The compensator gain, >= 0; default 0 (conventional ADRC).
    Ts : float, optional
        Sample period. If given, the ESO is discretized and the design can
        drive a :class:`Controller`; ``None`` is a continuous design.
    L : array_like, (n+q, r), optional
        The observer gain given directly, instead of ``observer``.
    u_min, u_max : array_like, (m,), optional
        Input limits (both or neither).
    acts_on : {'estimate', 'measured'}
        Gamma acts on the ESO estimate (eq. 7) or on a measured state (eq. 23).
    discretization : {'euler', 'zoh', 'matched'}
        ESO discretization when ``Ts`` is set (docs/discretization.md).
    form : {'predictor', 'current'}
        Discrete ESO form.
    model : {'analytic', 'linearized'}, optional
        For a builtin or a PlantSpec: its analytic design model, or the
        linearization of its dynamics (design::linearize, central
        differences with Richardson extrapolation). Default: analytic if the
        plant has one, else linearized (as ``[plant] model`` in a scenario).
    operating_point : dict or tuple, optional
        Where to linearize: ``{'x': x, 'u': u, 'd': d}`` (missing parts zero)
        or a tuple ``(x, u, d)``; default all zero.
    Bf : array_like, (n, q), optional
        The linearized model's B_f; default a unit column on every row
        where B_u is nonzero (the input's channels, ``sim::input_channels``).

    Returns
    -------
    Design
        Attributes: ``K`` (m, n), ``P``, ``lq_poles``, ``L`` (n+q, r),
        ``observer_poles``, ``Pi``, ``Gamma``, ``Gamma_effective``, ``F``
        (m, n+q), ``G``, ``closed_loop_poles``, ``slowest_rate``, ``Ts``,
        ``sampled_poles``, ``spectral_radius``, ``eso``, ``checks`` and
        ``warnings``.

    Raises
    ------
    DesignError
        A failed assumption (controllability, observability, Q, R, Gamma,
        observer stability), with the C++ message naming the numbers.

    Examples
    --------
    >>> import numpy as np, adrc
    >>> d = adrc.design("case_study", np.diag([20, 1]), 100, observer=[-400] * 3,
    ...                 Gamma=np.diag([1, 10]), u_min=[-10], u_max=[10])
    >>> d.F.round(4)
    array([[0.4497, 1.3186, 0.1   ]])
    """
    p = _plant(plant, model, operating_point, Bf)
    n, m = p.n, p.m
    Q = _arrays.matrix(Q, "Q", "square")
    R = _arrays.matrix(R, "R", "square")
    poles = bandwidth = gain = None
    if L is not None:
        if observer is not None:
            raise ValueError("design: give observer (poles or bandwidth) or L, not both")
        gain = _arrays.matrix(L, "L", "column")
    elif observer is None:
        raise ValueError("design: observer is required: a bandwidth omega_o, n+q poles, or L=...")
    elif _np.ndim(observer) == 0 and not isinstance(observer, complex):
        bandwidth = _arrays.real_scalar(observer, "observer")
    else:
        poles = _arrays.complex_vector(observer, "observer")
    G = _np.zeros((n, n)) if Gamma is None else _arrays.matrix(Gamma, "Gamma", "square")
    if (u_min is None) != (u_max is None):
        raise ValueError("design: give both u_min and u_max, or neither")
    lo = _np.zeros(0) if u_min is None else _arrays.vector(u_min, "u_min", m)
    hi = _np.zeros(0) if u_max is None else _arrays.vector(u_max, "u_max", m)
    ts = None if Ts is None else _arrays.real_scalar(Ts, "Ts")
    return _adrc.design(p, Q, R, poles, bandwidth, gain, G, str(acts_on), lo, hi, ts,
                        str(discretization), str(form))


Controller.__doc__ = """The runtime controller, ``core::Controller`` (include/adrc/core/controller.hpp).

The same header-only code that runs on the microcontroller: per sample, one
observer update, one matrix-vector product and the saturation. ``step`` never
raises on bad numbers; a non-finite measurement holds the last output and
sets :attr:`fault`.

Parameters
----------
design : Design
    A sampled design (``design(..., Ts=...)``) with n <= 12 plant states,
    q <= 4 extended states, m <= 4 inputs and r <= 4 outputs (SISO designs
    with n <= 4, q <= n run at their own sizes, the others zero-padded, with
    the same u); larger ones raise DesignError naming the sizes.

Notes
-----
``u = c.step(y, r)`` feeds the core the measured output error ``y - r``
(the paper's error-based form, eq. 2: the core regulates e = y - r to zero),
updates the ESO and returns the saturated input u, which it also feeds back
into the ESO. ``step(y, r, x, x_ref=None)`` is for designs whose Gamma acts
on the measured state (``acts_on='measured'``, eq. 23): the core gets the
measured state error ``x - x_ref``. After each step, :attr:`status` holds
the core's status bits (``STATUS_SATURATED``, ``STATUS_INPUT_FAULT``,
``STATUS_STATE_FAULT``), :attr:`saturated` and :attr:`fault` the flags.
``reset(xhat0=None, u0=0.0)`` sets the estimate and the held output.
:attr:`state` is the ESO estimate (n + q,); :attr:`n`, :attr:`q`,
:attr:`m`, :attr:`r` are the design's sizes.

For MIMO designs ``y`` and ``r`` are sequences or arrays of r numbers (a
number as ``r`` is every output's reference), ``x`` and ``x_ref`` of n,
``xhat0`` of n + q and ``u0`` of m (or one number for all); ``step`` and
:attr:`held_output` return an array (m,), a float when m = 1. A wrong size
raises ValueError naming the argument and both shapes, a non-number
TypeError.

Examples
--------
>>> import numpy as np, adrc
>>> d = adrc.design("case_study", np.diag([20, 1]), 100, observer=[-400] * 3,
...                 Ts=1e-3, u_min=[-10], u_max=[10])
>>> c = adrc.Controller(d)
>>> u = c.step(0.1, 0.0)
"""


# ---------------------------------------------------------------- simulation

def _signals(x, name, kind=Signal):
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


# The keywords of simulate() that set a SimOptions field: None means the
# C++ default (a default-constructed adrc::sim::SimOptions, read below), or
# the scenario's value for simulate(scenario, ...).
_SIM_KEYWORDS = ("T", "h", "integrator", "rtol", "atol", "mode", "one_sample_delay", "input_delay", "x0", "xhat0",
                 "disturbance", "output_noise", "state_noise", "reference", "record_every", "settle",
                 "settle_absolute", "divergence_bound", "faults")
_MODES = ("auto", "continuous", "sampled")


def _set_mode(o, mode):
    m = str(mode)
    if m == "automatic":
        _warnings.warn("simulate: mode='automatic' is spelled 'auto' (as in scenario files and the CLI)",
                       DeprecationWarning, stacklevel=3)
        m = "auto"
    if m not in _MODES:
        raise ValueError(f"mode must be one of {', '.join(repr(k) for k in _MODES)}, got '{m}'")
    o.mode = m


def _options(o, kw):
    """Set the given (not None) simulate() keywords kw on SimOptions o."""
    scalar = {"T": "T", "h": "h", "rtol": "rtol", "atol": "atol", "settle": "settle_relative",
              "settle_absolute": "settle_absolute", "divergence_bound": "divergence_bound",
              "input_delay": "input_delay"}
    for k, v in kw.items():
        if v is None:
            continue
        if k in scalar:
            setattr(o, scalar[k], _arrays.real_scalar(v, k))
        elif k == "integrator":
            o.integrator = str(v)
        elif k == "mode":
            _set_mode(o, v)
        elif k == "one_sample_delay":
            o.one_sample_delay = bool(v)
        elif k in ("x0", "xhat0"):
            setattr(o, k, list(_arrays.vector(v, k)))
        elif k in ("disturbance", "output_noise", "state_noise"):
            setattr(o, k, _signals(v, k))
        elif k == "reference":
            o.reference = _signals(v, k, Reference)
        elif k == "faults":
            o.faults = _faults(v)
        elif k == "record_every":
            try:
                every = _operator.index(v)
            except TypeError:
                raise TypeError(f"record_every must be an int, got {type(v).__name__}") from None
            if every < 0:
                raise ValueError(f"record_every must be >= 0, got {v}")
            o.record_every = every
    return o


def _faults(v):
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
                raise TypeError(f"faults[{i}]: {e}") from None
        else:
            raise TypeError(f"faults[{i}]: expected an adrc.Fault or a dict, got {type(f).__name__}")
    return out


def _sim_defaults():
    """The C++ defaults of the simulate() keywords, for its docstring."""
    o = SimOptions()
    return {"T": o.T, "h": o.h, "integrator": o.integrator, "rtol": o.rtol, "atol": o.atol,
            "mode": o.mode, "one_sample_delay": o.one_sample_delay, "input_delay": o.input_delay,
            "record_every": o.record_every, "settle": o.settle_relative,
            "settle_absolute": o.settle_absolute, "divergence_bound": o.divergence_bound}


def _scenario(s):
    if isinstance(s, Scenario):
        return s
    if isinstance(s, (str, _os.PathLike)):
        return load_scenario(s)
    raise TypeError(f"expected a Scenario or a scenario file path, got {type(s).__name__}")


def simulate(plant, design=None, *, T=None, h=None, integrator=None, rtol=None, atol=None, mode=None,
             one_sample_delay=None, input_delay=None, x0=None, xhat0=None, disturbance=None, output_noise=None,
             state_noise=None, reference=None, record_every=None, settle=None, settle_absolute=None,
             divergence_bound=None, faults=None, gamma=None, case=None):
    """Simulate a closed loop: a true plant under an ADRC design.

    Two forms:

    * ``simulate(plant, design, T=..., disturbance=..., ...)``: the true plant
      under ``design``; C++ ``adrc::sim::simulate``
      (include/adrc/sim/simulate.hpp).
    * ``simulate(scenario, gamma=NAME, case=NAME)``: one cell of a scenario
      file's [simulation] table (a path or a :class:`Scenario`); C++
      ``adrc::report::run_scenario``. ``gamma`` and ``case`` (the disturbance
      case) may be omitted when the scenario has only one of them. Options
      given here override the scenario's (except ``disturbance``: the case
      gives it).

    Every option left ``None`` takes the C++ default (``adrc::sim::SimOptions``,
    include/adrc/sim/options.hpp; the values below are read from it), or the
    scenario's value. The GIL is released while C++ simulates (a
    :func:`callable_plant` takes it back for each call of its function).

    Parameters
    ----------
    plant : str, PlantSpec, PlantModel, callable, Scenario or path
        A builtin's name (:func:`plants`); a :class:`PlantSpec`
        (``PlantSpec.builtin(name, **parameters)``, :func:`equations`,
        :func:`callable_plant`); a :class:`PlantModel` (an LTI truth); a
        function ``f(t, x, u, d) -> dx``, as ``callable_plant(f, n, m, p)``
        with n, m and y = x[:r] from the design and p the number of
        ``disturbance`` signals; or a scenario.
    design : Design
        Continuous designs run continuously, sampled ones through the
        runtime :class:`Controller` with a zero-order hold (``mode``).
    T, h : float
        End time and step [s]; the grid also lands on every breakpoint.
        Default {T} and {h}.
    integrator : {{'rk4', 'dopri5'}}
        Default '{integrator}'.
    rtol, atol : float
        dopri5 only; default {rtol} and {atol}.
    mode : {{'auto', 'continuous', 'sampled'}}
        'auto': sampled if the design has Ts, else continuous (the
        scenario files' ``controller``). Default '{mode}'.
    one_sample_delay : bool
        Sampled: u computed at t_k applied from t_{{k+1}}. Default {one_sample_delay}.
    input_delay : float
        Sampled: a further input delay in s, any value >= 0 (u computed at
        t_k is applied from t_k + input_delay). Default {input_delay}.
    x0 : array_like, optional
        Plant initial state (the state error for the paper's plants); default zero.
    xhat0 : array_like, optional
        ESO initial state (n + q); default zero.
    disturbance, output_noise, state_noise : Signal or list of Signal
        One per channel; default none (zero).
    reference : Reference or list of Reference
        The reference v(t) of each output (one per output); default none:
        regulation, v = 0. The controller sees y - v and the state error
        x - r, r the design model's state with outputs v and their
        derivatives (docs/scenarios.md, [simulation.reference]).
    record_every : int
        Trace every k-th grid point, plus t = 0 and T; 0: no trace (only
        the metrics). Default {record_every}, as in C++ and scenario files:
        give ``record_every=1`` (or more) for ``r.t``, ``r.y``, ... and
        :mod:`adrc.plot`.
    settle, settle_absolute : float
        Settling band: absolute if > 0, else relative to the peak |e|.
        Default {settle} and {settle_absolute}.
    divergence_bound : float
        A state beyond it ends the run with SimError. Default {divergence_bound}.
    faults : list of Fault or dict
        Sampled only: sensor and actuator faults in time windows,
        ``Fault(kind, start, end=inf, on='', channel=0, value=nan, every=0)``
        or a dict of the same keys (docs/scenarios.md, [[simulation.fault]]).
        The metrics ``input_fault_time``, ``state_fault_time`` and
        ``recovery_time`` (NaN without faults) say what they did.

    Returns
    -------
    Result
        Traces ``t`` (N,), ``x`` (N, nx), ``y`` (N, ny), ``v`` (N, ny), ``ehat`` (N, n+q),
        ``u`` (N, nu), ``d`` (N, nd), ``saturated`` (N,) as ndarrays (N = 0
        without a trace); metrics ``iae``, ``ise``, ``itae``, ``peak_abs_e``,
        ``settling_time``, the step metrics ``rise_time``, ``overshoot``,
        ``setpoint_settling_time`` (NaN without a step) and
        ``steady_state_error``, ``int_abs_u``, ``int_u2``, ``max_abs_u`` (per
        channel, ndarrays) and ``saturated_fraction``.

    Raises
    ------
    SimError
        Bad options, a diverged run, or a callable plant's error.
    EquationError
        An equation plant evaluated to a non-finite value.
    ScenarioError
        A scenario run (errors carry the file and case names).
    """
    kw = {"T": T, "h": h, "integrator": integrator, "rtol": rtol, "atol": atol, "mode": mode,
          "one_sample_delay": one_sample_delay, "input_delay": input_delay, "x0": x0, "xhat0": xhat0, "disturbance": disturbance,
          "output_noise": output_noise, "state_noise": state_noise, "reference": reference,
          "record_every": record_every,
          "settle": settle, "settle_absolute": settle_absolute, "divergence_bound": divergence_bound,
          "faults": faults}
    if isinstance(plant, (Scenario, str, _os.PathLike)) and plant not in _builtin_names():
        if design is not None:
            raise TypeError("simulate(scenario, ...) takes no design: the scenario designs its Gamma cases")
        if disturbance is not None:
            raise TypeError("simulate(scenario, ...) takes no disturbance: choose a disturbance case with case=")
        s = _scenario(plant)
        sel = s.select([gamma] if gamma is not None else [], [case] if case is not None else [])
        if sel.has_simulation:
            sel.options = _options(sel.options, kw)
        run = run_scenario(sel, record=sel.has_simulation and sel.options.record_every > 0)
        if len(run.results) != 1:
            raise ValueError(f"{s.source}: {len(run.results)} cells; choose one with gamma= "
                             f"{[c[0] for c in s.cases]} and case= {s.disturbances}")
        return run.results[0]
    if gamma is not None or case is not None:
        raise TypeError("simulate: gamma= and case= choose a scenario's cell; the plant here is not a scenario")
    if not isinstance(design, Design):
        raise TypeError(f"simulate: design must be an adrc.Design, got {type(design).__name__}")
    if isinstance(plant, str):
        spec = PlantSpec.builtin(plant)
    elif isinstance(plant, PlantSpec):
        spec = plant
    elif isinstance(plant, PlantModel):
        spec = PlantSpec.lti(plant, _np.zeros((0, 0)))
    elif callable(plant):
        spec = callable_plant(plant, design.n, design.m, len(_signals(disturbance, "disturbance")), r=design.r)
    else:
        raise TypeError("simulate: plant must be a builtin's name, a PlantSpec, a PlantModel, a function "
                        f"f(t, x, u, d) or a scenario, got {type(plant).__name__}")
    o = _options(SimOptions(), kw)
    return Result(_adrc.simulate(spec, design, o), design=design)


simulate.__doc__ = simulate.__doc__.format(**_sim_defaults())


def load_scenario(path):
    """Load a scenario file (TOML, docs/scenarios.md); C++ ``adrc::io::load_scenario``.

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

    C++ ``adrc::report::run_scenario`` (include/adrc/studies/run.hpp), the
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
    s = _scenario(scenario)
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
    return _Reproduction(r)


class _Reproduction:
    """The result of :func:`reproduce`."""

    def __init__(self, r):
        import json
        self.text = r["text"]
        self.json_text = r["json"]
        self.json = json.loads(r["json"])
        self.markdown = r["markdown"]
        self.case_study = ScenarioRun(r["case_study"])
        self.iwp = ScenarioRun(r["iwp"])

    def __repr__(self):
        return f"Reproduction({len(self.case_study.results) + len(self.iwp.results)} simulations)"


def __getattr__(name):
    if name == "plot":  # lazy: matplotlib is slow to import and optional
        import importlib
        return importlib.import_module(".plot", __name__)
    raise AttributeError(f"module 'adrc' has no attribute '{name}'")
