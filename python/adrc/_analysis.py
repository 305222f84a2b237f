"""Loop analysis: state-space systems, frequency responses, norms, margins and
``adrc analyze`` (C++ include/adrc/design/state_space.hpp, norms.hpp,
margins.hpp, ss_margins.hpp, loop_analysis.hpp; src/report/loop_report.cpp).
Re-exported by the package: use ``adrc.StateSpace``, ``adrc.analyze``, ...
"""

import numpy as np

from . import _adrc
from . import _arrays
from ._scenario import as_scenario

StateSpace = _adrc.StateSpace
StabilityMargins = _adrc.StabilityMargins
LoopAnalysis = _adrc.LoopAnalysis
LoopSystems = _adrc.LoopSystems
CaseAnalysis = _adrc.CaseAnalysis


def _state_space_arguments(A, B, C, D, Ts):
    """StateSpace(A, B, C, D=0, Ts=0)'s arguments as C++ takes them, read as python-control reads them.

    Called by the C++ constructor (src/python/bind_analysis.cpp, which holds
    the class's docstring): A square, a 1-D B one column, a 1-D C one row, a
    scalar 0 as D the zero matrix; a ValueError naming the matrix otherwise.
    """
    A = _arrays.matrix(A, "A", "square")
    B = _arrays.matrix(B, "B", "column")
    C = _arrays.matrix(C, "C", "row")
    if np.ndim(D) == 0 and np.all(np.asarray(D) == 0):
        D = np.zeros((C.shape[0], B.shape[1]))
    D = _arrays.matrix(D, "D", "row" if C.shape[0] == 1 else "column")
    if D.shape != (C.shape[0], B.shape[1]):
        raise ValueError(f"StateSpace: D must have shape (outputs, inputs) = {(C.shape[0], B.shape[1])} "
                         f"from C and B, got {D.shape}")
    return A, B, C, D, _arrays.real_scalar(Ts, "Ts")


def _system(sys, fn):
    if not isinstance(sys, StateSpace):
        raise TypeError(f"{fn}: sys must be an adrc.StateSpace, got {type(sys).__name__}")
    return sys


def _frequencies(w, fn):
    w = _arrays.vector(w, "w")
    bad = np.flatnonzero(~np.isfinite(w))
    if bad.size:
        raise ValueError(f"{fn}: w must be finite frequencies [rad/s], got w[{bad[0]}] = {w[bad[0]]}")
    return w


def freqresp(sys, w):
    """Frequency response ``G(jw)``, or ``G(e^{jw Ts})`` for a discrete system.

    C++ ``adrc::design::FrequencyResponse`` (a Hessenberg form of A, then one
    solve per frequency), as MATLAB's ``freqresp``.

    Parameters
    ----------
    sys : StateSpace
    w : array_like, (N,)
        Frequencies [rad/s] (also for a discrete system), finite.

    Returns
    -------
    ndarray, complex, (N, outputs, inputs)
        Infinite entries at a pole.
    """
    return _adrc.freqresp(_system(sys, "freqresp"), _frequencies(w, "freqresp"))


def hinfnorm(sys):
    """H-infinity norm and where it is reached (C++ ``adrc::design::hinfnorm``, SLICOT AB13DD).

    Returns
    -------
    value : float
        ``sup_w sigma_max(G)``; ``inf`` for an unstable system.
    frequency : float
        [rad/s]; ``inf`` if the peak is at w -> infinity, NaN if unstable.
    """
    return _adrc.hinfnorm(_system(sys, "hinfnorm"))


def h2norm(sys):
    """H2 norm (C++ ``adrc::design::h2norm``, SLICOT AB13BD).

    ``inf`` for an unstable system and for a continuous one with D != 0.
    """
    return _adrc.h2norm(_system(sys, "h2norm"))


def poles(sys):
    """Poles, the eigenvalues of A (complex ndarray, (order,))."""
    return _adrc.poles(_system(sys, "poles"))


def frequency_grid(sys):
    """The frequencies :func:`margins` scans [rad/s]: 60 per decade two
    decades beyond the poles' s-plane equivalents, dense around lightly damped
    ones, up to the Nyquist frequency pi/Ts for a discrete system (C++
    ``adrc::design::frequency_grid``)."""
    return np.asarray(_adrc.frequency_grid(_system(sys, "frequency_grid")))


def margins(sys, grid=None):
    """Gain, phase, delay and disk margins of a scalar open loop.

    The loop is closed with negative feedback, ``u = -sys u``. Every crossing
    is found on ``grid`` and refined to machine precision (C++
    ``adrc::design::margins``, include/adrc/design/ss_margins.hpp), as
    MATLAB's ``allmargin`` and ``diskmargin``.

    Parameters
    ----------
    sys : StateSpace, 1 input and 1 output
    grid : array_like, optional
        Frequencies to scan [rad/s], finite, >= 0, increasing; default
        :func:`frequency_grid` of ``sys``.

    Returns
    -------
    StabilityMargins
        The summary ``gain_margin`` (absolute, not dB) and ``gm_frequency``,
        ``phase_margin`` [deg] and ``pm_frequency``, ``delay_margin`` [s] and
        ``dm_frequency``, the symmetric disk margin ``disk_margin`` with
        ``disk_gain_margin``, ``disk_phase_margin`` [deg] and
        ``disk_frequency``; every crossing in ``gain_margins``,
        ``gm_frequencies``, ``phase_margins``, ``pm_frequencies``,
        ``delay_margins``. No crossing: ``inf`` (frequency NaN).

    Raises
    ------
    DesignError
        ``sys`` is not 1 x 1, or a bad grid.
    """
    sys = _system(sys, "margins")
    if grid is None:
        return _adrc.margins(sys)
    return _adrc.margins(sys, _arrays.vector(grid, "grid"))


def analyze(scenario, case=None):
    """The loop analysis of a scenario's Gamma cases, as ``adrc analyze FILE [--case NAME]``.

    C++ ``adrc::studies::analyze_scenario`` (include/adrc/report/loop_report.hpp):
    each case's design model under its design, continuous, and sampled when
    the scenario has ``[sampling] Ts`` (with ``[simulation] one_sample_delay`` and ``input_delay``).
    The linear loop: saturation is left out. The GIL is released while it runs.

    Parameters
    ----------
    scenario : Scenario or path
    case : str, optional
        Only this Gamma case (default: all).

    Returns
    -------
    list of CaseAnalysis
        Each with ``name``, ``continuous`` and ``sampled`` (a
        :class:`LoopAnalysis`, or None without Ts) and ``to_dict()``: the
        case's object of ``adrc analyze --json``.

    Raises
    ------
    ScenarioError
        An unknown case (the message lists the cases), or a design error.

    Notes
    -----
    A :class:`LoopAnalysis` has ``sampled``, ``Ts``, ``one_sample_delay``, ``input_delay``,
    ``stable``, ``poles``, ``slowest_rate``, ``spectral_radius``, ``input``
    and ``output`` (a :class:`StabilityMargins` per channel, loop-at-a-time),
    ``disk_margin`` (multiloop, at the input), the (value, frequency) peaks
    ``Ms``, ``Mt`` (input), ``Ms_output``, ``Mt_output``, ``noise_to_u``,
    ``disturbance_peak``, and ``noise_to_u_h2``, ``disturbance_dc``,
    ``bandwidth``, ``grid``; ``loop(w)``, ``sensitivity(w)``,
    ``complementary(w)`` (L_i, S_i, T_i at the plant input, arrays (N, m, m)),
    ``systems`` (:class:`LoopSystems`) and ``to_dict()``.
    """
    return _adrc.analyze(as_scenario(scenario), "" if case is None else str(case))
