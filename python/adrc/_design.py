"""The ADRC design of the paper, :func:`design` (C++ ``adrc::design::design``,
include/adrc/design/design.hpp): the arguments fill one ``DesignSpec``
(src/python/bind_options.cpp), which crosses into C++ whole.
"""

import numpy as _np

from . import _adrc
from . import _arrays
from ._plants import design_model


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
    s = _adrc.DesignSpec()
    s.plant = p = design_model(plant, model, operating_point, Bf)
    n, m = p.n, p.m
    s.Q = _arrays.matrix(Q, "Q", "square")
    s.R = _arrays.matrix(R, "R", "square")
    if L is not None:
        if observer is not None:
            raise ValueError("design: give observer (poles or bandwidth) or L, not both")
        s.observer_gain = _arrays.matrix(L, "L", "column")
    elif observer is None:
        raise ValueError("design: observer is required: a bandwidth omega_o, n+q poles, or L=...")
    elif _np.ndim(observer) == 0 and not isinstance(observer, complex):
        s.observer_bandwidth = _arrays.real_scalar(observer, "observer")
    else:
        s.observer_poles = _arrays.complex_vector(observer, "observer")
    s.Gamma = _np.zeros((n, n)) if Gamma is None else _arrays.matrix(Gamma, "Gamma", "square")
    if (u_min is None) != (u_max is None):
        raise ValueError("design: give both u_min and u_max, or neither")
    if u_min is not None:
        s.u_min = _arrays.vector(u_min, "u_min", m)
        s.u_max = _arrays.vector(u_max, "u_max", m)
    s.Ts = None if Ts is None else _arrays.real_scalar(Ts, "Ts")
    s.acts_on = str(acts_on)
    s.discretization = str(discretization)
    s.form = str(form)
    return _adrc.design(s)
