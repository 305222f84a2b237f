"""Plants from Python: every builtin of the registry, equation plants given
as strings (adrc.equations), plants given as Python functions
(adrc.callable_plant), design by linearization, and simulate()'s defaults
read from C++.

The equation and callable plants are checked against the compiled builtin
case_study (src/sim/plants/case_study.cpp, eq. 15), an independent
implementation of the same dynamics; the linearizations against the
Jacobians of eq. (15) worked out by hand."""

import gc
import inspect
import math
import threading
import weakref

import numpy as np
import pytest

import adrc

PLANTS = adrc.plants()
NAMES = [p["name"] for p in PLANTS]

# The case study of the paper: eqs. (15)-(18), the design of Table 1 with
# Gamma = diag(1, 10), continuous RK4 at h = 1e-4 s for T = 10 s, d = 2 sin t.
Q_CS = np.diag([20.0, 1.0])
R_CS = 100.0
CASE_STUDY_TEXT = "(x1 + x2 + sin(x1) + sin(x2)) / 40 + d + b * u"
RUN = dict(T=10.0, h=1e-4, integrator="rk4", mode="continuous", disturbance=adrc.Signal.sine(2.0, 1.0))


def case_study_design():
    return adrc.design("case_study", Q_CS, R_CS, observer=[-400.0] * 3, Gamma=np.diag([1.0, 10.0]),
                       u_min=[-10.0], u_max=[10.0])


def case_study_equations(**kw):
    return adrc.equations(["x1", "x2"], ["u"], ["x2", CASE_STUDY_TEXT], ["x1"], disturbances=["d"],
                          parameters={"b": 10.5}, **kw)


def case_study_f(t, x, u, d):
    # Eq. (15) with the true gain 10.5, the builtin's operations in its order.
    return [x[1], (x[0] + x[1] + math.sin(x[0]) + math.sin(x[1])) / 40 + d[0] + 10.5 * u[0]]


@pytest.fixture(scope="module")
def builtin_iae():
    return adrc.simulate("case_study", case_study_design(), **RUN).iae[0]


# ------------------------------------------------------------------ the registry

@pytest.mark.parametrize("name", NAMES)
def test_every_registered_plant_is_reachable(name):
    info = PLANTS[NAMES.index(name)]
    spec = adrc.PlantSpec.builtin(name)
    assert spec.name == name
    assert (spec.n, spec.m, spec.r, spec.p) == tuple(len(info[k]) for k in ("states", "inputs", "outputs",
                                                                           "disturbances"))
    assert spec.analytic_model == info["analytic_model"]
    # The defaults round-trip: each parameter set to its declared default.
    for p in info["parameters"]:
        assert spec.parameters[p["name"]] == p["default"]
        if not p["derived"]:
            again = adrc.PlantSpec.builtin(name, **{p["name"]: p["default"]})
            assert again.parameters == spec.parameters
    model = adrc._plants.design_model(name)  # the design model design(name, ...) uses
    # Its inputs and outputs are the plant's; it may have fewer states (the
    # IWP's model leaves out its actuator).
    assert (model.m, model.r) == (spec.m, spec.r) and model.n <= spec.n


@pytest.mark.parametrize("name", NAMES)
def test_every_registered_plant_simulates_under_its_design(name):
    # Every plant, SISO or not (cart_pendulum has r = 2): design() takes its
    # design model, simulate() its true dynamics.
    spec = adrc.PlantSpec.builtin(name)
    # LQ with Q = I, R = 1 on the design model; the observer 5x faster than
    # the fastest LQ pole (and at least 50 rad/s).
    model = adrc._plants.design_model(name)
    n = model.n
    _, _, lq = adrc.lqr(model.A, model.Bu, np.eye(n), 1.0)
    omega = 5 * max(10.0, np.abs(lq).max())
    d = adrc.design(name, np.eye(n), 1.0, observer=omega)
    x0 = np.zeros(spec.n)  # the true plant's state
    x0[0] = 0.01
    T = 20.0 / np.abs(lq).min()  # ~ 20 time constants of the slowest LQ pole
    r = adrc.simulate(name, d, T=T, h=min(1e-4, 0.05 / omega), x0=x0, record_every=100)
    assert r.y.shape[1] == spec.r and r.u.shape[1] == spec.m and r.x.shape[1] == spec.n
    assert np.all(np.isfinite(r.y)) and np.all(np.isfinite(r.iae))
    # The design stabilizes the true plant from a small initial error.
    assert np.abs(r.y[-1]).max() < 0.1 * abs(x0[0]), (name, r.y[-1])


# ------------------------------------------------------------------ equations

def test_equations_case_study_equals_builtin(builtin_iae):
    d = case_study_design()
    r = adrc.simulate(case_study_equations(), d, **RUN)
    rel = abs(r.iae[0] - builtin_iae) / builtin_iae
    print(f"equations vs builtin: IAE {r.iae[0]:.15e} vs {builtin_iae:.15e}, rel {rel:.1e}")
    # 1e-12 relative: the same operations in double precision, muparser's
    # bytecode against the compiled struct; a few ulps of difference per
    # evaluation (muparser may reorder or fuse operations) that the stable
    # loop does not amplify. Measured: 0 (bit-identical).
    assert rel <= 1e-12
    # dx as a dict keyed by state name is the same system.
    by_name = adrc.equations(["x1", "x2"], ["u"], {"x2": CASE_STUDY_TEXT, "x1": "x2"}, ["x1"],
                             disturbances=["d"], parameters={"b": 10.5})
    assert adrc.simulate(by_name, d, **RUN).iae[0] == r.iae[0]  # the same texts: bit-identical
    spec = case_study_equations()
    assert spec.name == "equations" and (spec.n, spec.m, spec.p, spec.r) == (2, 1, 1, 1)
    assert [c["name"] for c in spec.info["states"]] == ["x1", "x2"]
    assert spec.parameters == {"b": 10.5} and not spec.analytic_model
    # A parameter changed afterwards, against the builtin with the same gain.
    b11 = adrc.simulate(spec.with_parameters(b=11.0), d, **RUN).iae[0]
    ref = adrc.simulate(adrc.PlantSpec.builtin("case_study", b=11.0), d, **RUN).iae[0]
    assert abs(b11 - ref) <= 1e-12 * ref  # as above


def test_design_by_linearization_of_equations():
    # The Jacobians of eq. (15) by hand: d/dx (x + sin x) = 1 + cos x, so at
    # x = (a, 0): A = [[0, 1], [(1 + cos a)/40, 2/40]], B_u = [0; b], C = [1, 0].
    # 1e-8: design::linearize's Richardson central differences have O(h^4)
    # truncation and ~eps/h rounding (h ~ 6e-6), about 1e-10 here.
    spec = case_study_equations()
    for a in (0.0, 0.5):
        m = adrc._plants.design_model(spec, operating_point={"x": [a, 0.0]})
        np.testing.assert_allclose(m.A, [[0, 1], [(1 + math.cos(a)) / 40, 2 / 40]], rtol=0, atol=1e-8)
        np.testing.assert_allclose(m.Bu, [[0], [10.5]], rtol=0, atol=1e-8)
        np.testing.assert_array_equal(m.Bf, [[0], [1]])  # the input's channel (sim::input_channels)
        np.testing.assert_allclose(m.C, [[1, 0]], rtol=0, atol=1e-8)
    # The same point as a tuple (x, u, d); Bf given; the builtin linearized on request.
    m = adrc._plants.design_model(spec, operating_point=([0.5, 0.0], [0.0], [0.0]), Bf=np.eye(2))
    assert m.Bf.shape == (2, 2) and m.A[1, 0] == pytest.approx((1 + math.cos(0.5)) / 40, abs=1e-8)
    lin = adrc._plants.design_model("case_study", model="linearized")
    np.testing.assert_allclose(lin.A, [[0, 1], [2 / 40, 2 / 40]], rtol=0, atol=1e-8)
    np.testing.assert_allclose(lin.Bu, [[0], [10.5]], rtol=0, atol=1e-8)  # the true gain, not b0 = 10
    # design() takes the linearization: the LQ gain of the hand-written model.
    d = adrc.design(spec, Q_CS, R_CS, observer=400.0, operating_point={"x": [0.5, 0.0]})
    K, _, _ = adrc.lqr([[0, 1], [(1 + math.cos(0.5)) / 40, 2 / 40]], [0, 10.5], Q_CS, R_CS)
    np.testing.assert_allclose(d.K, K, rtol=1e-7)  # the 1e-8 model error through the CARE
    info = spec.linearize(x=np.array([0.5, 0.0]))
    np.testing.assert_allclose(info["f0"], [0, (0.5 + math.sin(0.5)) / 40], rtol=0, atol=1e-15)
    assert info["error_estimate"] < 1e-8


def test_design_model_options_are_checked():
    spec = case_study_equations()
    with pytest.raises(ValueError, match="no analytic design model"):
        adrc.design(spec, Q_CS, R_CS, observer=400.0, model="analytic")
    with pytest.raises(ValueError, match="operating_point needs model='linearized'"):
        adrc.design("case_study", Q_CS, R_CS, observer=400.0, operating_point={"x": [0.1, 0]})
    with pytest.raises(ValueError, match="operating_point x: expected 2 entries|must have 2 entries"):
        adrc.design(spec, Q_CS, R_CS, observer=400.0, operating_point={"x": [0.1, 0, 0]})
    with pytest.raises(ValueError, match="unknown key 'y'"):
        adrc.design(spec, Q_CS, R_CS, observer=400.0, operating_point={"y": [0.1]})
    with pytest.raises(TypeError, match="operating_point"):
        adrc.design(spec, Q_CS, R_CS, observer=400.0, operating_point=[0.1, 0.0])
    with pytest.raises(ValueError, match="model must be one of"):
        adrc.design(spec, Q_CS, R_CS, observer=400.0, model="exact")
    # A kink at the operating point (the DC motor's sign() friction at
    # omega = 0) is refused, as in a scenario's [plant.operating_point].
    with pytest.raises(adrc.DesignError, match="unreliable"):
        adrc.design("dc_motor", np.eye(2), 1.0, observer=400.0, model="linearized")
    adrc.design(adrc.PlantSpec.builtin("dc_motor", omega_c=0.1), np.eye(2), 1.0, observer=400.0,
                model="linearized")  # smoothed (tanh): accepted
    with pytest.raises(ValueError, match="PlantModel is a design model already"):
        adrc.design(adrc.case_study_model(), Q_CS, R_CS, observer=400.0, model="linearized")


@pytest.mark.parametrize("dx,y,where,what", [
    (["x2", "(x1 + x2 +* sin(x1)) / 40 + b * u"], ["x1"], "dx.x2", "syntax error"),
    (["x2", "x1 + x3 + b * u"], ["x1"], "dx.x2", 'unknown symbol "x3"'),
    (["x2", "x1 + foo(x2) + b * u"], ["x1"], "dx.x2", 'unknown function "foo"'),
    (["x2", "x1 + b * u"], ["x1 + u"], "outputs[0]", '"u"'),
    (["x2"], ["x1"], "derivatives", "one expression per state"),
])
def test_equation_errors_name_the_equation(dx, y, where, what):
    with pytest.raises(adrc.EquationError) as e:
        adrc.equations(["x1", "x2"], ["u"], dx, y, parameters={"b": 10.5})
    msg = str(e.value)
    assert msg.startswith("adrc.equations ") and where in msg and what in msg, msg
    assert isinstance(e.value, adrc.Error) and isinstance(e.value, ValueError)


def test_equation_arguments_are_checked():
    with pytest.raises(ValueError, match="no equation for state x2"):
        adrc.equations(["x1", "x2"], ["u"], {"x1": "x2"}, ["x1"])
    with pytest.raises(ValueError, match=r"dx\['x3'\] is not a state"):
        adrc.equations(["x1", "x2"], ["u"], {"x1": "x2", "x2": "u", "x3": "0"}, ["x1"])
    with pytest.raises(TypeError, match="dx.x2 must be a str"):
        adrc.equations(["x1", "x2"], ["u"], ["x2", 1.0], ["x1"])
    with pytest.raises(TypeError, match="parameters must be a dict"):
        adrc.equations(["x1"], ["u"], ["u"], ["x1"], parameters=[("b", 1.0)])
    with pytest.raises(adrc.EquationError, match='"t" is reserved'):
        adrc.equations(["t"], ["u"], ["u"], ["t"])
    # One name may be given as a str.
    p = adrc.equations("x", "u", "-x + u", "x")
    assert (p.n, p.m, p.r, p.p) == (1, 1, 1, 0)


def test_equation_non_finite_value_names_the_time():
    spec = adrc.equations(["x1", "x2"], ["u"], ["x2", "log(1 - t) + b * u"], ["x1"], parameters={"b": 10.0})
    d = case_study_design()
    with pytest.raises(adrc.EquationError) as e:
        adrc.simulate(spec, d, T=2.0, mode="continuous")
    msg = str(e.value)
    assert "dx.x2" in msg and "at t = 1" in msg, msg


# ------------------------------------------------------------------ callable plants

def test_callable_case_study_equals_builtin(builtin_iae):
    d = case_study_design()
    r = adrc.simulate(adrc.callable_plant(case_study_f, n=2, m=1, p=1), d, **RUN)
    rel = abs(r.iae[0] - builtin_iae) / builtin_iae
    print(f"callable vs builtin: IAE {r.iae[0]:.15e} vs {builtin_iae:.15e}, rel {rel:.1e}")
    # 1e-9 relative: Python floats are IEEE doubles and math.sin is the C
    # library's sin, which the builtin calls too, so the same operations in
    # the same order; the margin covers a compiler contracting b * u + ... into
    # an FMA in the C++ build (1 ulp per evaluation). Measured: 0 (bit-identical).
    assert rel <= 1e-9
    # An explicit output function, and a bare function with the sizes from
    # the design: the same numbers.
    with_h = adrc.callable_plant(case_study_f, 2, 1, 1, output=lambda x: (x[0],))
    assert adrc.simulate(with_h, d, **RUN).iae[0] == r.iae[0]
    assert adrc.simulate(case_study_f, d, **RUN).iae[0] == r.iae[0]
    spec = adrc.callable_plant(case_study_f, 2, 1, 1)
    assert spec.name == "callable" and (spec.n, spec.m, spec.p, spec.r) == (2, 1, 1, 1)
    assert "case_study_f" in spec.info["description"]


def test_callable_gets_arrays_and_may_return_arrays():
    seen = []

    def f(t, x, u, d):
        seen.append((type(t), x.dtype, x.shape, u.shape, d.shape))
        dx = np.array([u[0] - x[0]], dtype=np.float32)  # converted to float64
        x[0] = 1e9  # a copy: writing to it changes nothing in the simulation
        return dx

    spec = adrc.callable_plant(f, 1, 1)
    d = adrc.design(adrc.plant_model([[0.0]], [1.0], [1.0], [1.0]), 1.0, 1.0, observer=20.0)
    r = adrc.simulate(spec, d, T=0.01, h=1e-3, x0=[0.5], record_every=1)
    assert seen[0] == (float, np.float64, (1,), (1,), (0,))
    assert len(seen) == 4 * 10  # RK4: 4 calls per step
    assert np.all(np.abs(r.x) < 1)


def test_callable_arrays_kept_or_changed_by_f_are_not_reused(builtin_iae):
    # The arrays passed to f are reused from call to call only while nobody
    # else holds them: an array f keeps keeps its values, and one whose shape
    # or dtype f changed in place is replaced.
    kept = []
    calls = [0]

    def f(t, x, u, d):
        dx = case_study_f(t, x, u, d)
        calls[0] += 1
        if calls[0] % 1000 == 0:
            kept.append((x, x.copy(), u, u.copy()))
        elif calls[0] % 1000 == 1:
            x.shape = (2, 1)
        elif calls[0] % 1000 == 2:
            x.dtype = np.int64  # same item size: allowed in place
        elif calls[0] % 1000 == 3:
            x.resize(3, refcheck=False)
        return dx

    r = adrc.simulate(adrc.callable_plant(f, 2, 1, 1), case_study_design(), **RUN)
    assert len(kept) == 400
    for x, x_then, u, u_then in kept:
        np.testing.assert_array_equal(x, x_then)
        np.testing.assert_array_equal(u, u_then)
    # 1e-9 relative, as in test_callable_case_study_equals_builtin (measured: bit-identical).
    assert abs(r.iae[0] - builtin_iae) <= 1e-9 * builtin_iae


def test_callable_design_by_linearization():
    spec = adrc.callable_plant(case_study_f, 2, 1, 1)
    m = adrc._plants.design_model(spec, operating_point={"x": [0.5, 0.0]})
    # Eq. (15)'s Jacobians by hand, as for the equations (same tolerance).
    np.testing.assert_allclose(m.A, [[0, 1], [(1 + math.cos(0.5)) / 40, 2 / 40]], rtol=0, atol=1e-8)
    np.testing.assert_allclose(m.Bu, [[0], [10.5]], rtol=0, atol=1e-8)
    d = adrc.design(spec, Q_CS, R_CS, observer=400.0)
    assert d.K.shape == (1, 2)


def _raises_at(t0, exc):
    def f(t, x, u, d):
        if t >= t0:
            raise exc("boom")
        return case_study_f(t, x, u, d)
    return f


def test_callable_exception_names_the_time_and_chains_the_original():
    d = case_study_design()
    with pytest.raises(adrc.SimError) as e:
        adrc.simulate(adrc.callable_plant(_raises_at(0.25, RuntimeError), 2, 1, 1), d, T=1.0, h=1e-3,
                      mode="continuous")
    msg = str(e.value)
    assert msg.startswith("callable plant: f(t = 0.25,") and "raised RuntimeError: boom" in msg, msg
    assert "test_plants.py, line" in msg and "in f)" in msg, msg
    assert isinstance(e.value.__cause__, RuntimeError) and e.value.__cause__.__traceback__ is not None
    # Raised during design (linearization, at t = 0): the same error.
    with pytest.raises(adrc.SimError, match=r"f\(t = 0, .*ZeroDivisionError"):
        adrc.design(adrc.callable_plant(lambda t, x, u, d: [1 / 0, 0], 2, 1), Q_CS, R_CS, observer=400.0)
    # KeyboardInterrupt is not turned into an error: it stops the run as it is.
    with pytest.raises(KeyboardInterrupt):
        adrc.simulate(adrc.callable_plant(_raises_at(0.1, KeyboardInterrupt), 2, 1, 1), d, T=1.0, h=1e-3)


@pytest.mark.parametrize("ret,what", [
    (lambda x: [x[1]], r"returned a list of length 1, expected shape \(2,\)"),
    (lambda x: np.zeros((2, 1)), r"returned an array of shape \(2, 1\), expected \(2,\)"),
    (lambda x: None, r"returned NoneType, expected an array of shape \(2,\)"),
    (lambda x: [x[1], "a"], r"returned dx\[1\] of type str, expected a real number"),
    (lambda x: [x[1], math.nan], r"returned dx\[1\] = nan; expected finite values"),
    (lambda x: np.array([x[1], math.inf]), r"returned dx\[1\] = inf; expected finite values"),
])
def test_callable_bad_result_names_the_time(ret, what):
    def f(t, x, u, d):
        return ret(x) if t >= 0.5 else case_study_f(t, x, u, d)

    with pytest.raises(adrc.SimError, match=r"callable plant: f\(t = 0\.5, x = \[.*\]\) " + what):
        adrc.simulate(adrc.callable_plant(f, 2, 1, 1), case_study_design(), T=1.0, h=1e-3, mode="continuous")


def test_callable_output_errors():
    d = case_study_design()
    with pytest.raises(adrc.SimError, match=r"output\(x = \[0, 0\]\) returned a tuple of length 2, expected shape \(1,\)"):
        adrc.simulate(adrc.callable_plant(case_study_f, 2, 1, 1, output=lambda x: (x[0], x[1])), d, T=0.1)
    with pytest.raises(adrc.SimError, match=r"output\(x = .*\) raised IndexError"):
        adrc.simulate(adrc.callable_plant(case_study_f, 2, 1, 1, output=lambda x: [x[5]]), d, T=0.1)
    with pytest.raises(TypeError, match="f must be callable"):
        adrc.callable_plant(42, 2, 1)
    with pytest.raises(ValueError, match="r <= n"):
        adrc.callable_plant(case_study_f, 1, 1, r=2)
    with pytest.raises(ValueError, match="n must be >= 1"):
        adrc.callable_plant(case_study_f, 0, 1)
    with pytest.raises(adrc.SimError, match=r"m \(inputs\) = 5 exceeds the limit 4"):
        adrc.simulate(adrc.callable_plant(lambda t, x, u, d: -x, 5, 5), adrc.design(
            adrc.plant_model(-np.diag(np.arange(1.0, 6)), np.eye(5), np.ones(5), np.ones(5)), np.eye(5), np.eye(5),
            observer=-0.5 - np.arange(1.0, 7)), T=0.1)


def test_callable_is_released_and_thread_safe():
    d = case_study_design()

    def make(b):
        def f(t, x, u, d):
            return [x[1], (x[0] + x[1] + math.sin(x[0]) + math.sin(x[1])) / 40 + d[0] + b * u[0]]
        return f

    # The spec holds f alive; dropping the spec releases it (no leak).
    f = make(10.5)
    ref = weakref.ref(f)
    spec = adrc.callable_plant(f, 2, 1, 1)
    del f
    gc.collect()
    assert ref() is not None
    adrc.simulate(spec, d, T=0.05)
    del spec
    gc.collect()
    assert ref() is None
    # Two threads simulating callable plants at once (each call takes the
    # GIL from a thread that released it): the same numbers as one at a time.
    opts = dict(T=1.0, h=1e-4, mode="continuous", disturbance=adrc.Signal.sine(2.0, 1.0))
    serial = [adrc.simulate(adrc.callable_plant(make(b), 2, 1, 1), d, **opts).iae[0] for b in (10.0, 11.0)]
    out = [None, None]

    def run(i, b):
        out[i] = adrc.simulate(adrc.callable_plant(make(b), 2, 1, 1), d, **opts).iae[0]

    threads = [threading.Thread(target=run, args=(i, b)) for i, b in enumerate((10.0, 11.0))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert out == serial


# ------------------------------------------------------------------ simulate()'s defaults

def test_simulate_defaults_come_from_cpp():
    sig = inspect.signature(adrc.simulate)
    for k in ("T", "h", "integrator", "rtol", "atol", "mode", "record_every", "settle", "divergence_bound"):
        assert sig.parameters[k].default is None, k
    o = adrc.SimOptions()
    assert f"Default {o.T} and {o.h}" in adrc.simulate.__doc__
    d = case_study_design()
    r = adrc.simulate("case_study", d)
    assert r.steps == round(o.T / o.h)
    assert len(r.t) == 0 and o.record_every == 0  # C++'s default: no trace
    assert len(adrc.simulate("case_study", d, T=0.01, record_every=1).t) == 101


def test_mode_is_spelled_auto():
    d = case_study_design()
    auto = adrc.simulate("case_study", d, T=0.5, mode="auto")
    cont = adrc.simulate("case_study", d, T=0.5, mode="continuous")
    assert auto.iae[0] == cont.iae[0] and not auto.sampled  # a continuous design: auto = continuous
    with pytest.warns(DeprecationWarning, match="'auto'"):
        old = adrc.simulate("case_study", d, T=0.5, mode="automatic")
    assert old.iae[0] == auto.iae[0]
    with pytest.raises(ValueError, match="'auto', 'continuous', 'sampled'"):
        adrc.simulate("case_study", d, T=0.5, mode="fast")


def test_scenario_form_takes_option_overrides(scenarios):
    path = scenarios / "paper_case_study.toml"
    r = adrc.simulate(path, gamma="diag(1,10)", case="sin", T=1.0)
    assert r.t[-1] == 1.0 and len(r.t) == 1001  # the file's record_every = 10 at h = 1e-4
    r0 = adrc.simulate(path, gamma="diag(1,10)", case="sin", T=1.0, record_every=0)
    assert len(r0.t) == 0 and r0.iae[0] == r.iae[0]
    with pytest.raises(TypeError, match="case="):
        adrc.simulate(path, gamma="diag(1,10)", disturbance=adrc.Signal.constant(1.0))
    with pytest.raises(TypeError, match="not a scenario"):
        adrc.simulate("case_study", case_study_design(), gamma="diag(1,10)")


@pytest.mark.parametrize("name", ["equations", "callable_plant"])
def test_numpydoc_docstrings(name):
    doc = inspect.getdoc(getattr(adrc, name))
    assert "Parameters\n----------" in doc and "Returns\n-------" in doc and "Raises\n------" in doc
