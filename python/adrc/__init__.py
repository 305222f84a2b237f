"""adrc: Active Disturbance Rejection Control for numpy users.

A thin layer over the C++ library (Kang, Paek & Rim (2022), "A Novel Design
of Disturbance Compensator in ADRC"): every number comes from the same C++
code the command-line tool ``adrc`` and the embedded runtime use.

Design functions follow python-control's names and conventions:
:func:`lqr`, :func:`dlqr`, :func:`care`, :func:`dare`, :func:`place`,
:func:`acker`, :func:`ctrb`, :func:`obsv`, :func:`c2d`; the ADRC design is
:func:`design`, the runtime controller :class:`Controller`, simulation
:func:`simulate` and :func:`run_scenario`, figures :mod:`adrc.plot`.

Errors of the C++ library arrive as :class:`DesignError`,
:class:`ScenarioError`, :class:`SimError` (subclasses of :class:`Error`, a
``ValueError``) with the C++ message; a wrong shape or dtype is a
``ValueError`` or ``TypeError`` raised before C++ is called.
"""

import os as _os

import numpy as _np

from . import _adrc
from . import _arrays
from ._result import Result, ScenarioRun

__version__ = _adrc.__version__

Error = _adrc.Error
DesignError = _adrc.DesignError
ScenarioError = _adrc.ScenarioError
SimError = _adrc.SimError
OutputError = _adrc.OutputError
for _e in (Error, DesignError, ScenarioError, SimError, OutputError):
    _e.__module__ = "adrc"

PlantModel = _adrc.PlantModel
Design = _adrc.Design
Controller = _adrc.Controller
Signal = _adrc.Signal
PlantSpec = _adrc.PlantSpec
SimOptions = _adrc.SimOptions
Scenario = _adrc.Scenario
STATUS_SATURATED = _adrc.STATUS_SATURATED
STATUS_INPUT_FAULT = _adrc.STATUS_INPUT_FAULT
STATUS_STATE_FAULT = _adrc.STATUS_STATE_FAULT

__all__ = [
    "Error", "DesignError", "ScenarioError", "SimError", "OutputError",
    "care", "dare", "lqr", "dlqr", "place", "acker", "ctrb", "obsv", "c2d",
    "bandwidth_poles", "plant_model", "case_study_model", "iwp_model", "plants",
    "design", "Design", "PlantModel", "Controller",
    "Signal", "PlantSpec", "SimOptions", "simulate", "Result",
    "Scenario", "load_scenario", "parse_scenario", "run_scenario", "ScenarioRun",
    "reproduce",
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
    Q : array_like, (n, n), symmetric positive semidefinite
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
        Q not PSD, R not PD, (A, B) not stabilizable, or a check failed.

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
    Q : array_like, (n, n), symmetric positive semidefinite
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
    Q : array_like, (n, n), symmetric positive semidefinite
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
    """Pole placement, ``eig(A - B K) = p`` (SLICOT SB01BD, MIMO).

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
    """
    return _adrc.plants()


def _builtin_names():
    return _adrc.plant_names()


def _plant(plant):
    if isinstance(plant, PlantModel):
        return plant
    if isinstance(plant, str):
        if plant in _builtin_names():
            return _adrc.plant_model(plant)
        raise ValueError(f"plant must be a builtin {_builtin_names()}, a PlantModel or (A, Bu, Bf, C), "
                         f"got '{plant}'")
    if isinstance(plant, (tuple, list)) and len(plant) == 4:
        return plant_model(*plant)
    raise TypeError("plant must be a PlantModel, a builtin's name or a tuple (A, Bu, Bf, C), "
                    f"got {type(plant).__name__}")


# ---------------------------------------------------------------- ADRC design

def design(plant, Q, R, observer=None, Gamma=None, Ts=None, *, L=None, u_min=None, u_max=None,
           acts_on="estimate", discretization="euler", form="predictor"):
    """The error-based ADRC design of the paper, eqs. (3)-(8).

    LQ feedback from the CARE, the GESO gain L, the compensator
    ``u_D = Pi(-Gamma e^ - e^_{n+1..})`` with ``Pi = (B_u'B_u)^{-1}B_u'``, and
    the total feedback ``u = sat(-F e^ - G x)``; every assumption is checked.
    C++: ``adrc::design::design`` (include/adrc/design/design.hpp).

    Parameters
    ----------
    plant : PlantModel, 'case_study', 'iwp' or tuple (A, Bu, Bf, C)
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
    p = _plant(plant)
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
    A sampled design (``design(..., Ts=...)``) with m = r = 1 and
    n = 1..4, q = 1..n (the sizes compiled into the module); other sizes
    raise DesignError.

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
:attr:`state` is the ESO estimate (n + q,).

Examples
--------
>>> import numpy as np, adrc
>>> d = adrc.design("case_study", np.diag([20, 1]), 100, observer=[-400] * 3,
...                 Ts=1e-3, u_min=[-10], u_max=[10])
>>> c = adrc.Controller(d)
>>> u = c.step(0.1, 0.0)
"""


# ---------------------------------------------------------------- simulation

def _signals(x, name):
    if x is None:
        return []
    if isinstance(x, Signal):
        return [x]
    out = list(x)
    for s in out:
        if not isinstance(s, Signal):
            raise TypeError(f"{name} must be a Signal or a list of Signals (one per channel), "
                            f"got {type(s).__name__}")
    return out


def _options(T, h, integrator, rtol, atol, mode, one_sample_delay, x0, xhat0, disturbance,
             output_noise, state_noise, record_every, settle, settle_absolute, divergence_bound):
    o = SimOptions()
    o.T = _arrays.real_scalar(T, "T")
    o.h = _arrays.real_scalar(h, "h")
    o.integrator = str(integrator)
    o.rtol = _arrays.real_scalar(rtol, "rtol")
    o.atol = _arrays.real_scalar(atol, "atol")
    o.mode = str(mode)
    o.one_sample_delay = bool(one_sample_delay)
    o.x0 = [] if x0 is None else list(_arrays.vector(x0, "x0"))
    o.xhat0 = [] if xhat0 is None else list(_arrays.vector(xhat0, "xhat0"))
    o.disturbance = _signals(disturbance, "disturbance")
    o.output_noise = _signals(output_noise, "output_noise")
    o.state_noise = _signals(state_noise, "state_noise")
    if int(record_every) < 0:
        raise ValueError(f"record_every must be >= 0, got {record_every}")
    o.record_every = int(record_every)
    o.settle_relative = _arrays.real_scalar(settle, "settle")
    o.settle_absolute = _arrays.real_scalar(settle_absolute, "settle_absolute")
    o.divergence_bound = _arrays.real_scalar(divergence_bound, "divergence_bound")
    return o


def _scenario(s):
    if isinstance(s, Scenario):
        return s
    if isinstance(s, (str, _os.PathLike)):
        return load_scenario(s)
    raise TypeError(f"expected a Scenario or a scenario file path, got {type(s).__name__}")


def simulate(plant, design=None, *, T=10.0, h=1e-4, integrator="rk4", rtol=1e-8, atol=1e-10,
             mode="automatic", one_sample_delay=False, x0=None, xhat0=None, disturbance=None,
             output_noise=None, state_noise=None, record_every=1, settle=0.02,
             settle_absolute=0.0, divergence_bound=1e6, gamma=None, case=None):
    """Simulate a closed loop: a true plant under an ADRC design.

    Two forms:

    * ``simulate(plant, design, T=..., disturbance=..., ...)``: the true plant
      (``'case_study'``, a :class:`PlantSpec` or a :class:`PlantModel`, an
      LTI truth) under ``design``; C++ ``adrc::sim::simulate``
      (include/adrc/sim/simulate.hpp).
    * ``simulate(scenario, gamma=NAME, case=NAME)``: one cell of a scenario
      file's [simulation] table (a path or a :class:`Scenario`); C++
      ``adrc::report::run_scenario``. ``gamma`` and ``case`` (the disturbance
      case) may be omitted when the scenario has only one of them.

    The GIL is released while C++ simulates.

    Parameters
    ----------
    plant : str, PlantSpec, PlantModel, Scenario or path
    design : Design
        Continuous designs run continuously, sampled ones through the
        runtime :class:`Controller` with a zero-order hold (``mode``).
    T, h : float
        End time and step [s]; the grid also lands on every breakpoint.
    integrator : {'rk4', 'dopri5'}
    rtol, atol : float
        dopri5 only.
    mode : {'automatic', 'continuous', 'sampled'}
    one_sample_delay : bool
        Sampled: u computed at t_k applied from t_{k+1}.
    x0 : array_like, optional
        Plant initial state (the state error for the paper's plants).
    xhat0 : array_like, optional
        ESO initial state (n + q).
    disturbance, output_noise, state_noise : Signal or list of Signal
        One per channel.
    record_every : int
        Trace every k-th grid point (0: no trace).
    settle, settle_absolute : float
        Settling band: absolute if > 0, else relative to the peak |e|.
    divergence_bound : float

    Returns
    -------
    Result
        Traces ``t`` (N,), ``x`` (N, nx), ``y`` (N, ny), ``ehat`` (N, n+q),
        ``u`` (N, nu), ``d`` (N, nd), ``saturated`` (N,) as ndarrays; metrics
        ``iae``, ``ise``, ``itae``, ``peak_abs_e``, ``settling_time``,
        ``int_abs_u``, ``int_u2``, ``max_abs_u`` (per channel, ndarrays) and
        ``saturated_fraction``.

    Raises
    ------
    SimError
        Bad options or a diverged run.
    ScenarioError
        A scenario run (errors carry the file and case names).
    """
    if isinstance(plant, (Scenario, str, _os.PathLike)) and plant not in _builtin_names():
        if design is not None:
            raise TypeError("simulate(scenario, ...) takes no design: the scenario designs its Gamma cases")
        s = _scenario(plant)
        sel = s.select([gamma] if gamma is not None else [], [case] if case is not None else [])
        run = run_scenario(sel, record=record_every > 0)
        if len(run.results) != 1:
            raise ValueError(f"{s.source}: {len(run.results)} cells; choose one with gamma= "
                             f"{[c[0] for c in s.cases]} and case= {s.disturbances}")
        return run.results[0]
    if not isinstance(design, Design):
        raise TypeError(f"simulate: design must be an adrc.Design, got {type(design).__name__}")
    if isinstance(plant, str):
        spec = PlantSpec.builtin(plant)
    elif isinstance(plant, PlantSpec):
        spec = plant
    elif isinstance(plant, PlantModel):
        spec = PlantSpec.lti(plant, _np.zeros((0, 0)))
    else:
        raise TypeError("simulate: plant must be a builtin's name, a PlantSpec, a PlantModel or a scenario, "
                        f"got {type(plant).__name__}")
    o = _options(T, h, integrator, rtol, atol, mode, one_sample_delay, x0, xhat0, disturbance,
                 output_noise, state_noise, record_every, settle, settle_absolute, divergence_bound)
    return Result(_adrc.simulate(spec, design, o), design=design)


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

    C++ ``adrc::report::run_scenario`` (include/adrc/report/run.hpp), the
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
