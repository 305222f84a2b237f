"""The C++ option structs bound as classes (src/python/bind_options.cpp) and
the keyword tables that fill them (python/adrc/_keywords.py): every keyword
names a field that exists, each function's keywords are its table's, an
enum field refuses an unknown name, and a filled object runs as the keywords
do."""

import inspect

import numpy as np
import pytest

import adrc
from adrc import _adrc, _keywords

TABLES = [
    (_keywords.SIMULATE, _adrc.SimOptions),
    (_keywords.STUDY, _adrc.StudyOptions),
    (_keywords.ROBUST, _adrc.RobustOverrides),
    (_keywords.WORST_CASE, _adrc.WorstCaseOptions),
    (_keywords.TUNE, _adrc.TuneOptions),
    (_keywords.PARETO, _adrc.ParetoOptions),
]


@pytest.mark.parametrize("table, cls", TABLES, ids=lambda x: getattr(x, "__name__", ""))
def test_every_keyword_names_a_field(table, cls):
    o = cls()
    names = [k.name for k in table]
    assert len(set(names)) == len(names)
    for k in table:
        getattr(o, k.field)  # exists, readable
    # defaults() reads the C++ defaults
    assert set(_keywords.defaults(o, table)) == set(names)


def test_simulate_signature_is_its_table():
    params = inspect.signature(adrc.simulate).parameters
    assert list(params)[2:-2] == [k.name for k in _keywords.SIMULATE]
    assert all(params[k.name].default is None and params[k.name].kind == inspect.Parameter.KEYWORD_ONLY
               for k in _keywords.SIMULATE)
    d = adrc.design("case_study", np.diag([20, 1]), 100, observer=400)
    with pytest.raises(TypeError, match=r"simulate\(\) got an unexpected keyword argument 'Tend'"):
        adrc.simulate("case_study", d, Tend=1.0)
    with pytest.raises(TypeError):
        adrc.simulate("case_study", d, 1.0)  # the options are keyword-only


def test_defaults_in_simulate_docstring():
    o = adrc.SimOptions()
    doc = adrc.simulate.__doc__
    assert f"Default {o.T} and {o.h}." in doc and f"Default '{o.integrator}'." in doc
    assert "{" not in doc.split("Parameters")[1].split("integrator :")[0]


def test_fill_sets_fields_and_skips_none():
    o = _keywords.fill(adrc.SimOptions(), _keywords.SIMULATE,
                       {"T": 2, "settle": 0.05, "x0": [1, 2], "record_every": 3, "h": None})
    assert (o.T, o.settle_relative, o.x0, o.record_every, o.h) == (2.0, 0.05, [1.0, 2.0], 3, adrc.SimOptions().h)
    with pytest.raises(ValueError, match="record_every must be >= 0"):
        _keywords.fill(adrc.SimOptions(), _keywords.SIMULATE, {"record_every": -1})
    assert _keywords.plain(_keywords.STUDY, {"case": "a", "analysis": 0, "cache": None}) == \
        {"case": "a", "analysis": False}


@pytest.mark.parametrize("cls, field, good, bad", [
    (_adrc.SimOptions, "integrator", "dopri5", "euler"),
    (_adrc.SimOptions, "mode", "sampled", "automatic"),
    (_adrc.DesignSpec, "acts_on", "measured", "state"),
    (_adrc.DesignSpec, "discretization", "matched", "tustin"),
    (_adrc.DesignSpec, "form", "current", "delayed"),
])
def test_enum_fields_are_names(cls, field, good, bad):
    o = cls()
    setattr(o, field, good)
    assert getattr(o, field) == good
    with pytest.raises(ValueError, match=f"{field} must be one of"):
        setattr(o, field, bad)


def test_design_spec_runs_as_design():
    Q, R, G = np.diag([20.0, 1.0]), np.array([[100.0]]), np.diag([1.0, 10.0])
    s = _adrc.DesignSpec()
    s.plant = adrc.case_study_model()
    s.Q, s.R, s.Gamma = Q, R, G
    s.observer_bandwidth = 400.0
    s.u_min, s.u_max = [-10.0], [10.0]
    s.Ts = 1e-3
    s.form = "current"
    assert (s.observer_poles, s.observer_gain, s.acts_on) == (None, None, "estimate")
    a = _adrc.design(s)
    b = adrc.design("case_study", Q, R, observer=400, Gamma=G, Ts=1e-3, u_min=[-10], u_max=[10], form="current")
    np.testing.assert_array_equal(a.F, b.F)
    np.testing.assert_array_equal(a.L, b.L)
    assert a.eso["form"] == "current"


def test_study_option_objects():
    o = _keywords.study_options({"case": "x", "simulation": False}, jobs=2, first=3, last=None)
    assert (o.case_name, o.simulation, o.analysis, o.jobs, o.first, o.cache) == ("x", False, True, 2, 3, "")
    assert o.last == _adrc.StudyOptions().last  # None: to the end
    r = _adrc.RobustOverrides()
    assert r.seed is None
    r.seed = 7
    assert r.seed == 7
    r.seed = None
    assert r.seed is None
    p = _adrc.ParetoOptions()
    p.minimize = "iae,max:disk_margin"
    p.subject_to = "Ms <= 2"
    assert (p.minimize, p.where, p.subject_to) == ("iae,max:disk_margin", None, "Ms <= 2")
    with pytest.raises(adrc.TableError):
        p.minimize = "iae"  # one objective
    v = _adrc.TuneVariable.parse("lq.R[0][0]=1..100:log")
    assert (v.key, v.lo, v.hi, v.log) == ("lq.R[0][0]", 1.0, 100.0, True)
    t = _adrc.TuneOptions()
    t.variables = [v]
    assert t.variables[0].key == "lq.R[0][0]"
