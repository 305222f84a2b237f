"""Design functions against independent values: scipy's Riccati solvers and
discretization, numpy constructions, the paper's published gains and
closed forms."""

import numpy as np
import pytest
import scipy.linalg
import scipy.signal

import adrc

# Both CARE solvers are backward stable; on these well-conditioned problems
# their solutions agree to a few hundred ulps of ||X||.
RICCATI_RTOL = 1e-10
# The paper's K_LQ with the 8 digits quoted in the brief / docs.
K_PAPER = np.array([[0.44972058, 0.31864928]])
K_PAPER_ATOL = 5e-9

A_CS = np.array([[0.0, 1.0], [1 / 40, 1 / 40]])
B_CS = np.array([[0.0], [10.0]])
Q_CS = np.diag([20.0, 1.0])
R_CS = np.array([[100.0]])


def random_system(rng, n, m):
    A = rng.normal(size=(n, n))
    B = rng.normal(size=(n, m))
    Q = rng.normal(size=(n, n))
    Q = Q @ Q.T + 0.1 * np.eye(n)
    R = rng.normal(size=(m, m))
    R = R @ R.T + 0.5 * np.eye(m)
    return A, B, Q, R


def test_lqr_case_study_matches_paper_and_scipy():
    K, P, E = adrc.lqr(A_CS, B_CS, Q_CS, R_CS)
    assert K.shape == (1, 2) and P.shape == (2, 2) and E.shape == (2,)
    assert np.iscomplexobj(E)
    X = scipy.linalg.solve_continuous_are(A_CS, B_CS, Q_CS, R_CS)
    np.testing.assert_allclose(P, X, rtol=RICCATI_RTOL, atol=RICCATI_RTOL * np.abs(X).max())
    np.testing.assert_allclose(K, np.linalg.solve(R_CS, B_CS.T @ X), rtol=RICCATI_RTOL)
    np.testing.assert_allclose(K, K_PAPER, atol=K_PAPER_ATOL)
    np.testing.assert_allclose(np.sort_complex(E), np.sort_complex(np.linalg.eigvals(A_CS - B_CS @ K)),
                               rtol=1e-10)


@pytest.mark.parametrize("n,m,seed", [(2, 1, 1), (3, 1, 2), (4, 2, 3), (6, 3, 4)])
def test_lqr_and_care_random_vs_scipy(n, m, seed):
    A, B, Q, R = random_system(np.random.default_rng(seed), n, m)
    X = scipy.linalg.solve_continuous_are(A, B, Q, R)
    K, P, E = adrc.lqr(A, B, Q, R)
    scale = np.abs(X).max()
    np.testing.assert_allclose(P, X, atol=RICCATI_RTOL * scale)
    np.testing.assert_allclose(K, np.linalg.solve(R, B.T @ X), atol=RICCATI_RTOL * np.abs(K).max())
    Xc, L, G = adrc.care(A, B, Q, R)
    np.testing.assert_allclose(Xc, X, atol=RICCATI_RTOL * scale)
    assert G.shape == (m, n) and L.shape == (n,)
    assert np.all(L.real < 0)
    *_, res = adrc.care(A, B, Q, R, return_residual=True)
    assert res < 1e-12


@pytest.mark.parametrize("n,m,seed", [(2, 1, 5), (4, 2, 6)])
def test_dlqr_and_dare_vs_scipy(n, m, seed):
    A, B, Q, R = random_system(np.random.default_rng(seed), n, m)
    X = scipy.linalg.solve_discrete_are(A, B, Q, R)
    K, P, E = adrc.dlqr(A, B, Q, R)
    np.testing.assert_allclose(P, X, atol=RICCATI_RTOL * np.abs(X).max())
    Kref = np.linalg.solve(R + B.T @ X @ B, B.T @ X @ A)
    np.testing.assert_allclose(K, Kref, atol=RICCATI_RTOL * np.abs(Kref).max())
    assert np.all(np.abs(E) < 1)
    Xd, L, G = adrc.dare(A, B, Q, R)
    np.testing.assert_allclose(Xd, X, atol=RICCATI_RTOL * np.abs(X).max())


def test_python_control_style_arguments():
    # 1-D B for SISO, scalar R, lists; the system form lqr(sys, Q, R).
    K1, P1, _ = adrc.lqr(A_CS.tolist(), [0, 10], [[20, 0], [0, 1]], 100)
    K2, P2, _ = adrc.lqr(A_CS, B_CS, Q_CS, R_CS)
    np.testing.assert_array_equal(K1, K2)
    np.testing.assert_array_equal(P1, P2)

    class Sys:
        A, B = A_CS, B_CS
    K3, _, _ = adrc.lqr(Sys(), Q_CS, R_CS)
    np.testing.assert_array_equal(K3, K2)
    X, L, G = adrc.care(A_CS, [0, 10], Q_CS, 100)
    np.testing.assert_allclose(G, K2, rtol=1e-14)
    # Integer arrays are accepted as floats.
    Ki, _, _ = adrc.lqr(np.array([[0, 1], [0, 0]]), np.array([0, 1]), np.eye(2, dtype=int), 1)
    np.testing.assert_allclose(Ki, [[1.0, np.sqrt(3.0)]], rtol=1e-12)  # double integrator, closed form


def test_place_and_acker():
    rng = np.random.default_rng(7)
    A = rng.normal(size=(4, 4))
    B = rng.normal(size=(4, 1))
    p = np.array([-1.0, -2.0, -3.0 + 1j, -3.0 - 1j])
    Kp = adrc.place(A, B, p)
    Ka = adrc.acker(A, B[:, 0], p)
    assert Kp.shape == (1, 4) and Ka.shape == (1, 4)
    ref = scipy.signal.place_poles(A, B, p).gain_matrix  # SISO: the gain is unique
    np.testing.assert_allclose(Kp, ref, rtol=1e-8)
    np.testing.assert_allclose(Ka, ref, rtol=1e-8)
    # Repeated poles, which scipy's place_poles refuses for SISO.
    Kr = adrc.place(A_CS, B_CS, [-5, -5])
    np.testing.assert_allclose(np.poly(A_CS - B_CS @ Kr), np.poly([-5, -5]), rtol=1e-10)


def test_ctrb_obsv_c2d():
    rng = np.random.default_rng(8)
    A = rng.normal(size=(3, 3))
    B = rng.normal(size=(3, 2))
    C = rng.normal(size=(1, 3))
    np.testing.assert_allclose(adrc.ctrb(A, B), np.hstack([B, A @ B, A @ A @ B]), rtol=1e-14)
    np.testing.assert_allclose(adrc.obsv(A, C[0]), np.vstack([C, C @ A, C @ A @ A]), rtol=1e-14)
    Ts = 0.05
    Ad, Bd = adrc.c2d(A, B, Ts)
    ref = scipy.signal.cont2discrete((A, B, C, np.zeros((1, 2))), Ts, method="zoh")
    np.testing.assert_allclose(Ad, ref[0], rtol=1e-12)
    np.testing.assert_allclose(Bd, ref[1], rtol=1e-12, atol=1e-15)
    Ae, Be = adrc.c2d(A, B, Ts, "euler")
    np.testing.assert_allclose(Ae, np.eye(3) + A * Ts, rtol=1e-15)
    np.testing.assert_allclose(Be, B * Ts, rtol=1e-15)


def observer_gain_by_char_poly(At, Ct, poles):
    """L with det(sI - At + L Ct) = prod(s - p), independently of the library:
    for one output the characteristic polynomial is affine in L."""
    N = At.shape[0]
    p0 = np.poly(At)
    J = np.column_stack([np.poly(At - np.eye(N)[:, [i]] @ Ct) - p0 for i in range(N)])[1:]
    return np.linalg.solve(J, (np.poly(poles) - p0)[1:])


def test_case_study_design_closed_forms():
    G = np.diag([1.0, 10.0])
    d = adrc.design("case_study", Q_CS, R_CS, observer=[-400, -400, -400], Gamma=G, u_min=[-10], u_max=[10])
    At = np.array([[0, 1, 0], [1 / 40, 1 / 40, 1], [0, 0, 0]])
    Ct = np.array([[1.0, 0, 0]])
    Lref = observer_gain_by_char_poly(At, Ct, [-400] * 3)
    np.testing.assert_allclose(d.L[:, 0], Lref, rtol=1e-10)
    np.testing.assert_allclose(d.K, K_PAPER, atol=K_PAPER_ATOL)
    Pi = np.array([[0.0, 0.1]])  # (B'B)^-1 B' with B = [0; 10]
    np.testing.assert_allclose(d.Pi, Pi, rtol=1e-15)
    np.testing.assert_allclose(d.F, np.hstack([d.K + Pi @ G, Pi @ np.array([[0.0], [1.0]])]), rtol=1e-14)
    assert d.L.shape == (3, 1) and d.F.shape == (1, 3) and d.observer_poles.shape == (3,)
    assert d.Ts is None and d.eso is None and d.sampled_poles is None
    assert d.closed_loop_poles.shape == (5,) and np.all(d.closed_loop_poles.real < 0)
    assert any("controllable" in c for c in d.checks)
    # The design by bandwidth is the same observer.
    d2 = adrc.design(adrc.case_study_model(), Q_CS, 100, observer=400.0, Gamma=G)
    np.testing.assert_allclose(d2.L, d.L, rtol=1e-12)


def test_sampled_design_and_plant_model():
    p = adrc.plant_model([[0, 1], [1 / 40, 1 / 40]], [0, 10], [0, 1], [1, 0])
    assert (p.n, p.m, p.q, p.r) == (2, 1, 1, 1)
    d = adrc.design(p, Q_CS, R_CS, observer=[-400] * 3, Ts=1e-3)
    assert d.Ts == 1e-3 and d.eso["Phi"].shape == (3, 3) and d.spectral_radius < 1
    At = np.array([[0, 1, 0], [1 / 40, 1 / 40, 1], [0, 0, 0]])
    np.testing.assert_allclose(d.eso["Phi"], np.eye(3) + 1e-3 * At, rtol=1e-15)  # forward Euler


# ------------------------------------------------------------------ errors

def test_design_errors_are_value_errors_with_the_cpp_message():
    with pytest.raises(adrc.DesignError) as e:
        adrc.lqr(A_CS, B_CS, Q_CS, -1.0)
    assert isinstance(e.value, ValueError) and isinstance(e.value, adrc.Error)
    assert "R" in str(e.value)
    with pytest.raises(adrc.DesignError, match="Gamma"):
        adrc.design("case_study", Q_CS, R_CS, observer=400.0, Gamma=-np.eye(2))
    with pytest.raises(adrc.DesignError, match="controllable"):
        adrc.design(([[0, 1], [0, 0]], [1, 0], [0, 1], [1, 0]), Q_CS, 1.0, observer=10.0)
    with pytest.raises(adrc.DesignError):
        adrc.lqr(A_CS, B_CS, [[np.nan, 0], [0, 1]], R_CS)


@pytest.mark.parametrize("call,exc", [
    (lambda: adrc.lqr(A_CS, B_CS, Q_CS, "x"), TypeError),
    (lambda: adrc.lqr(A_CS + 1j, B_CS, Q_CS, R_CS), TypeError),
    (lambda: adrc.lqr(A_CS, B_CS, np.zeros((2, 2, 2)), R_CS), ValueError),
    (lambda: adrc.lqr(A_CS, B_CS, [1.0, 2.0], R_CS), ValueError),
    (lambda: adrc.lqr(A_CS, B_CS, np.eye(3), R_CS), ValueError),
    (lambda: adrc.lqr(A_CS, np.ones((3, 1)), Q_CS, R_CS), ValueError),
    (lambda: adrc.lqr(np.ones((2, 3)), B_CS, Q_CS, R_CS), ValueError),
    (lambda: adrc.lqr([[1, 2], [3]], B_CS, Q_CS, R_CS), ValueError),
    (lambda: adrc.lqr(A_CS, B_CS, Q_CS), TypeError),
    (lambda: adrc.lqr(None, B_CS, Q_CS, R_CS), TypeError),
    (lambda: adrc.lqr(np.zeros((0, 0)), np.zeros((0, 1)), np.zeros((0, 0)), 1.0), ValueError),
    (lambda: adrc.place(A_CS, B_CS, ["a", "b"]), TypeError),
    (lambda: adrc.place(A_CS, B_CS, [-1]), ValueError),
    (lambda: adrc.c2d(A_CS, B_CS, -1.0), ValueError),
    (lambda: adrc.c2d(A_CS, B_CS, 0.1, "tustin"), ValueError),
    (lambda: adrc.design("case_study", Q_CS, R_CS), ValueError),
    (lambda: adrc.design("case_study", Q_CS, R_CS, observer=[-1, -2]), ValueError),
    (lambda: adrc.design("case_study", Q_CS, R_CS, observer=10.0, u_min=[-1]), ValueError),
    (lambda: adrc.design("case_study", Q_CS, R_CS, observer=10.0, form="x"), ValueError),
    (lambda: adrc.design(42, Q_CS, R_CS, observer=10.0), TypeError),
    (lambda: adrc.bandwidth_poles(-1.0, 3), ValueError),
    (lambda: adrc.bandwidth_poles("a", 3), TypeError),
])
def test_bad_arguments_raise_clear_errors(call, exc):
    with pytest.raises(exc) as e:
        call()
    assert str(e.value)  # a message, not a bare exception
