"""adrc.simulate(faults=...) against a sampled loop written here: scipy's
exact zero-order hold of an LTI plant, the runtime core through
adrc.Controller, and each fault applied by hand to the reading or to the
plant's input (docs/scenarios.md, [[simulation.fault]])."""

import math

import numpy as np
import pytest
import scipy.linalg

import adrc

TS, H, T = 1e-3, 1e-4, 1.0
A = np.array([[0.0, 1.0], [-2.0, -0.5]])
B = np.array([0.0, 1.0])
C = np.array([1.0, 0.0])
X0 = [0.2, 0.0]
D = 0.5  # a constant input disturbance from t = 0


def design():
    return adrc.design((A, B, B, C), np.eye(2), 1.0, observer=60.0, Ts=TS, Gamma=np.diag([1.0, 2.0]),
                       u_min=[-3.0], u_max=[3.0])


def by_hand(d, read=None, act=None):
    """x_k at every sample and the controller's u_k; read(k, y) and act(k, u) are the faults."""
    M = scipy.linalg.expm(np.block([[A, B[:, None]], [np.zeros((1, 3))]]) * TS)
    Ad, Bd = M[:2, :2], M[:2, 2]
    c = adrc.Controller(d)
    x = np.array(X0)
    xs, us, status = [], [], []
    for k in range(int(round(T / TS))):
        xs.append(x.copy())
        y = C @ x
        u = c.step(read(k, y) if read else y)
        us.append(u)
        status.append(c.status)
        x = Ad @ x + Bd * ((act(k, u) if act else u) + D)
    return np.array(xs), np.array(us), np.array(status)


def simulate(d, faults):
    return adrc.simulate(adrc.plant_model(A, B, B, C), d, T=T, h=H, x0=X0, disturbance=[adrc.Signal.constant(D)],
                         record_every=round(TS / H), faults=faults)


# RK4 at h = 1e-4 on a plant with |eig| ~ 1.4: truncation ~ (1.4e-4)^5 / 120 per
# step, far below rounding; compared at the samples to 1e-10 of the O(1) states.
TOL = 1e-10


def compare(r, ref):
    xs, us, _ = ref
    n = len(us)
    np.testing.assert_allclose(r.x[:n], xs, atol=TOL, rtol=0)
    np.testing.assert_allclose(r.u[:n, 0], us, atol=TOL, rtol=0)


def window(k, k0, k1):
    return k0 <= k < k1


@pytest.mark.parametrize("fault,read", [
    (adrc.Fault("nan", 0.2, 0.25), lambda k, y: math.nan if window(k, 200, 250) else y),
    ({"kind": "-inf", "start": 0.2, "end": 0.21}, lambda k, y: -math.inf if window(k, 200, 210) else y),
    ({"kind": "stuck", "start": 0.3, "end": 0.4, "value": 0.05}, lambda k, y: 0.05 if window(k, 300, 400) else y),
    ({"kind": "spike", "start": 0.3, "end": 0.5, "value": 0.1, "every": 0.05},
     lambda k, y: y + 0.1 if k in (300, 350, 400, 450) else y),
    ({"kind": "drift", "start": 0.3, "end": 0.6, "value": 0.2},
     lambda k, y: y + 0.2 * (k * TS - 0.3) if window(k, 300, 600) else y),
])
def test_sensor_faults_match_the_loop_by_hand(fault, read):
    d = design()
    r = simulate(d, [fault])
    ref = by_hand(d, read=read)
    compare(r, ref)
    faulted = np.count_nonzero(ref[2] & adrc.STATUS_INPUT_FAULT)
    assert r.input_fault_time == pytest.approx(faulted * TS, abs=1e-12)
    assert np.all(np.isfinite(r.u))


def test_dropout_holds_the_last_reading():
    d = design()
    ys = by_hand(d)[0] @ C
    r = simulate(d, [{"kind": "dropout", "start": 0.3, "end": 0.4}])
    compare(r, by_hand(d, read=lambda k, y: ys[299] if window(k, 300, 400) else y))


@pytest.mark.parametrize("fault,act", [
    ({"kind": "effectiveness", "start": 0.1, "end": 0.4, "value": 0.3}, lambda k, u: 0.3 * u if window(k, 100, 400) else u),
    ({"kind": "limit", "start": 0.1, "end": 0.4, "value": 0.2},
     lambda k, u: min(max(u, -0.2), 0.2) if window(k, 100, 400) else u),
    ({"kind": "stuck", "on": "u", "start": 0.1, "end": 0.4, "value": 1.0}, lambda k, u: 1.0 if window(k, 100, 400) else u),
])
def test_actuator_faults_match_the_loop_by_hand(fault, act):
    d = design()
    compare(simulate(d, [fault]), by_hand(d, act=act))


def test_metrics_and_errors():
    d = design()
    r = simulate(d, [])
    assert math.isnan(r.input_fault_time) and math.isnan(r.state_fault_time) and np.isnan(r.recovery_time[0])
    r = simulate(d, [adrc.Fault("nan", 0.2, 0.3)])
    assert np.isfinite(r.recovery_time[0]) and r.recovery_time[0] >= 0
    assert r.state_fault_time == 0
    with pytest.raises(ValueError, match="kind must be one of 'nan'"):
        adrc.Fault("melt", 0.1)
    with pytest.raises(ValueError, match="on must be"):
        adrc.Fault("nan", 0.1, on="z")
    with pytest.raises(TypeError, match="faults\\[0\\]"):
        simulate(d, [{"kind": "nan", "begin": 0.1}])
    with pytest.raises(adrc.SimError, match="end = 0.1 s; expected end > start = 0.2"):
        simulate(d, [adrc.Fault("nan", 0.2, 0.1)])
    with pytest.raises(adrc.SimError, match="faults need the sampled controller"):
        adrc.simulate(adrc.plant_model(A, B, B, C), d, T=T, mode="continuous", faults=[adrc.Fault("nan", 0.2)])
    f = adrc.Fault("limit", 0.5, value=1.0)
    assert (f.kind, f.on, f.channel, f.start, math.isinf(f.end), f.value) == ("limit", "u", 0, 0.5, True, 1.0)
