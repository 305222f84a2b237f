"""adrc.identify against scipy.optimize.least_squares on the same data, the
same model and simulation and the same initial guess: the optimum agrees to
1e-6 relative (the brief's; both solvers stop at a gradient ~1e-10 of the
cost's scale, which puts the estimates within ~1e-8 of the minimum).

The simulation here is written independently in numpy: the input held
between samples (zero-order hold), u(t0) before t0, delayed by Td, so the
held input switches at t_j + Td; each stretch between two events is
propagated exactly with scipy.linalg.expm of [[A, B], [0, 0]] tau. Also: the
result object's arrays, and bad data raising adrc.DataError."""
import math

import numpy as np
import pytest
from scipy.linalg import expm
from scipy.optimize import least_squares

import adrc


def lti(model, p):
    if model == "P1D":
        K, T, L = p
        return np.array([[-1 / T]]), np.array([K / T]), np.array([1.0]), L
    if model == "P2D":
        K, T1, T2, L = p
        a2, a1 = T1 * T2, T1 + T2
    elif model == "P2DU":
        K, Tw, zeta, L = p
        a2, a1 = Tw * Tw, 2 * zeta * Tw
    A = np.array([[0.0, 1.0], [-1 / a2, -a1 / a2]])
    return A, np.array([0.0, K / a2]), np.array([1.0, 0.0]), L


def simulate(model, p, y0, t, u):
    A, B, C, L = lti(model, p)
    n = len(B)
    w = u - u[0]
    M = np.zeros((n + 1, n + 1))
    x = np.zeros(n)
    y = np.empty(len(t))
    y[0] = C @ x + y0

    def advance(x, tau, v):
        M[:n, :n] = A * tau
        M[:n, n] = B * tau
        E = expm(M)
        return E[:n, :n] @ x + E[:n, n] * v

    now, v, j = t[0], w[0], 1
    while j < len(t) and t[j] + L <= t[0]:
        v, j = w[j], j + 1
    for k in range(1, len(t)):
        while j < len(t) and t[j] + L < t[k]:
            x = advance(x, t[j] + L - now, v)
            now, v, j = t[j] + L, w[j], j + 1
        x = advance(x, t[k] - now, v)
        now = t[k]
        y[k] = C @ x + y0
    return y


def data(model, truth, y0, N=160, h=0.05, jitter=0.25, noise=0.02, seed=3):
    rng = np.random.default_rng(seed)
    t = np.cumsum(np.r_[0.0, h * (1 + rng.uniform(-jitter, jitter, N - 1))])
    u = np.zeros(N)
    k, level = 0, 0.0
    while k < N:
        n = int(rng.integers(8, 25))
        u[k:k + n] = level
        level = 1.0 - level
        k += n
    y = simulate(model, truth, y0, t, u) + rng.normal(0, noise, N)
    return t, u, y


@pytest.mark.parametrize("model,truth,start", [
    ("P1D", [2.0, 0.5, 0.33], [1.6, 0.7, 0.27]),
    ("P2D", [1.5, 0.6, 0.15, 0.12], [1.3, 0.5, 0.2, 0.08]),
    ("P2DU", [1.2, 0.3, 0.4, 0.1], [1.0, 0.35, 0.5, 0.07]),
])
def test_identify_matches_scipy_least_squares(model, truth, start):
    t, u, y = data(model, truth, 0.4)
    r = adrc.identify((t, u, y), model, initial=start, multi_start=False)
    x0 = np.r_[start, y[0]]  # adrc starts y0 at the first sample

    def residual(q):
        return y - simulate(model, q[:-1], q[-1], t, u)

    ref = least_squares(residual, x0, method="lm", xtol=1e-15, ftol=1e-15, gtol=1e-15, x_scale="jac")
    ours = np.r_[r.values, r.experiments[0]["initial"][0]["value"]]
    assert np.allclose(ours, ref.x, rtol=1e-6, atol=0), (ours, ref.x)
    # The standard errors from the same Jacobian formula at scipy's optimum: 1e-4 relative
    # (scipy's Jacobian is by finite differences, good to ~1e-6 of each column).
    J = ref.jac
    s2 = 2 * ref.cost / (len(y) - len(x0))
    se = np.sqrt(np.diag(s2 * np.linalg.inv(J.T @ J)))
    assert np.allclose(r.std_errors, se[:-1], rtol=1e-4), (r.std_errors, se[:-1])


def test_result_object():
    t, u, y = data("P1D", [2.0, 0.5, 0.33], 0.4, noise=0.01)
    r = adrc.identify([(t, u, y), {"t": t, "u": 1 - u, "y": y[::-1] * 0 + 0.4 + 2 * (simulate("P1D", [2.0, 0.5, 0.33], 0, t, 1 - u))}],
                      "fopdt", validate_by="experiment:1")
    assert r.names == ["Kp", "Tp1", "Td"]
    assert r.values.shape == (3,) and r.ci95.shape == (3, 2) and r.covariance.shape == (3, 3)
    assert r.experiments[1]["validation"] and r.experiments[1]["yhat"].shape == t.shape
    assert r.autocorrelation.shape == (26,) and r.autocorrelation[0] == pytest.approx(1.0)
    assert abs(r.parameters["Kp"] - 2.0) < 0.05
    assert r.scenario is not None and "[uncertainty]" in r.scenario
    assert r.b0 == pytest.approx(r.parameters["Kp"] / r.parameters["Tp1"], rel=1e-12)
    adrc.parse_scenario(r.scenario)


def test_bad_data_raises_data_error(tmp_path):
    p = tmp_path / "bad.csv"
    p.write_text("t,u,y\n0,0,0\n0.1,1,nan\n")
    with pytest.raises(adrc.DataError, match=r"bad.csv: line 3, column \"y\": expected a finite number"):
        adrc.identify(p)
    with pytest.raises(adrc.DataError, match="expected increasing time"):
        adrc.identify(([0.0, 0.2, 0.1, 0.3], [0, 1, 1, 1], [0, 1, 2, 3]))
    with pytest.raises(adrc.DataError, match="the input is constant"):
        adrc.identify((np.arange(20.0), np.ones(20), np.arange(20.0)))
    assert issubclass(adrc.DataError, adrc.Error) and issubclass(adrc.DataError, ValueError)
