"""Plants: the paper's models (:func:`plant_model`, :func:`case_study_model`,
:func:`iwp_model`), the registry's builtins (:func:`plants`), equations as
strings (:func:`equations`), a Python function (:func:`callable_plant`), and
the design model of any of them (:func:`design_model`, what
:func:`adrc.design` designs for). C++ include/adrc/design/paper_plants.hpp,
include/adrc/sim/plant_registry.hpp, equations.hpp, callable_plant.hpp.
"""

import operator as _operator

import numpy as _np

from . import _adrc
from . import _arrays
from ._adrc import PlantModel, PlantSpec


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


def builtin_names():
    """The names of the registry's builtin plants."""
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


def design_model(plant, model=None, operating_point=None, Bf=None):
    """The design model: a PlantModel as is, a builtin's or a PlantSpec's design model."""
    options = model is not None or operating_point is not None or Bf is not None
    if isinstance(plant, PlantModel) or (isinstance(plant, (tuple, list)) and len(plant) == 4):
        if options:
            raise ValueError("design: model, operating_point and Bf apply to a builtin or a PlantSpec; "
                             "a PlantModel is a design model already")
        return plant if isinstance(plant, PlantModel) else plant_model(*plant)
    if isinstance(plant, str):
        if plant not in builtin_names():
            raise ValueError(f"plant must be a builtin {builtin_names()}, a PlantSpec, a PlantModel or "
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

