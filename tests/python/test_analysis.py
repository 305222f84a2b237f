"""Loop analysis from Python (adrc.StateSpace, freqresp, hinfnorm, h2norm,
margins, analyze) against independent values: direct numpy solves, scipy's
frequency responses and Lyapunov solvers, brute-force crossings found by
scipy.optimize.brentq on dense grids, closed forms, the loop written out in
numpy from the design's matrices, and the CLI's JSON."""

import json
import subprocess

import numpy as np
import pytest
import scipy.linalg
import scipy.optimize
import scipy.signal

import adrc

# freqresp: ours (Hessenberg form, one solve per frequency) and a dense
# np.linalg.solve are both backward stable, so they differ by about
# cond(sI - A) eps (below 1e-13 on these systems); scipy goes through
# ss2tf and polynomial roots (tf2zpk), which loses a few more digits.
FREQRESP_RTOL = 1e-10
# Peak values and H2 norms: SLICOT AB13DD/SB03MD against a dense grid and a
# Lyapunov solve, both accurate to ~1e-13 here.
NORM_RTOL = 1e-9
# Crossing frequencies, margins: ours are refined by TOMS 748 to 2 ulp,
# brentq here to xtol = 1e-15 w; both land within a few ulp of the root.
MARGIN_RTOL = 1e-9


# ------------------------------------------------------------ helpers

def stable_system(rng, n, m, p, Ts=0.0, D=True):
    A = rng.normal(size=(n, n))
    ev = np.linalg.eigvals(A)
    if Ts > 0:  # spectral radius 0.9
        A *= 0.9 / np.abs(ev).max()
    else:  # slowest mode at -0.2 .. -1
        A -= (ev.real.max() + rng.uniform(0.2, 1.0)) * np.eye(n)
    B = rng.normal(size=(n, m))
    C = rng.normal(size=(p, n))
    Dm = 0.1 * rng.normal(size=(p, m)) if D else np.zeros((p, m))
    return A, B, C, Dm


def direct_freqresp(A, B, C, D, w, Ts=0.0):
    s = np.exp(1j * w * Ts) if Ts > 0 else 1j * w
    M = s[:, None, None] * np.eye(A.shape[0]) - A
    return C @ np.linalg.solve(M, np.broadcast_to(B, (len(w),) + B.shape)) + D


def max_rel(a, b):
    return np.max(np.abs(a - b) / np.maximum(np.abs(b), 1e-300))


# ------------------------------------------------------------ StateSpace

def test_state_space_attributes_and_1d_arguments():
    sys = adrc.StateSpace([[0, 1], [-2, -3]], [0, 1], [1, 0], 0)
    assert sys.B.shape == (2, 1) and sys.C.shape == (1, 2) and sys.D.shape == (1, 1)
    assert (sys.order, sys.inputs, sys.outputs, sys.discrete, sys.Ts) == (2, 1, 1, False, 0.0)
    assert repr(sys) == "StateSpace(order=2, inputs=1, outputs=1, continuous)"
    d = adrc.StateSpace(np.eye(3) * 0.5, np.ones((3, 2)), np.ones((1, 3)), [0.5, 0.25], Ts=0.01)
    assert d.D.shape == (1, 2) and d.discrete and repr(d).endswith("Ts=0.01)")
    assert isinstance(d, adrc.StateSpace)


@pytest.mark.parametrize("args,kw,match", [
    (([[0, 1], [-2, -3]], np.ones((3, 1)), [1, 0], 0), {}, "B is 3 x 1"),
    (([[0, 1], [-2, -3]], [0, 1], np.ones((1, 3)), 0), {}, "C is 1 x 3"),
    (([[0, 1], [-2, -3]], [0, 1], [1, 0], np.ones((2, 2))), {}, "D must have shape"),
    (([[0, np.nan], [-2, -3]], [0, 1], [1, 0], 0), {}, "A has a non-finite entry"),
    (([[0, 1], [-2, -3]], [0, np.inf], [1, 0], 0), {}, "B has a non-finite entry"),
    (([[0, 1], [-2, -3]], [0, 1], [1, 0], 0), {"Ts": -0.1}, "Ts = -0.1"),
    (([[0, 1], [-2, -3], [1, 1]], [0, 1], [1, 0], 0), {}, "A must be square"),
])
def test_state_space_bad_arguments_raise_value_error(args, kw, match):
    with pytest.raises(ValueError, match=match):
        adrc.StateSpace(*args, **kw)


def test_bad_frequencies_and_systems():
    sys = adrc.StateSpace([[-1.0]], [1.0], [1.0], 0)
    with pytest.raises(ValueError, match=r"w\[1\] = inf"):
        adrc.freqresp(sys, [1.0, np.inf])
    with pytest.raises(ValueError, match=r"w\[0\] = nan"):
        adrc.freqresp(sys, np.nan)
    with pytest.raises(TypeError, match="adrc.StateSpace"):
        adrc.hinfnorm((np.eye(2), np.ones((2, 1)), np.ones((1, 2)), 0))
    mimo = adrc.StateSpace(np.diag([-1.0, -2.0]), np.eye(2), np.eye(2), 0)
    with pytest.raises(adrc.DesignError, match="1 x 1"):
        adrc.margins(mimo)
    with pytest.raises(adrc.DesignError, match="increase strictly"):
        adrc.margins(sys, [1.0, 1.0, 2.0])


# ------------------------------------------------------------ freqresp

@pytest.mark.parametrize("seed,n,m,p,Ts", [(1, 3, 1, 1, 0.0), (2, 5, 2, 3, 0.0), (3, 4, 1, 1, 0.05),
                                           (4, 6, 3, 2, 0.1)])
def test_freqresp_against_numpy_and_scipy(seed, n, m, p, Ts):
    rng = np.random.default_rng(seed)
    A, B, C, D = stable_system(rng, n, m, p, Ts)
    sys = adrc.StateSpace(A, B, C, D, Ts)
    w = np.logspace(-2, np.log10(np.pi / Ts) if Ts else 2, 200)
    G = adrc.freqresp(sys, w)
    assert G.shape == (len(w), p, m) and G.dtype == np.complex128
    assert max_rel(G, direct_freqresp(A, B, C, D, w, Ts)) < FREQRESP_RTOL
    for i in range(p):  # scipy's freqresp is SISO only: one channel at a time
        for j in range(m):
            if Ts:
                _, h = scipy.signal.dlti(A, B[:, [j]], C[[i]], D[i, j], dt=Ts).freqresp(w * Ts)
            else:
                _, h = scipy.signal.StateSpace(A, B[:, [j]], C[[i]], D[i, j]).freqresp(w)
            assert max_rel(G[:, i, j], h) < FREQRESP_RTOL


# ------------------------------------------------------------ norms

def dense_sigma(A, B, C, D, Ts, w):
    return np.linalg.svd(direct_freqresp(A, B, C, D, w, Ts), compute_uv=False)[:, 0]


@pytest.mark.parametrize("seed,n,m,p,Ts", [(5, 3, 1, 1, 0.0), (6, 4, 2, 2, 0.0), (7, 5, 1, 2, 0.0),
                                           (8, 3, 1, 1, 0.1), (9, 5, 2, 3, 0.02)])
def test_hinfnorm_against_dense_grid(seed, n, m, p, Ts):
    rng = np.random.default_rng(seed)
    A, B, C, D = stable_system(rng, n, m, p, Ts)
    value, freq = adrc.hinfnorm(adrc.StateSpace(A, B, C, D, Ts))
    assert np.isfinite(freq)
    # Attained at the returned frequency ...
    assert abs(dense_sigma(A, B, C, D, Ts, np.array([freq]))[0] - value) < NORM_RTOL * value
    # ... and no point of a dense grid is above it.
    scale = np.abs(np.linalg.eigvals(A)).max() if not Ts else 1.0
    w = np.linspace(0, np.pi / Ts, 20001) if Ts else np.concatenate(([0.0], np.logspace(-4, 4, 20000) * scale))
    assert dense_sigma(A, B, C, D, Ts, w).max() <= value * (1 + NORM_RTOL)


def test_hinfnorm_unstable_is_infinite():
    value, freq = adrc.hinfnorm(adrc.StateSpace([[0.5]], [1.0], [1.0], 0))
    assert value == np.inf and np.isnan(freq)
    assert adrc.h2norm(adrc.StateSpace([[0.5]], [1.0], [1.0], 0)) == np.inf


@pytest.mark.parametrize("seed,n,m,p,Ts", [(10, 3, 1, 1, 0.0), (11, 5, 2, 3, 0.0), (12, 4, 1, 1, 0.1),
                                           (13, 6, 3, 2, 0.05)])
def test_h2norm_against_lyapunov(seed, n, m, p, Ts):
    rng = np.random.default_rng(seed)
    A, B, C, D = stable_system(rng, n, m, p, Ts, D=bool(Ts))
    if Ts:  # A W A' - W + B B' = 0; ||G||_2^2 = trace(C W C' + D D')
        W = scipy.linalg.solve_discrete_lyapunov(A, B @ B.T)
        ref = np.sqrt(np.trace(C @ W @ C.T + D @ D.T))
    else:  # A W + W A' + B B' = 0; ||G||_2^2 = trace(C W C')
        W = scipy.linalg.solve_continuous_lyapunov(A, -B @ B.T)
        ref = np.sqrt(np.trace(C @ W @ C.T))
    assert abs(adrc.h2norm(adrc.StateSpace(A, B, C, D, Ts)) - ref) < NORM_RTOL * ref
    if not Ts:  # a continuous feedthrough has an infinite H2 norm
        assert adrc.h2norm(adrc.StateSpace(A, B, C, np.ones((p, m)), Ts)) == np.inf


def test_poles():
    A = np.array([[0.0, 1.0], [-2.0, -3.0]])
    np.testing.assert_allclose(np.sort_complex(adrc.poles(adrc.StateSpace(A, [0, 1], [1, 0], 0))),
                               [-2.0, -1.0], rtol=1e-14)


# ------------------------------------------------------------ margins

def loop_gain(sys):
    return lambda w: direct_freqresp(sys.A, sys.B, sys.C, sys.D, np.atleast_1d(np.asarray(w, float)),
                                     sys.Ts)[:, 0, 0]


def brute_force_margins(sys, lo, hi, points=20000):
    """Crossings on a dense log grid over [lo, hi], refined by brentq."""
    L = loop_gain(sys)
    w = np.logspace(np.log10(lo), np.log10(hi), points)
    v = L(w)

    def roots(f, fv):
        out = []
        for k in np.flatnonzero(np.sign(fv[:-1]) != np.sign(fv[1:])):
            out.append(scipy.optimize.brentq(lambda x: f(x), w[k], w[k + 1], xtol=1e-15 * w[k], rtol=8.9e-16))
        return np.array(out)

    wg = roots(lambda x: np.log(np.abs(L(x)[0])), np.log(np.abs(v)))
    wp = roots(lambda x: L(x)[0].imag, v.imag)
    wp = [x for x in wp if L(x)[0].real < 0]
    if sys.discrete and L(hi)[0].real < 0 and hi * sys.Ts == pytest.approx(np.pi):
        wp.append(hi)  # l is real at the Nyquist frequency: a phase crossover if negative
    wp = np.array(wp)
    pm = np.mod(180 + np.degrees(np.angle(L(wg))) + 180, 360) - 180 if len(wg) else np.array([])
    gm = 1 / np.abs(L(wp)) if len(wp) else np.array([])
    return wg, pm, wp, gm


def assert_same_crossings(ours_w, ours_v, ref_w, ref_v, what):
    ours_w, ours_v = np.asarray(ours_w), np.asarray(ours_v)
    assert len(ours_w) == len(ref_w), f"{what}: ours at {ours_w}, brute force at {ref_w}"
    for w, v in zip(ours_w, ours_v):  # each of ours is one of scipy's ...
        k = np.argmin(np.abs(ref_w - w))
        assert abs(ref_w[k] - w) < MARGIN_RTOL * w, what
        assert abs(ref_v[k] - v) < MARGIN_RTOL * max(1.0, abs(v)), what
    for w in ref_w:  # ... and vice versa
        assert np.min(np.abs(ours_w - w)) < MARGIN_RTOL * w, what


@pytest.mark.parametrize("k", [1.0, 2.0, 10.0])
def test_margins_third_order_closed_form(k):
    # L = k / (s (s + 1) (s + 2)): phase -180 deg at w = sqrt(2), where |L| = k / 6.
    sys = adrc.StateSpace([[0, 1, 0], [0, 0, 1], [0, -2, -3]], [0, 0, 1], [k, 0, 0], 0)
    m = adrc.margins(sys)
    assert abs(m.gain_margin - 6 / k) < MARGIN_RTOL * 6 / k
    assert abs(m.gm_frequency - np.sqrt(2)) < MARGIN_RTOL
    # The gain crossover solves w^2 (w^2 + 1) (w^2 + 4) = k^2; PM = 90 - atan w - atan(w/2).
    wc = scipy.optimize.brentq(lambda x: x * x * (x * x + 1) * (x * x + 4) - k * k, 1e-6, 10, xtol=1e-15)
    assert abs(m.pm_frequency - wc) < MARGIN_RTOL * wc
    pm = 90 - np.degrees(np.arctan(wc) + np.arctan(wc / 2))
    assert abs(m.phase_margin - pm) < MARGIN_RTOL * max(1.0, abs(pm))
    assert abs(m.delay_margin - np.mod(pm, 360) * np.pi / 180 / wc) < MARGIN_RTOL * m.delay_margin
    assert (m.phase_margin > 0) == (k < 6)
    grid = adrc.frequency_grid(sys)
    wg, pmv, wp, gm = brute_force_margins(sys, grid[0], grid[-1])
    assert_same_crossings(m.pm_frequencies, m.phase_margins, wg, pmv, "gain crossovers")
    assert_same_crossings(m.gm_frequencies, m.gain_margins, wp, gm, "phase crossovers")


def random_loop(rng):
    """A stable scalar loop k N(s)/D(s), relative degree 3, positive DC gain."""
    poles = []
    while len(poles) < rng.integers(3, 6):
        wn = 10 ** rng.uniform(-1, 2)
        if rng.uniform() < 0.5:
            poles.append(-wn)
        else:
            zeta = rng.uniform(0.05, 0.9)
            poles += [wn * (-zeta + 1j * np.sqrt(1 - zeta * zeta)), wn * (-zeta - 1j * np.sqrt(1 - zeta * zeta))]
    zeros = -10 ** rng.uniform(-1, 2, size=len(poles) - 3)
    num, den = np.atleast_1d(np.real(np.poly(zeros))), np.real(np.poly(poles))
    dc = num[-1] / den[-1]
    num = num * 10 ** rng.uniform(0.3, 2) / dc
    A, B, C, D = scipy.signal.tf2ss(num, den)
    return adrc.StateSpace(A, B, C, D)


# Seeds 103 and 136 cross three times (gain and phase crossovers respectively).
@pytest.mark.parametrize("seed", [100, 101, 103, 112, 122, 136])
@pytest.mark.parametrize("sampled", [False, True])
def test_margins_random_loops_against_brute_force(seed, sampled):
    sys = random_loop(np.random.default_rng(seed))
    if sampled:  # its ZOH, at 0.5 / (the fastest pole)
        Ts = 0.5 / np.abs(adrc.poles(sys)).max()
        Ad, Bd, Cd, Dd, _ = scipy.signal.cont2discrete((sys.A, sys.B, sys.C, sys.D), Ts, "zoh")
        sys = adrc.StateSpace(Ad, Bd, Cd, Dd, Ts)
    m = adrc.margins(sys)
    grid = adrc.frequency_grid(sys)
    if sampled:
        assert grid[-1] == pytest.approx(np.pi / sys.Ts, rel=1e-15)
    wg, pm, wp, gm = brute_force_margins(sys, grid[0], grid[-1])
    assert len(wg) >= 1 or sampled
    assert_same_crossings(m.pm_frequencies, m.phase_margins, wg, pm, "gain crossovers")
    assert_same_crossings(m.gm_frequencies, m.gain_margins, wp, gm, "phase crossovers")
    np.testing.assert_allclose(m.delay_margins, np.mod(m.phase_margins, 360) * np.pi / 180 /
                               np.asarray(m.pm_frequencies), rtol=1e-14)
    # Disk margin: the peak of |S - 1/2|, on a dense grid refined by scipy's bounded Brent.
    L = loop_gain(sys)
    w = np.logspace(np.log10(grid[0]), np.log10(grid[-1]), 20000)
    dev = np.abs(1 / (1 + L(w)) - 0.5)
    k = int(np.argmax(dev))
    r = scipy.optimize.minimize_scalar(lambda x: -np.abs(1 / (1 + L(x)[0]) - 0.5), method="bounded",
                                       bounds=(w[max(k - 1, 0)], w[min(k + 1, len(w) - 1)]),
                                       options={"xatol": 1e-14 * w[k]})
    alpha = 1 / max(-r.fun, dev[k])
    assert abs(m.disk_margin - alpha) < MARGIN_RTOL * alpha
    assert abs(m.disk_gain_margin - (2 + alpha) / (2 - alpha)) < 1e-8 * m.disk_gain_margin
    assert abs(m.disk_phase_margin - np.degrees(2 * np.arctan(alpha / 2))) < 1e-8


# ------------------------------------------------------------ analyze

def written_out_loop(plant, d, w):
    """L(jw) = K(jw) P(jw): K = F (sI - A~ + B~u F + L C~)^{-1} L, P = C (sI - A)^{-1} B_u."""
    Ak = d.A_aug - d.Bu_aug @ d.F - d.L @ d.C_aug
    K = direct_freqresp(Ak, d.L, d.F, np.zeros((d.m, d.r)), w)
    P = direct_freqresp(plant.A, plant.Bu, plant.C, np.zeros((d.r, d.m)), w)
    return K @ P


def written_out_sampled_loop(plant, d, w, delay):
    """The same for the sampled loop, from the runtime core's equations
    (core/gains.hpp): e_c = e + M (y - C~ e), u = -F e_c,
    e+ = Phi e_c + Gam u + Lp (y - C~ e); the plant by scipy's ZOH."""
    e = d.eso
    Ts, Ct = e["Ts"], e["Ct"]
    Ec = np.eye(Ct.shape[1]) - e["M"] @ Ct
    PhiF = e["Phi"] - e["Gam"] @ d.F
    K = direct_freqresp(PhiF @ Ec - e["Lp"] @ Ct, PhiF @ e["M"] + e["Lp"], d.F @ Ec, d.F @ e["M"], w, Ts)
    if delay:
        K = K * np.exp(-1j * w * Ts)[:, None, None]
    Ad, Bd, *_ = scipy.signal.cont2discrete((plant.A, plant.Bu, plant.C, np.zeros((d.r, d.m))), Ts, "zoh")
    return K @ direct_freqresp(Ad, Bd, plant.C, np.zeros((d.r, d.m)), w, Ts)


# The loop of the analysis (FrequencyResponse: an LU solve of (sI - A) per
# frequency) against the written-out product K(w) P(w): 1e-9 relative on the
# whole grid. These loops are badly scaled (entries 1/40 .. 6.4e7, an
# integrator at s = 0 / z = 1); a dense np.linalg.solve on L_i agrees with
# the written-out loop to 7e-11, and with a 50-digit mpmath evaluation to
# 1.4e-11. (An earlier Hessenberg-based evaluation lost digits as 1/w here:
# 5e-7 at 0.01 rad/s; this test caught it.)
LOOP_RTOL = 1e-9
LOOP_W_MIN = 0.0  # [rad/s]: the whole grid
LOOP_TARGET_RTOL = 1e-9


def case_study_loops(scenarios, name):
    s = adrc.load_scenario(scenarios / name)
    return s, adrc.analyze(s), s.designs()


def test_analyze_case_study_loop_against_numpy(scenarios):
    s, cases, designs = case_study_loops(scenarios, "paper_case_study.toml")
    assert [c.name for c in cases] == [c[0] for c in s.cases]
    for c, d in zip(cases, designs):
        a = c.continuous
        assert c.sampled is None and not a.sampled and a.stable
        assert isinstance(a.grid, np.ndarray) and a.grid.ndim == 1 and len(a.grid) > 100
        w = a.grid[a.grid >= LOOP_W_MIN]
        Lw = a.loop(w)
        assert Lw.shape == (len(w), 1, 1)
        assert max_rel(Lw, written_out_loop(s.plant, d, w)) < LOOP_RTOL
        # S and T come from the closed loop's realization, S = 1 + (a term near
        # -1 where |L| ~ 1e7): absolute errors ~ eps, so 1e-9 relative plus 1e-14.
        S = a.sensitivity(w)
        assert np.all(np.abs(S - 1 / (1 + Lw)) <= LOOP_RTOL * np.abs(1 / (1 + Lw)) + 1e-14)
        assert np.all(np.abs(a.complementary(w) - Lw / (1 + Lw)) <= LOOP_RTOL * np.abs(Lw / (1 + Lw)) + 1e-14)
        # The closed-loop poles are the design's (plant and observer). The triple
        # observer pole at -400 splits by ~(eps ||A||)^(1/3) in any eigensolver:
        # compare the characteristic polynomials, to 1e-9 of each coefficient.
        np.testing.assert_allclose(np.poly(a.poles).real, np.poly(d.closed_loop_poles).real, rtol=1e-9)
        assert a.Ms[0] >= np.abs(a.sensitivity(a.grid)).max() * (1 - 1e-12)
        m = a.input[0]
        assert isinstance(m, adrc.StabilityMargins) and len(a.output) == 1
        assert abs(np.abs(a.loop([m.pm_frequency])[0, 0, 0]) - 1) < 1e-12
        # noise -> u: K strictly proper here, so a finite H2 norm (Lyapunov, as above).
        nu = a.systems.noise_to_u()
        W = scipy.linalg.solve_continuous_lyapunov(nu.A, -nu.B @ nu.B.T)
        h2 = np.sqrt(np.trace(nu.C @ W @ nu.C.T))
        assert not nu.D.any() and abs(a.noise_to_u_h2 - h2) < NORM_RTOL * h2
    with pytest.raises(adrc.ScenarioError, match="conventional"):
        adrc.analyze(s, case="no such case")
    with pytest.raises(TypeError, match="Scenario"):
        adrc.analyze(42)


def test_analyze_sampled_loop_against_numpy(scenarios):
    path = scenarios / "paper_case_study_sampled.toml"
    s = adrc.load_scenario(path)
    (c,) = adrc.analyze(path, case="diag(1,10)")
    d = s.designs()[[n for n, _ in s.cases].index("diag(1,10)")]
    a = c.sampled
    assert c.name == "diag(1,10)" and c.continuous is not None and not c.continuous.sampled
    assert a.sampled and a.Ts == d.Ts and a.stable
    assert a.grid[-1] == pytest.approx(np.pi / a.Ts, rel=1e-12)
    w = a.grid[a.grid >= LOOP_W_MIN]
    assert max_rel(a.loop(w), written_out_sampled_loop(s.plant, d, w, a.one_sample_delay)) < LOOP_RTOL
    assert a.spectral_radius == pytest.approx(np.abs(a.poles).max(), rel=1e-14)
    with pytest.raises(ValueError, match=r"w\[0\] = nan"):
        a.loop([np.nan])


def test_analyze_loops_on_the_whole_grid_to_1e_9(scenarios):
    for name in ("paper_case_study.toml", "paper_case_study_sampled.toml"):
        s, cases, designs = case_study_loops(scenarios, name)
        for c, d in zip(cases, designs):
            for a in (c.continuous, c.sampled):
                if a is None:
                    continue
                ref = (written_out_sampled_loop(s.plant, d, a.grid, a.one_sample_delay) if a.sampled
                       else written_out_loop(s.plant, d, a.grid))
                assert max_rel(a.loop(a.grid), ref) < LOOP_TARGET_RTOL


def test_analyze_to_dict_is_the_cli_json(scenarios, cli):
    for name, case in (("paper_case_study.toml", None), ("paper_case_study_sampled.toml", "diag(1,100)")):
        path = scenarios / name
        cmd = [cli, "analyze", str(path), "--json"] + (["--case", case] if case else [])
        out = json.loads(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)
        cases = adrc.analyze(path, case=case)
        assert [c.to_dict() for c in cases] == out["cases"]
        assert {c.scenario for c in cases} == {out["scenario"]}
        for c, j in zip(cases, out["cases"]):
            assert c.continuous.to_dict() == j["continuous"]
            if c.sampled is not None:
                assert c.sampled.to_dict() == j["sampled"]
            assert c.continuous.input[0].phase_margin == j["continuous"]["input_margins"][0]["phase_margin"]


def test_plot_bode(scenarios):
    import adrc.plot
    (c,) = adrc.analyze(scenarios / "paper_case_study_sampled.toml", case="conventional")
    fig = adrc.plot.bode(c)  # continuous and sampled
    mag, phase = fig.axes
    assert len(mag.lines) >= 6 and len(phase.lines) >= 2
    fig = adrc.plot.bode(c.continuous, w=np.logspace(-1, 4, 50))
    assert len(fig.axes[0].lines[0].get_xdata()) == 50
    with pytest.raises(TypeError, match="LoopAnalysis"):
        adrc.plot.bode(42)
