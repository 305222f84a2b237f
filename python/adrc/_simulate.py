"""Closed-loop simulation, :func:`simulate` (C++ ``adrc::sim::simulate``,
include/adrc/sim/simulate.hpp, or one cell of a scenario,
``adrc::studies::run_scenario``). Its option keywords are the table
:data:`adrc._keywords.SIMULATE`: it fills one ``SimOptions``, which crosses
into C++ whole.
"""

import os as _os

import numpy as _np

from . import _adrc
from . import _keywords
from ._adrc import Design, PlantModel, PlantSpec, Scenario, SimOptions
from ._plants import builtin_names, callable_plant
from ._result import Result
from ._scenario import as_scenario, run_scenario


@_keywords.with_keywords(_keywords.SIMULATE)
def simulate(plant, design=None, *, gamma=None, case=None, **options):
    """Simulate a closed loop: a true plant under an ADRC design.

    Two forms:

    * ``simulate(plant, design, T=..., disturbance=..., ...)``: the true plant
      under ``design``; C++ ``adrc::sim::simulate``
      (include/adrc/sim/simulate.hpp).
    * ``simulate(scenario, gamma=NAME, case=NAME)``: one cell of a scenario
      file's [simulation] table (a path or a :class:`Scenario`); C++
      ``adrc::studies::run_scenario``. ``gamma`` and ``case`` (the disturbance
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
    _keywords.check_known("simulate", _keywords.SIMULATE, options)
    disturbance = options.get("disturbance")
    if isinstance(plant, (Scenario, str, _os.PathLike)) and plant not in builtin_names():
        if design is not None:
            raise TypeError("simulate(scenario, ...) takes no design: the scenario designs its Gamma cases")
        if disturbance is not None:
            raise TypeError("simulate(scenario, ...) takes no disturbance: choose a disturbance case with case=")
        s = as_scenario(plant)
        sel = s.select([gamma] if gamma is not None else [], [case] if case is not None else [])
        if sel.has_simulation:
            sel.options = _keywords.fill(sel.options, _keywords.SIMULATE, options)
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
        spec = callable_plant(plant, design.n, design.m, len(_keywords.signals(disturbance, "disturbance")),
                              r=design.r)
    else:
        raise TypeError("simulate: plant must be a builtin's name, a PlantSpec, a PlantModel, a function "
                        f"f(t, x, u, d) or a scenario, got {type(plant).__name__}")
    o = _keywords.fill(SimOptions(), _keywords.SIMULATE, options)
    return Result(_adrc.simulate(spec, design, o), design=design)


simulate.__doc__ = simulate.__doc__.format(**_keywords.defaults(SimOptions(), _keywords.SIMULATE))
