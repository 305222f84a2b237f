"""Reference tracking (issue 11, part 5) against independent solutions.

* LTI plant = design model, continuous controller, a prefiltered setpoint
  step: the whole loop (plant, ESO of eq. (4), u = -F e^, and the prefilter
  as a chain of first-order lags) is one linear autonomous system, solved in
  closed form by scipy.linalg.expm. Only F and L come from adrc.
* The paper's nonlinear plant (eq. 15, b = 10.5 against the model's 10) under
  a smooth point-to-point move (a quintic, minimum jerk), integrated by
  scipy's solve_ivp with the loop written out in numpy.
"""

import math

import numpy as np
import pytest

import adrc

scipy_linalg = pytest.importorskip("scipy.linalg")
scipy_integrate = pytest.importorskip("scipy.integrate")

A = np.array([[0.0, 1.0], [1.0 / 40, 1.0 / 40]])  # eq. (16)'s model
B = np.array([[0.0], [10.0]])
C = np.array([[1.0, 0.0]])
Q = np.diag([20.0, 1.0])  # Table 1
R = np.array([[100.0]])


def model(Bf=None):
    return adrc.PlantModel(A, B, B if Bf is None else Bf, C)


def closed_form(design, a, order, w, beta, t):
    """y(t), v(t), u(t) of the linear loop under v = a (beta + (1 - beta) S_k(t)).

    State: x (2), e^ (3), the prefilter's lags f_1..f_k and the setpoint a
    (constant). f_1' = w (a - f_1), f_j' = w (f_{j-1} - f_j), so f_k is the
    filtered step and v = beta a + (1 - beta) f_k, v' = (1 - beta) w (f_{k-1} - f_k).
    The state reference is r = (v, v') (T = I for this model).
    """
    n, ne, k = 2, 3, order
    N = n + ne + k + 1
    ia = N - 1
    F, L = np.asarray(design.F), np.asarray(design.L)
    At, Bt, Ct = np.asarray(design.A_aug), np.asarray(design.Bu_aug), np.asarray(design.C_aug)
    # v as a row over the state
    vrow = np.zeros(N)
    vrow[ia] = beta
    vrow[n + ne + k - 1] += 1 - beta
    M = np.zeros((N, N))
    # plant x' = A x + B u, u = -F e^
    M[:n, :n] = A
    M[:n, n:n + ne] = -B @ F
    # ESO e^' = A~ e^ + B~ u + L (C x - v - C~ e^)
    M[n:n + ne, n:n + ne] = At - Bt @ F - L @ Ct
    M[n:n + ne, :n] = L @ C
    M[n:n + ne, :] -= np.outer(L[:, 0], vrow)
    # prefilter
    for j in range(k):
        row = n + ne + j
        prev = ia if j == 0 else row - 1
        M[row, row] = -w
        M[row, prev] += w
    z0 = np.zeros(N)
    z0[ia] = a
    Z = np.array([scipy_linalg.expm(M * tk) @ z0 for tk in t])
    y = Z[:, 0]
    v = Z @ vrow
    u = -(Z[:, n:n + ne] @ F.T)[:, 0]
    return y, v, u


@pytest.mark.parametrize("order,beta", [(3, 0.0), (2, 0.4)])
def test_prefiltered_step_matches_the_closed_form(order, beta):
    d = adrc.design(model(), Q, R, observer=60.0, Gamma=np.diag([0.0, 5.0]))
    a, w = 1.5, 6.0
    ref = adrc.Reference.step(0.0, a).filtered(order, w, beta)
    plant = adrc.PlantSpec.lti(model(), np.zeros((2, 0)))
    h, T = 1e-4, 4.0
    r = adrc.simulate(plant, d, T=T, h=h, reference=ref, record_every=100)
    y, v, u = closed_form(d, a, order, w, beta, r.t)
    # Tolerance: RK4 at h = 1e-4 with the fastest mode at -60 (h lambda = 6e-3):
    # global error ~ T (h lambda)^4 |lambda| |y| / 120 ~ 3e-9; expm is exact to ~1e-14.
    # The raw share beta of the step is a jump at t = 0 in what the ESO sees, which
    # RK4 integrates exactly (it is applied from t = 0 on), so 1e-7 of the step holds.
    np.testing.assert_allclose(r.v[:, 0], v, rtol=0, atol=1e-12 * a)  # expm's own accuracy
    np.testing.assert_allclose(r.y[:, 0], y, rtol=0, atol=1e-7 * a)
    np.testing.assert_allclose(r.u[:, 0], u, rtol=0, atol=1e-7 * np.max(np.abs(u)))
    # The step metrics against the closed form on a fine grid: the 10%/90% crossings
    # by linear interpolation and the overshoot from the maximum (both O(h^2) at
    # h = 1e-3), the final error at T.
    tf = np.linspace(0.0, T, 4001)
    yf, _, _ = closed_form(d, a, order, w, beta, tf)
    s = yf / a
    cross = lambda lvl: np.interp(lvl, s[: np.argmax(s >= lvl) + 1], tf[: np.argmax(s >= lvl) + 1])
    assert r.rise_time[0] == pytest.approx(cross(0.9) - cross(0.1), abs=1e-5)
    assert r.overshoot[0] == pytest.approx(max(0.0, s.max() - 1.0), abs=1e-6)
    assert r.steady_state_error[0] == pytest.approx(yf[-1] - a, abs=1e-7 * a)


def test_raw_step_kicks_and_the_prefilter_removes_the_kick():
    d = adrc.design(model(), Q, R, observer=100.0)
    plant = adrc.PlantSpec.lti(model(), np.zeros((2, 0)))
    raw, filt, half = (adrc.simulate(plant, d, T=10.0, reference=ref) for ref in (
        adrc.Reference.step(0.0, 1.0), adrc.Reference.step(0.0, 1.0).filtered(3, 8.0),
        adrc.Reference.step(0.0, 1.0).filtered(3, 8.0, 0.5)))
    # The raw step enters the ESO's innovation at once: the observer gains (100^3
    # scale) turn it into a large input; the prefilter (order 3 >= the relative
    # degree 2, so r = (v, v') is continuous) keeps |u| near the model's own need.
    assert raw.max_abs_u[0] > 20 * filt.max_abs_u[0]
    assert filt.max_abs_u[0] < half.max_abs_u[0] < raw.max_abs_u[0]
    for res in (raw, filt, half):  # unit DC gain: the setpoint is reached whatever the weight
        assert abs(res.steady_state_error[0]) < 1e-6


def quintic(s):
    return 10 * s**3 - 15 * s**4 + 6 * s**5


def test_nonlinear_move_matches_solve_ivp():
    d = adrc.design(model(), Q, R, observer=[-400.0, -400.0, -400.0], Gamma=np.diag([0.0, 10.0]))
    t0, D, a = 0.5, 1.5, 0.8
    ref = adrc.Reference.move(t0, D, a, 2)
    T = 3.0
    r = adrc.simulate("case_study", d, T=T, h=1e-4, reference=ref, record_every=50)
    F, L = np.asarray(d.F), np.asarray(d.L)
    At, Bt, Ct = np.asarray(d.A_aug), np.asarray(d.Bu_aug), np.asarray(d.C_aug)

    def vref(t):
        if t < t0:
            return 0.0, 0.0
        if t >= t0 + D:
            return a, 0.0
        s = (t - t0) / D
        return a * quintic(s), a * (30 * s**2 - 60 * s**3 + 30 * s**4) / D

    def rhs(t, z):
        x, e = z[:2], z[2:5]
        v, _ = vref(t)
        u = -(F @ e)[0]
        dx = [x[1], (x[0] + x[1] + math.sin(x[0]) + math.sin(x[1])) / 40 + 10.5 * u]  # eq. (15)
        de = At @ e + Bt[:, 0] * u + L[:, 0] * (x[0] - v - Ct[0] @ e)  # eq. (4)
        return np.concatenate([dx, de, [abs(x[0] - v)]])  # and the IAE of e = y - v

    z = np.zeros(6)
    ts, ys = [0.0], [0.0]
    for lo, hi in ((0.0, t0), (t0, t0 + D), (t0 + D, T)):  # the move's edges: the third derivative jumps
        grid = r.t[(r.t > lo) & (r.t <= hi)]
        sol = scipy_integrate.solve_ivp(rhs, (lo, hi), z, method="DOP853", rtol=1e-11, atol=1e-14,
                                        t_eval=grid, dense_output=True)
        z = sol.sol(hi)
        ts += list(sol.t)
        ys += list(sol.y[0])
    assert np.allclose(ts, r.t)
    # Tolerance: RK4 with the observer at -400 (h lambda = 0.04, local error
    # (h lambda)^5 / 120 ~ 1e-9 of the estimate's scale per step); 1e-6 of the
    # move's length on y, and the 1e-6 relative on the IAE.
    np.testing.assert_allclose(r.y[:, 0], ys, rtol=0, atol=1e-6 * a)
    np.testing.assert_allclose(r.v[:, 0], [vref(t)[0] for t in r.t], rtol=0, atol=1e-14)
    assert r.iae[0] == pytest.approx(z[5], rel=1e-6)
    assert r.steady_state_error[0] == pytest.approx(z[0] - a, abs=1e-9)


def test_reference_errors_name_the_field():
    d = adrc.design(model(), Q, R, observer=50.0)
    plant = adrc.PlantSpec.lti(model(), np.zeros((2, 0)))
    with pytest.raises(adrc.SimError, match=r"reference has 2 channels, expected 1 \(one per output\)"):
        adrc.simulate(plant, d, T=1.0, reference=[adrc.Reference.step(0, 1), adrc.Reference.step(0, 1)])
    with pytest.raises(adrc.SimError, match=r"reference\[0\]: the move's duration must be finite and > 0"):
        adrc.simulate(plant, d, T=1.0, reference=adrc.Reference.move(0.0, 0.0, 1.0))
    with pytest.raises(TypeError, match="reference must be a Reference or a list of References"):
        adrc.simulate(plant, d, T=1.0, reference=adrc.Signal.step(0, 1))
    # A model with a zero (y = x1 + x2): its relative degree 1 < n = 2.
    zero = adrc.PlantModel(np.array([[0.0, 1.0], [0.0, 0.0]]), B, B, np.array([[1.0, 1.0]]))
    dz = adrc.design(zero, Q, R, observer=50.0)
    with pytest.raises(adrc.SimError, match=r"relative degrees to sum to n = 2 .*they are \[1\], sum 1"):
        adrc.simulate(adrc.PlantSpec.lti(zero, np.zeros((2, 0))), dz, T=1.0, reference=adrc.Reference.step(0, 1))


def test_sampled_tracking_matches_the_zoh_recursion():
    """The sampled loop: the plant discretized exactly (expm of [[A, B], [0, 0]] Ts),
    and the runtime Controller stepped here with the output error y(t_k) - v(t_k);
    a prefiltered step plus a ramp that ends. The simulator's y at the samples must
    agree: RK4 at h = Ts/20 on this LTI plant under a constant u is exact to
    ~(h |lambda|)^5, so 1e-10 of the reference's scale."""
    Ts = 0.01
    d = adrc.design(model(), Q, R, observer=60.0, Gamma=np.diag([0.0, 5.0]), Ts=Ts, discretization="zoh")
    ref = (adrc.Reference.step(0.05, 1.0) + adrc.Reference.ramp(0.5, 0.8, 1.0)).filtered(3, 10.0, 0.2)
    plant = adrc.PlantSpec.lti(model(), np.zeros((2, 0)))
    T = 2.0
    r = adrc.simulate(plant, d, T=T, h=Ts / 20, reference=ref, record_every=20)
    Md = np.zeros((3, 3))
    Md[:2, :2], Md[:2, 2:] = A, B
    E = scipy_linalg.expm(Md * Ts)
    Ad, Bd = E[:2, :2], E[:2, 2:]
    c = adrc.Controller(d)
    x = np.zeros(2)
    ys = []
    for k in range(int(round(T / Ts)) + 1):
        ys.append(x[0])
        u = c.step(x[0], ref(k * Ts))
        x = Ad @ x + Bd[:, 0] * u
    np.testing.assert_allclose(r.t, np.arange(len(ys)) * Ts, atol=1e-12)
    np.testing.assert_allclose(r.y[:, 0], ys, rtol=0, atol=1e-10)
    np.testing.assert_allclose(r.v[:, 0], [ref(t) for t in r.t], rtol=0, atol=1e-15)
