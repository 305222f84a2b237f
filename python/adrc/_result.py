"""Simulation results as numpy arrays with the metrics as attributes."""

import numpy as np

from . import _adrc

#: The metric table of the C++ library (include/adrc/sim/metrics.hpp): dicts
#: with name, label, unit, description and of ("output", "input" or "run").
METRIC_TABLE = tuple(_adrc.metric_table())
#: Per-channel metrics (arrays; "run" metrics are floats).
METRICS = tuple(m["name"] for m in METRIC_TABLE if m["of"] != "run")
TRACES = ("t", "x", "y", "v", "ehat", "u", "d", "saturated")


class Result:
    """One closed-loop simulation (``sim::Result``).

    Attributes
    ----------
    t : ndarray, (N,)
        Recorded times [s] (empty if ``record_every=0``).
    x : ndarray, (N, nx)
        Plant state (the state error e of eq. 2 for the paper's plants).
    y : ndarray, (N, ny)
        True output.
    v : ndarray, (N, ny)
        The reference (zero under regulation); the output error is y - v.
    ehat : ndarray, (N, n+q)
        ESO estimate; ``ehat[:, n:]`` estimates the total disturbance.
    u : ndarray, (N, nu)
        Applied (saturated) input.
    d : ndarray, (N, nd)
        Disturbance.
    saturated : ndarray of bool, (N,)
    iae, ise, itae, peak_abs_e, settling_time, settle_band : ndarray, (ny,)
        Integrated and peak output-error metrics (IAE is eq. 19).
    settled : ndarray of bool, (ny,)
    rise_time, overshoot, setpoint_settling_time : ndarray, (ny,)
        The last setpoint change's 10-90% rise time [s], overshoot (a
        fraction of the change) and settling time into 2% of the change;
        NaN when the reference does not settle or does not change.
    steady_state_error : ndarray, (ny,)
        The tracking error y - v at T.
    int_abs_u, int_u2, max_abs_u : ndarray, (nu,)
    saturated_fraction : float
        Fraction of the run with an input at its limit.
    input_fault_time, state_fault_time : float
        With ``faults``: the time [s] the controller held u on a bad reading
        (``STATUS_INPUT_FAULT``) or a non-finite update (``STATUS_STATE_FAULT``);
        NaN without faults.
    recovery_time : ndarray, (ny,)
        With faults: from the end of the last fault until |e| stays within
        the settling band; NaN without faults or if one lasts past T.
    steps : int
        Grid steps taken.
    sampled : bool
        Sampled controller (through ``core::Controller``) or continuous.
    Ts : float
        Sample period (sampled only).
    gamma, case, label : str or None
        The Gamma and disturbance case names for scenario runs.
    design : Design or None
    """

    def __init__(self, d, design=None, gamma=None, case=None):
        for k, v in d.items():
            setattr(self, k, v)
        self.design = design
        self.gamma = gamma
        self.case = case

    @property
    def label(self):
        if self.gamma is None and self.case is None:
            return None
        return " / ".join(x for x in (self.gamma, self.case) if x is not None)

    @property
    def metrics(self):
        """The metrics as a dict (first channel as floats, like the CLI's tables)."""
        out = {}
        for m in METRIC_TABLE:
            v = getattr(self, m["name"])
            if m["of"] == "run":
                out[m["name"]] = float(v)
            elif v.dtype == bool:
                out[m["name"]] = bool(v[0]) if len(v) else None
            else:
                out[m["name"]] = float(v[0]) if len(v) else None
        return out

    def __repr__(self):
        head = f"Result({self.label!r}, " if self.label else "Result("
        iae = f"iae={self.iae[0]:.4g}" if len(self.iae) else "iae=[]"
        return f"{head}{len(self.t)} samples, {iae}, max|u|={self.max_abs_u[0]:.4g})"


class ScenarioRun:
    """Every Gamma case under every disturbance case of a scenario (``studies::ScenarioRun``).

    Attributes
    ----------
    name : str
    designs : list of Design
        One per Gamma case, in the file's order.
    results : list of Result
        Gamma-major: ``results[g * n_cases + k]``.
    gammas, cases : list of str
        The Gamma and disturbance case names.
    """

    def __init__(self, d):
        self.name = d["name"]
        self.designs = list(d["designs"])
        self.results = []
        self.gammas, self.cases = [], []
        for c in d["cells"]:
            r = Result(c["result"], design=self.designs[c["gamma"]], gamma=c["gamma_name"],
                       case=c["disturbance_name"])
            self.results.append(r)
            if r.gamma not in self.gammas:
                self.gammas.append(r.gamma)
            if r.case not in self.cases:
                self.cases.append(r.case)

    def cell(self, gamma, case):
        """The Result for a Gamma case and a disturbance case (names or indices)."""
        g = self.gammas.index(gamma) if isinstance(gamma, str) else int(gamma)
        k = self.cases.index(case) if isinstance(case, str) else int(case)
        return self.results[g * len(self.cases) + k]

    def table(self, metric="iae"):
        """One metric as a (gammas x cases) array."""
        return np.array([[getattr(self.cell(g, k), metric)[0] for k in self.cases] for g in self.gammas])

    def __repr__(self):
        return f"ScenarioRun({self.name!r}, {len(self.gammas)} Gamma x {len(self.cases)} disturbance cases)"
