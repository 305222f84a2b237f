"""System identification from measured data (``adrc identify``): a process
model as MATLAB's ``procest`` fits it, or ADRC's integrator chain, by output
error (C++ ``adrc::ident::identify``, include/adrc/ident/identify.hpp;
docs/identification.md)."""
import numpy as _np

from . import _adrc
from ._adrc import DataError  # noqa: F401 (re-exported by the package)


class IdentifyResult:
    """The fit: estimates with standard errors, compare's fit, resid's tests.

    Attributes
    ----------
    model, formula : str
        procest's code (``"P1D"``) or ``"adrc:N"``, and the model's formula.
    names : list of str
        The model's parameters (``Kp``, ``Tp1``, ``Td``, ... or ``b0``).
    values, std_errors : ndarray
        Their estimates and standard errors, cov = s^2 (J'J)^-1, s^2 = SSR/(N - p).
    ci95 : ndarray, shape (p, 2)
        value -+ 1.96 standard errors.
    covariance : ndarray, shape (p, p)
    fit_percent : float
        ``100 (1 - |y - yhat| / |y - mean(y)|)`` on the validation data (the
        estimation data without validation), as MATLAB's ``compare``.
    experiments : list of dict
        Per experiment: ``name``, ``t``, ``u``, ``y``, ``yhat`` (arrays),
        ``estimation`` (bool array: the samples fitted), ``validation``,
        ``fit_percent`` and ``initial`` (y0, or x0 and f0, with standard errors).
    autocorrelation, crosscorrelation : ndarray
        resid's correlations of the residuals (and with the input), lags 0..lags;
        ``bound`` the 99% bound 2.58/sqrt(N).
    warnings : list of str
        A poor fit by its own tests (``poor_fit`` is True when any).
    b0, chain_order : float, int
        ADRC's design model y^(n) = b0 u + f of the fitted model.
    scenario : str or None
        A scenario (TOML) with the fitted plant and its [uncertainty], as
        ``adrc identify --out`` writes it.
    """

    def __init__(self, raw):
        arrays = raw.pop("arrays")
        self.scenario = raw.pop("scenario")
        raw.pop("scenario_error", None)
        self._raw = raw
        self.model = raw["model"]
        self.formula = raw["formula"]
        p = raw["parameters"]
        nan = float("nan")
        self.names = [e["name"] for e in p]
        self.values = _np.array([e["value"] for e in p])
        self.std_errors = _np.array([nan if e["std_error"] is None else e["std_error"] for e in p])
        self.ci95 = _np.array([[nan if v is None else v for v in e["ci95"]] for e in p]).reshape(len(p), 2)
        self.covariance = _np.array([[nan if v is None else v for v in row] for row in raw["covariance"]],
                                    dtype=float).reshape(len(p), len(p))
        self.fit_percent = raw["fit_percent"]
        self.validated = raw["validated"]
        self.experiments = [dict(e, **a) for e, a in zip(raw["experiments"], arrays)]
        r = raw["residuals"]
        self.autocorrelation = _np.array(r["autocorrelation"])
        self.crosscorrelation = _np.array(r["crosscorrelation"])
        self.bound = r["bound"]
        self.warnings = list(raw["warnings"])
        self.poor_fit = bool(self.warnings)
        self.b0 = raw["b0"]
        self.chain_order = raw["chain_order"]

    @property
    def parameters(self):
        """{name: value} of the model's parameters."""
        return dict(zip(self.names, self.values.tolist()))

    def to_dict(self):
        """The report, as ``adrc identify --json`` prints it."""
        return dict(self._raw)

    def __repr__(self):
        est = ", ".join(f"{n}={v:.6g}" for n, v in self.parameters.items())
        return f"<IdentifyResult {self.model}: {est}; fit {self.fit_percent:.4g}%>"


def _experiments(data, time, input, output):
    if isinstance(data, (str, bytes)) or hasattr(data, "__fspath__"):
        return list(_adrc.read_data_csv(str(data), time, input or "", output or ""))
    if isinstance(data, dict):
        name = str(data.get("name", "experiment"))
        return [(name, *(_np.asarray(data[k], dtype=float).ravel().tolist() for k in ("t", "u", "y")))]
    if isinstance(data, tuple) and len(data) == 3:
        return [("experiment", *(_np.asarray(v, dtype=float).ravel().tolist() for v in data))]
    out = []
    for i, d in enumerate(data):
        got = _experiments(d, time, input, output)
        if isinstance(d, tuple):
            got = [(f"experiment {i}", *g[1:]) for g in got]
        out.extend(got)
    return out


def identify(data, model="fopdt", *, input=None, output=None, time="t", validate_by=None, initial=None,
             multi_start=True, lags=25, omega_c=0.0, omega_o=0.0):
    """Fit a model to measured data by output error.

    Parameters
    ----------
    data : path, (t, u, y), dict with t, u, y, or a list of them
        The experiments: CSV files (a header, then t, input, output; an
        ``experiment`` column splits a file) or arrays.
    model : str
        ``"fopdt"``, ``"sopdt"``, ``"sopdt-underdamped"``, ``"integrating"``
        (``-zero`` for a zero), a procest code (``"P1D"``, ``"P2DU"``, ...),
        ``"adrc:N"`` or ``"adrc:N:poles"``.
    input, output, time : str
        The CSV's columns (by default the two besides time, in order).
    validate_by : str
        ``"experiment:K"`` or ``"time:A..B"``.
    initial : sequence of float
        The model parameters to start from (no automatic guess, one start).
    multi_start : bool
        Several starts of the dead time (and of the second pole).
    lags : int
        resid's lags 0..lags.
    omega_c, omega_o : float
        The bandwidths of the scenario's design (0: the defaults).

    Returns
    -------
    IdentifyResult

    Raises
    ------
    adrc.DataError
        Bad data (the file, line and column named) or data that cannot
        identify the model.
    """
    init = None if initial is None else [float(v) for v in initial]
    raw = _adrc.identify(_experiments(data, time, input, output), model, validate_by or "", init,
                         bool(multi_start), int(lags), float(omega_c), float(omega_o))
    return IdentifyResult(raw)
