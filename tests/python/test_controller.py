"""adrc.Controller (core::Controller) against the discrete ESO recurrence of
eq. (4) written out here (forward Euler, predictor form), and its behaviour
on references, saturation, faults, reset and unsupported designs."""

import math

import numpy as np
import pytest

import adrc

Q = np.diag([20.0, 1.0])
R = 100.0
TS = 1e-3
# The core sums the same products in the same order as numpy's small dot
# products up to reassociation: a few ulps of the largest term per step,
# over 200 steps of a stable recurrence.
U_RTOL = 1e-9


def euler_eso_reference(d, Gamma, ys, u_lim):
    At = np.array([[0, 1, 0], [1 / 40, 1 / 40, 1], [0, 0, 0]])
    Bt = np.array([0.0, 10.0, 0.0])
    Ct = np.array([1.0, 0.0, 0.0])
    Pi = np.array([0.0, 0.1])
    F = np.concatenate([d.K[0] + Pi @ Gamma, [0.1]])
    L = d.L[:, 0]
    e = np.zeros(3)
    us = []
    for y in ys:
        nu = y - Ct @ e
        u = float(np.clip(-F @ e, -u_lim, u_lim))
        e = (np.eye(3) + TS * At) @ e + TS * Bt * u + TS * L * nu
        us.append(u)
    return np.array(us)


@pytest.mark.parametrize("gamma22", [0.0, 10.0])
def test_step_matches_recurrence(gamma22):
    Gamma = np.diag([1.0, gamma22]) if gamma22 else np.zeros((2, 2))
    d = adrc.design("case_study", Q, R, observer=[-400.0] * 3, Gamma=Gamma, Ts=TS, u_min=[-10], u_max=[10])
    ys = 0.05 * np.sin(np.arange(200) * 0.07) + 0.01
    ref = euler_eso_reference(d, Gamma, ys, 10.0)
    c = adrc.Controller(d)
    assert (c.n, c.q, c.Ts) == (2, 1, TS)
    got = np.array([c.step(y) for y in ys])
    np.testing.assert_allclose(got, ref, rtol=U_RTOL, atol=U_RTOL * np.abs(ref).max())
    assert c.state.shape == (3,)


def test_reference_is_subtracted_and_reset():
    d = adrc.design("case_study", Q, R, observer=[-400.0] * 3, Ts=TS)
    a, b = adrc.Controller(d), adrc.Controller(d)
    for k in range(50):
        y = 0.3 + 0.01 * k
        assert a.step(y, 0.25) == b.step(y - 0.25)
    np.testing.assert_array_equal(a.state, b.state)
    a.reset()
    assert np.all(a.state == 0) and a.held_output == 0
    a.reset([0.1, 0.0, 0.0], u0=0.5)
    np.testing.assert_array_equal(a.state, [0.1, 0.0, 0.0])
    assert a.held_output == 0.5
    with pytest.raises(ValueError, match="shape"):
        a.reset([1.0, 2.0])


def test_saturation_and_faults():
    d = adrc.design("case_study", Q, R, observer=[-400.0] * 3, Ts=TS, u_min=[-1], u_max=[1])
    c = adrc.Controller(d)
    for _ in range(20):
        u = c.step(50.0)
    assert abs(u) == 1.0 and c.saturated and c.status & adrc.STATUS_SATURATED
    state = c.state.copy()
    u_nan = c.step(math.nan)
    assert c.fault and c.status & adrc.STATUS_INPUT_FAULT
    assert u_nan == u  # holds the last good output
    np.testing.assert_array_equal(c.state, state)  # state untouched
    c.step(math.inf)
    assert c.fault
    c.step(0.0)
    assert not c.fault


def test_sizes_and_designs_it_refuses():
    with pytest.raises(adrc.DesignError, match="continuous"):
        adrc.Controller(adrc.design("case_study", Q, R, observer=400.0))
    # m = 5 is beyond the limits (m <= 4).
    d5 = adrc.design((-np.diag(np.arange(1.0, 6)), np.eye(5), np.ones(5), np.ones(5)), np.eye(5), np.eye(5),
                     observer=-0.5 - np.arange(1.0, 7), Ts=1e-3)
    with pytest.raises(adrc.DesignError, match="m=5"):
        adrc.Controller(d5)
    # n = 1..6 with q = 1 all work: integrator chains (n = 5, 6 zero-padded).
    for n in range(1, 7):
        A = np.diag(np.ones(n - 1), 1) if n > 1 else np.zeros((1, 1))
        B = np.zeros(n)
        B[-1] = 1
        C = np.zeros(n)
        C[0] = 1
        c = adrc.Controller(adrc.design((A, B, B, C), np.eye(n), 1.0, observer=20.0, Ts=1e-3))
        assert math.isfinite(c.step(0.1)) and c.state.shape == (n + 1,)
    with pytest.raises(TypeError):
        adrc.Controller("design")
    c = adrc.Controller(adrc.design("case_study", Q, R, observer=400.0, Ts=TS))
    with pytest.raises(TypeError):
        c.step("y")


def test_measured_state_design_needs_x():
    d = adrc.design("case_study", Q, R, observer=[-400.0] * 3, Gamma=np.diag([1.0, 10.0]), Ts=TS,
                    acts_on="measured")
    c = adrc.Controller(d)
    assert c.uses_measured_state
    with pytest.raises(ValueError, match="measured"):
        c.step(0.1, 0.0)
    u1 = c.step(0.1, 0.0, [0.1, 0.0])
    c2 = adrc.Controller(d)
    u2 = c2.step(0.3, 0.2, [0.3, 0.5], x_ref=[0.2, 0.5])
    assert u1 == pytest.approx(u2, rel=1e-15, abs=1e-15)
    with pytest.raises(ValueError, match="shape"):
        c.step(0.1, 0.0, [1.0, 2.0, 3.0])


def _case_study_controller():
    d = adrc.design("case_study", Q, R, observer=[-400] * 3, Ts=TS, u_min=[-10], u_max=[10])
    return adrc.Controller(d)


def test_engage_is_bumpless_and_hands_back():
    """Manual u with the ESO tracking, then engage: the first u is the manual
    u within the bound of core/bumpless.hpp, (2n + 6) eps (3 A0 + 2|u*|)
    with n = NE + NX = 5, A0 = sum |F_j e_j| on the estimate before engage
    (F = [K, Pi B_f] with Gamma = 0, as euler_eso_reference); then the
    hand-back holds the last u."""
    d = adrc.design("case_study", Q, R, observer=[-400] * 3, Ts=TS, u_min=[-10], u_max=[10])
    c = adrc.Controller(d)
    c.disengage()
    assert not c.engaged
    assert c.step(0.01) == 0.0 and c.status == adrc.STATUS_DISENGAGED
    for k in range(100):
        assert c.track(0.01 * math.sin(0.01 * k), 0.7) == 0.7
    F = np.concatenate([d.K[0], [0.1]])
    a0 = float(np.sum(np.abs(F * c.state)))
    u = c.engage(0.01, 0.7)
    assert c.engaged and not c.fault
    assert abs(u - 0.7) <= (2 * 5 + 6) * np.finfo(float).eps / 2 * (3 * a0 + 2 * 0.7)
    u2 = c.step(0.01)
    c.disengage()
    assert c.step(0.5) == u2 and c.held_output == u2


def test_rate_limit_holds_and_is_reported():
    """|u(k) - u(k-1)| <= rate Ts (one rounding of u(k-1) +- rate Ts)."""
    c = _case_study_controller()
    c.set_rate_limit(50.0)  # 0.05 per sample
    prev, limited = 0.0, False
    for k in range(300):
        u = c.step(0.2 * (-1) ** (k // 50))
        assert abs(u - prev) <= 0.05 + np.finfo(float).eps * (abs(prev) + 0.05)
        limited = limited or bool(c.status & adrc.STATUS_RATE_LIMITED)
        prev = u
    assert limited
    with pytest.raises(ValueError, match="rate must be > 0"):
        c.set_rate_limit(-1.0)
    c.set_rate_limit(None)
