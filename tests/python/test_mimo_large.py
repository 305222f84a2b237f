"""MIMO beyond the simulator's fixed sizes (n = 6, m = r = 3: the run-time-size,
zero-padded path) against independent simulations written out here.

1. The example scenarios/examples/three_carts_mimo.toml (three carts, a
   hardening spring, a motor each; continuous ADRC) against scipy's solve_ivp
   (DOP853, rtol 1e-13: at 1e-11 the reference itself was off by 4.7e-7) of
   the same equations and the ESO of eq. (4) in numpy, piecewise between the
   disturbance's edges. Only the gains F and L come from adrc; the plant, its
   linearization (in closed form), the ESO, the saturation and the
   disturbance are written out below. The inputs saturate 1.5% and 2.6% of
   the time; entering and leaving saturation are kinks that RK4 steps over at
   O(h^2) (as in test_mimo_example.py). Measured relative IAE errors at the
   scenario's h = 1e-4: at most 6.9e-9 (conventional) and 1.2e-7 (Gamma), at
   h = 5e-5 1.3e-9 and 1.0e-7 (the kinks make the convergence irregular).
   The tolerance is the issue's 1e-6 relative on each output's IAE.
2. adrc.Controller for a sampled n = 6, m = r = 3 design against the forward
   Euler recurrence of eq. (4) written out in numpy (Phi = I + Ts A~, ...).
3. adrc.simulate of the sampled design on the linear plant against a
   zero-order-hold loop of that recurrence with the plant's exact
   discretization (scipy.linalg.expm), sample by sample.
"""

import os

import numpy as np
import pytest

import adrc
from mimo_support import check_design_model, check_iae

scipy_integrate = pytest.importorskip("scipy.integrate")
scipy_linalg = pytest.importorskip("scipy.linalg")

SCENARIO = os.path.join(os.path.dirname(__file__), "..", "..", "scenarios", "examples", "three_carts_mimo.toml")
P = dict(m1=1.0, m2=0.5, m3=0.8, k12=4.0, k23=3.0, k3=40.0, c=0.2, k0=1.0)  # the scenario's parameters
N, M, Q = 6, 3, 3


def plant(x, u, d, k3=P["k3"]):
    x1, v1, x2, v2, x3, v3 = x
    s12 = P["k12"] * (x1 - x2) + k3 * (x1 - x2) ** 3
    s23 = P["k23"] * (x2 - x3)
    c = P["c"]
    return np.array([v1, (-s12 - c * v1 + u[0] + d[0]) / P["m1"],
                     v2, (s12 - s23 - c * v2 + u[1] + d[1]) / P["m2"],
                     v3, (s23 - P["k0"] * x3 - c * v3 + u[2] + d[2]) / P["m3"]])


def design_model():
    """The Jacobian at 0 in closed form (the cubic spring has slope 0 there)."""
    m1, m2, m3, k12, k23, c, k0 = (P[k] for k in ("m1", "m2", "m3", "k12", "k23", "c", "k0"))
    A = np.array([[0, 1, 0, 0, 0, 0],
                  [-k12 / m1, -c / m1, k12 / m1, 0, 0, 0],
                  [0, 0, 0, 1, 0, 0],
                  [k12 / m2, 0, -(k12 + k23) / m2, -c / m2, k23 / m2, 0],
                  [0, 0, 0, 0, 0, 1],
                  [0, 0, k23 / m3, 0, -(k23 + k0) / m3, -c / m3]])
    Bu = np.zeros((N, M))
    Bf = np.zeros((N, Q))
    C = np.zeros((M, N))
    for i, mass in enumerate((m1, m2, m3)):
        Bu[2 * i + 1, i] = 1 / mass
        Bf[2 * i + 1, i] = 1.0  # the input's channels
        C[i, 2 * i] = 1.0
    return A, Bu, Bf, C


def augmented():
    A, Bu, Bf, C = design_model()
    At = np.block([[A, Bf], [np.zeros((Q, N + Q))]])
    Bt = np.vstack([Bu, np.zeros((Q, M))])
    Ct = np.hstack([C, np.zeros((M, Q))])
    return At, Bt, Ct


def disturbance(t):
    return np.array([2.0 if 2.0 <= t < 2.5 else 0.0, 0.3 * np.sin(3.0 * t), -0.5 if t >= 3.0 else 0.0])


def reference_iae(F, L, umax=5.0, T=6.0):
    At, Bt, Ct = augmented()
    C = Ct[:, :N]

    def rhs(t, z):
        x, e = z[:N], z[N:N + N + Q]
        u = np.clip(-F @ e, -umax, umax)
        y = C @ x
        de = At @ e + Bt @ u + L @ (y - Ct @ e)  # eq. (4), v = 0
        return np.concatenate([plant(x, u, disturbance(t)), de, np.abs(y)])

    z = np.concatenate([[0.1, 0.0, -0.05, 0.0, 0.05, 0.0], np.zeros(N + Q), np.zeros(M)])
    for t0, t1 in ((0.0, 2.0), (2.0, 2.5), (2.5, 3.0), (3.0, T)):
        sol = scipy_integrate.solve_ivp(rhs, (t0, t1), z, method="DOP853", rtol=1e-13, atol=1e-15)
        assert sol.success, sol.message
        z = sol.y[:, -1]
    return z[N + N + Q:]


def test_design_model_is_the_closed_form_linearization():
    check_design_model(SCENARIO, design_model)


def test_three_carts_match_solve_ivp():
    check_iae(SCENARIO, reference_iae, ny=3, nu=3)


def sampled_design(Ts=1e-3, umax=4.0, **kw):
    A, Bu, Bf, C = design_model()
    Qlq = np.diag([10.0, 1.0] * 3)
    return adrc.design((A, Bu, Bf, C), Qlq, 0.1 * np.eye(M), observer=[-20.0 - 2 * k for k in range(N + Q)],
                       Ts=Ts, u_min=[-umax] * M, u_max=[umax] * M, **kw)


def euler_recurrence(d, ys, umax, Ts=1e-3):
    """u_k and e_k of eq. (4), forward Euler, predictor form: e+ = (I + Ts A~) e + Ts B~ u + Ts L (y - C~ e)."""
    At, Bt, Ct = augmented()
    F, L = np.asarray(d.F), np.asarray(d.L)
    e = np.zeros(N + Q)
    us = []
    for y in ys:
        nu = y - Ct @ e
        u = np.clip(-F @ e, -umax, umax)
        e = e + Ts * (At @ e + Bt @ u + L @ nu)
        us.append(u)
    return np.array(us), e


def test_mimo_controller_matches_the_recurrence():
    d = sampled_design()
    c = adrc.Controller(d)
    assert (c.n, c.q, c.m, c.r) == (6, 3, 3, 3)
    k = np.arange(300)
    ys = np.stack([0.05 * np.sin(0.07 * k), 0.5 * np.cos(0.05 * k), 0.02 * np.ones_like(k, dtype=float)], axis=1)
    ref_u, ref_e = euler_recurrence(d, ys, 4.0)
    got = np.array([c.step(y) for y in ys])
    assert got.shape == (300, 3)
    assert np.any(np.abs(ref_u) == 4.0)  # the saturation is exercised
    # The core sums the same products in another order than numpy: a few ulps
    # of the largest term per step, over 300 steps of a stable recurrence.
    np.testing.assert_allclose(got, ref_u, rtol=1e-9, atol=1e-9 * np.abs(ref_u).max())
    np.testing.assert_allclose(c.state, ref_e, rtol=1e-9, atol=1e-9 * np.abs(ref_e).max())
    # The reference r is subtracted per output; lists and arrays both work.
    a, b = adrc.Controller(d), adrc.Controller(d)
    for y in ys[:20]:
        np.testing.assert_array_equal(a.step(list(y), [0.1, 0.2, 0.3]), b.step(y - [0.1, 0.2, 0.3]))
    np.testing.assert_array_equal(a.held_output, b.held_output)
    a.reset(np.arange(9.0) * 0.01, u0=[1.0, 2.0, 3.0])
    np.testing.assert_array_equal(a.state, np.arange(9.0) * 0.01)
    np.testing.assert_array_equal(a.held_output, [1.0, 2.0, 3.0])


def test_mimo_controller_size_errors():
    c = adrc.Controller(sampled_design())
    with pytest.raises(ValueError, match=r"Controller.step: y must have shape \(3,\) \(one per output\), got shape \(2,\)"):
        c.step([0.1, 0.2])
    with pytest.raises(ValueError, match=r"Controller.step: r must have shape \(3,\)"):
        c.step([0.1, 0.2, 0.3], [0.0, 0.0])
    with pytest.raises(ValueError, match=r"Controller.step: y must have shape \(3,\) .*got shape \(\)"):
        c.step(0.1)
    with pytest.raises(TypeError, match="Controller.step: y must be a number or a sequence of 3 numbers"):
        c.step("y")
    with pytest.raises(ValueError, match=r"Controller.reset: u0 must have shape \(3,\)"):
        c.reset(u0=[1.0])
    c.step([0.1, 0.2, 0.3], 0.1)  # a number as r or u0 is every channel's
    c.reset(u0=0.5)
    np.testing.assert_array_equal(c.held_output, [0.5] * 3)
    with pytest.raises(ValueError, match=r"Controller.reset: xhat0 must have shape \(9,\)"):
        c.reset(np.zeros(6))
    cm = adrc.Controller(sampled_design(Gamma=np.diag([0.0, 5.0] * 3), acts_on="measured"))
    assert cm.uses_measured_state
    with pytest.raises(ValueError, match="measured"):
        cm.step([0.1, 0.2, 0.3])
    with pytest.raises(ValueError, match=r"Controller.step: x must have shape \(6,\) \(one per state\), got shape \(3,\)"):
        cm.step([0.1, 0.2, 0.3], 0.0 * np.ones(3), [1.0, 2.0, 3.0])
    u1 = cm.step([0.1, 0.2, 0.3], np.zeros(3), np.full(6, 0.1))
    u2 = adrc.Controller(cm_design := sampled_design(Gamma=np.diag([0.0, 5.0] * 3), acts_on="measured")).step(
        [0.3, 0.4, 0.5], [0.2] * 3, np.full(6, 0.3), x_ref=np.full(6, 0.2))
    assert cm_design.G.shape == (3, 6)
    np.testing.assert_allclose(u1, u2, rtol=1e-14, atol=1e-14)


def five_input_design():
    """n = 5, m = 5, r = 1: one input more than the limit m <= 4."""
    A = -np.diag(np.arange(1.0, 6))
    return adrc.design((A, np.eye(5), np.ones(5), np.ones(5)), np.eye(5), np.eye(5), observer=-0.5 - np.arange(1.0, 7),
                       Ts=1e-3)


def test_controller_beyond_the_limits_names_them():
    with pytest.raises(adrc.DesignError, match=r"n=5, q=1, m=5, r=1 exceed the Python module's limits n <= 12, "
                                               r"q <= 4, m <= 4, r <= 4"):
        adrc.Controller(five_input_design())


def test_sampled_simulation_matches_a_zoh_loop():
    """adrc.simulate (sampled, the linear plant k3 = 0 as an LTI truth) against
    the recurrence driving the plant's exact ZOH discretization: the plant is
    linear and u is constant between samples, so expm gives x at the samples
    to ~1e-15; adrc's RK4 at h = Ts / 10 = 1e-4 on plant modes of a few rad/s
    has a local error ~(h lambda)^5 / 120 < 1e-17 per step, so x agrees far
    within the tolerance 1e-9 of its size, and u (from the same recurrence,
    to reassociation in the sums) within 1e-8 of the limit."""
    Ts, T, umax = 1e-3, 1.0, 4.0
    d = sampled_design(Ts=Ts, umax=umax)
    A, Bu, Bf, C = design_model()
    x0 = np.array([0.3, 0.0, -0.2, 0.0, 0.1, 0.0])
    truth = adrc.plant_model(A, Bu, Bf, C)
    r = adrc.simulate(truth, d, T=T, h=Ts / 10, x0=x0, record_every=10)
    assert r.iae.shape == (3,)
    # Reference: x_{k+1} = Ad x_k + Bd u_k (block expm), u_k from the recurrence on y_k = C x_k.
    Z = np.zeros((N + M, N + M))
    Z[:N, :N], Z[:N, N:] = A, Bu
    E = scipy_linalg.expm(Z * Ts)
    Ad, Bd = E[:N, :N], E[:N, N:]
    At, Bt, Ct = augmented()
    F, L = np.asarray(d.F), np.asarray(d.L)
    x, e = x0.copy(), np.zeros(N + Q)
    us, xs = [], [x0.copy()]
    for _ in range(int(round(T / Ts))):
        y = C @ x
        u = np.clip(-F @ e, -umax, umax)
        e = e + Ts * (At @ e + Bt @ u + L @ (y - Ct @ e))
        x = Ad @ x + Bd @ u
        us.append(u)
        xs.append(x.copy())
    xs = np.array(xs)
    # The trace at the samples (every 10th grid point) is the reference's x_k.
    assert np.asarray(r.x).shape == (len(xs), N)  # t = 0, every sample, t = T
    np.testing.assert_allclose(np.asarray(r.t), Ts * np.arange(len(xs)), rtol=0, atol=1e-12)
    np.testing.assert_allclose(np.asarray(r.x), xs, rtol=0, atol=1e-9 * np.abs(xs).max())
    assert np.any(np.abs(np.array(us)) == umax)  # the saturation is exercised
    np.testing.assert_allclose(np.asarray(r.u)[: len(us)], np.array(us), rtol=0, atol=1e-8 * umax)
