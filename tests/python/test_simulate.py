"""adrc.simulate against an independent integration: the case study's closed
loop written here from the paper's equations (15)-(18) and integrated by
scipy's solve_ivp (DOP853, tight tolerances); plus scenario files, the
Result layout and the GIL."""

import threading
import time

import numpy as np
import pytest
import scipy.integrate
import scipy.linalg

import adrc

# adrc integrates with fixed-step RK4 at h = 1e-4 s against DOP853 at
# rtol = atol = 1e-12 here. The fastest mode is the observer's (-400 1/s,
# h * 400 = 0.04), so RK4's global error is ~ (0.04)^4 / 5! of the fast
# transient. Measured (max |dy| / max |y|): 4e-13 .. 1.2e-10 for the smooth
# runs; 8e-8 .. 3.3e-7 where the input saturates (the kink at |u| = 10 falls
# between RK stages, first order there). The IAE integrates |e|, whose kinks
# at the zero crossings cost RK4 its order too: measured 4e-10 .. 7e-8
# relative. The bounds are about 3x the measured worst case.
Y_RTOL_SMOOTH = 1e-9       # max |y_adrc - y_ivp| / max |y_ivp|
IAE_RTOL_SMOOTH = 3e-7
Y_RTOL_SATURATED = 1e-6
IAE_RTOL_SATURATED = 1e-6
U_MAX = 10.0
B_TRUE = 10.5


def paper_closed_loop(Gamma, d_of_t):
    """Eqs. (15)-(18): plant (15) with the true gain 10.5, the continuous GESO
    of eq. (4) on the model (17), u = -K e^ + u_D with u_D from (18), |u| <= 10.
    State [x1, x2, e1^, e2^, e3^, int |y| dt]. Returns (rhs, u_of_state)."""
    A = np.array([[0.0, 1.0], [1 / 40, 1 / 40]])
    Bu = np.array([[0.0], [10.0]])
    X = scipy.linalg.solve_continuous_are(A, Bu, np.diag([20.0, 1.0]), np.array([[100.0]]))
    K = (Bu.T @ X / 100.0)[0]  # [0.44972058, 0.31864928]
    At = np.array([[0.0, 1.0, 0.0], [1 / 40, 1 / 40, 1.0], [0.0, 0.0, 0.0]])
    Bt = np.array([0.0, 10.0, 0.0])
    Ct = np.array([1.0, 0.0, 0.0])
    # L by matching the characteristic polynomial to (s + 400)^3: affine in L.
    p0 = np.poly(At)
    J = np.column_stack([np.poly(At - np.outer(np.eye(3)[i], Ct)) - p0 for i in range(3)])[1:]
    L = np.linalg.solve(J, (np.poly([-400.0] * 3) - p0)[1:])
    bu = Bu[:, 0]

    def u_of(z):
        eh = z[2:5]
        uD = bu @ (-Gamma @ eh[:2] - np.array([0.0, eh[2]])) / (bu @ bu)  # eq. (18)
        return np.clip(-K @ eh[:2] + uD, -U_MAX, U_MAX)

    def rhs(t, z):
        x1, x2 = z[0], z[1]
        u = u_of(z)
        y = x1
        dx2 = (x1 + x2 + np.sin(x1) + np.sin(x2)) / 40 + d_of_t(t) + B_TRUE * u
        deh = At @ z[2:5] + Bt * u + L * (y - Ct @ z[2:5])
        return np.concatenate([[x2, dx2], deh, [abs(y)]])

    return rhs, u_of


def integrate(Gamma, d_of_t, breakpoints, T, t_eval):
    rhs, u_of = paper_closed_loop(Gamma, d_of_t)
    edges = [0.0] + [b for b in breakpoints if 0 < b < T] + [T]
    z = np.zeros(6)
    ts, zs = [], []
    for a, b in zip(edges[:-1], edges[1:]):
        te = t_eval[(t_eval >= a) & (t_eval <= b)]
        sol = scipy.integrate.solve_ivp(rhs, (a, b), z, method="DOP853", rtol=1e-12, atol=1e-12,
                                        t_eval=te, max_step=5e-3)
        assert sol.success, sol.message
        ts.append(sol.t)
        zs.append(sol.y.T)
        z = sol.y[:, -1].copy()
    t = np.concatenate(ts)
    Z = np.vstack(zs)
    _, idx = np.unique(t, return_index=True)
    return t[idx], Z[idx], np.array([u_of(zz) for zz in Z[idx]]), z[5]


CASES = {
    "sin": (lambda t: 2 * np.sin(t), [], adrc.Signal.sine(2.0, 1.0), 10.0),
    "pulse": (lambda t: 1.0 if 0.1 <= t < 0.5 else 0.0, [0.1, 0.5], adrc.Signal.pulse(0.1, 0.5, 1.0), 10.0),
    # Saturates: 150 needs |u| > 14 (limit 10) for 0.1 s.
    "saturating": (lambda t: 150.0 if 0.1 <= t < 0.2 else 0.0, [0.1, 0.2], adrc.Signal.pulse(0.1, 0.2, 150.0), 3.0),
}


@pytest.mark.parametrize("case", list(CASES))
@pytest.mark.parametrize("gamma", [0.0, 10.0])
def test_case_study_vs_solve_ivp(case, gamma):
    d_fn, bps, signal, T = CASES[case]
    Gamma = np.diag([1.0, gamma]) if gamma else np.zeros((2, 2))
    d = adrc.design("case_study", np.diag([20.0, 1.0]), 100.0, observer=[-400.0] * 3, Gamma=Gamma,
                    u_min=[-U_MAX], u_max=[U_MAX])
    r = adrc.simulate("case_study", d, T=T, h=1e-4, disturbance=signal, record_every=10, mode="continuous")
    assert r.t.shape == (int(round(T / 1e-3)) + 1,)
    assert r.y.shape == (len(r.t), 1) and r.x.shape == (len(r.t), 2) and r.ehat.shape == (len(r.t), 3)
    t, Z, u, iae = integrate(Gamma, d_fn, bps, T, r.t)
    np.testing.assert_allclose(t, r.t, rtol=0, atol=1e-12)
    saturating = case == "saturating"
    y_rtol = Y_RTOL_SATURATED if saturating else Y_RTOL_SMOOTH
    iae_rtol = IAE_RTOL_SATURATED if saturating else IAE_RTOL_SMOOTH
    scale = np.abs(Z[:, 0]).max()
    err = np.abs(r.y[:, 0] - Z[:, 0]).max() / scale
    print(f"{case} Gamma22={gamma}: max|dy|/max|y| = {err:.2e}, IAE {r.iae[0]:.10e} vs {iae:.10e} "
          f"(rel {abs(r.iae[0] - iae) / iae:.2e}), saturated {r.saturated_fraction:.4f}")
    assert err <= y_rtol
    assert abs(r.iae[0] - iae) <= iae_rtol * iae
    np.testing.assert_allclose(r.u[:, 0], u, atol=y_rtol * U_MAX * 10)
    assert (r.saturated_fraction > 0) == saturating
    assert (r.max_abs_u[0] == pytest.approx(U_MAX)) == saturating


def test_table1_iae_near_paper(scenarios):
    # The published Table 1 values, within the documented ratio band (docs/reproduction.md).
    run = adrc.run_scenario(scenarios / "paper_case_study.toml", record=False)
    s = adrc.load_scenario(scenarios / "paper_case_study.toml")
    assert run.gammas == [c[0] for c in s.cases] and run.cases == ["sin", "pulse"]
    tab = run.table("iae")
    assert tab.shape == (4, 2)
    ref = s.reference["iae"]
    for i, g in enumerate(run.gammas):
        for k, c in enumerate(run.cases):
            assert 0.5 < tab[i, k] / ref[c][g] < 2.0
    # The paper's claim: a larger Gamma lowers the IAE.
    assert np.all(np.diff(tab[:, 0]) < 0) and np.all(np.diff(tab[:, 1]) < 0)


def test_scenario_cell_equals_objects(scenarios):
    r1 = adrc.simulate(scenarios / "paper_case_study.toml", gamma="diag(1,10)", case="sin")
    assert r1.label == "diag(1,10) / sin"
    d = adrc.design("case_study", np.diag([20.0, 1.0]), 100.0, observer=[-400.0] * 3,
                    Gamma=np.diag([1.0, 10.0]), u_min=[-10], u_max=[10])
    r2 = adrc.simulate("case_study", d, T=10, h=1e-4, disturbance=adrc.Signal.sine(2, 1), record_every=10,
                       mode="continuous")
    np.testing.assert_array_equal(r1.y, r2.y)  # the same C++ run: bit-identical
    assert r1.iae[0] == r2.iae[0]
    with pytest.raises(ValueError, match="cells"):
        adrc.simulate(scenarios / "paper_case_study.toml")
    with pytest.raises(adrc.ScenarioError, match="nope"):
        adrc.simulate(scenarios / "paper_case_study.toml", gamma="nope", case="sin")


def test_sampled_simulation_runs_the_runtime_controller():
    d = adrc.design("case_study", np.diag([20.0, 1.0]), 100.0, observer=[-400.0] * 3, Ts=1e-3,
                    u_min=[-10], u_max=[10])
    r = adrc.simulate("case_study", d, T=2.0, h=1e-4, disturbance=adrc.Signal.pulse(0.1, 0.5, 1.0),
                      record_every=10)
    assert r.sampled and r.Ts == 1e-3
    # Zero-order hold: u is constant over each sample period (10 recorded points).
    assert np.all(r.u[1:10, 0] == r.u[1, 0])
    # Replay the recorded y (at the sample times) through adrc.Controller:
    # the same core code, so the same u, bit for bit.
    c = adrc.Controller(d)
    for k in range(len(r.t) - 1):
        assert c.step(r.y[k, 0]) == r.u[k, 0], k


def test_errors(tmp_path, cli):
    d = adrc.design("case_study", np.diag([20.0, 1.0]), 100.0, observer=400.0)
    with pytest.raises(adrc.SimError) as e:
        adrc.simulate("case_study", d, h=-1.0)
    assert isinstance(e.value, ValueError)
    with pytest.raises(adrc.SimError, match="diverge|bound"):
        adrc.simulate("case_study", d, T=5, disturbance=adrc.Signal.constant(1e4), divergence_bound=10.0)
    with pytest.raises(TypeError):
        adrc.simulate("case_study", d, disturbance=[lambda t: 0.0])
    with pytest.raises(TypeError):
        adrc.simulate("case_study", "not a design")
    # A scenario error carries the same message as the CLI prints.
    bad = tmp_path / "bad.toml"
    bad.write_text('name = "bad"\n[plant]\nbuiltin = "case_study"\n[lq]\nQ = [[20.0, 0.0], [0.0, 1.0]]\n'
                   'R = [[-1.0]]\n[observer]\nbandwidth = 400.0\n')
    with pytest.raises(adrc.ScenarioError) as e:
        adrc.load_scenario(bad).designs()
    import subprocess
    p = subprocess.run([cli, "design", str(bad)], capture_output=True, text=True)
    assert p.returncode == 2
    assert p.stderr.strip() == f"adrc: error: {e.value}"
    with pytest.raises(adrc.ScenarioError, match="missing.toml"):
        adrc.load_scenario(tmp_path / "missing.toml")


def test_gil_released_during_simulation():
    d = adrc.design("case_study", np.diag([20.0, 1.0]), 100.0, observer=[-400.0] * 3)
    started, done = threading.Event(), threading.Event()

    def run():
        started.set()
        adrc.simulate("case_study", d, T=20.0, h=1e-5, record_every=0)
        done.set()

    th = threading.Thread(target=run)
    th.start()
    started.wait()
    ticks = 0
    t0 = time.perf_counter()
    while not done.is_set():
        ticks += 1
        time.sleep(0)
    elapsed = time.perf_counter() - t0
    th.join()
    # Had the simulation kept the GIL, this loop could not run while it ran
    # (at most a tick or two before the thread entered C++).
    assert elapsed > 0.05 and ticks > 100, (elapsed, ticks)
