"""Checks shared by the MIMO example tests (test_mimo_example.py,
test_mimo_large.py): a scenario's linearized design model against its closed
form, and its runs' IAE against an independent reference simulation."""

import numpy as np

import adrc


def check_design_model(scenario, design_model):
    """The scenario's (linearized) plant against design_model() = (A, Bu, Bf, C)."""
    s = adrc.load_scenario(scenario)
    A, Bu, Bf, C = design_model()
    # Central differences with a Richardson step: exact to ~1e-9 on entries of size <= 10.
    np.testing.assert_allclose(s.plant.A, A, rtol=0, atol=1e-8)
    np.testing.assert_allclose(s.plant.Bu, Bu, rtol=0, atol=1e-8)
    np.testing.assert_array_equal(s.plant.Bf, Bf)
    np.testing.assert_array_equal(s.plant.C, C)


def check_iae(scenario, reference_iae, ny, nu, cases=2, rtol=1e-6):
    """Every Gamma case of the scenario: IAE per output within rtol of reference_iae(F, L)."""
    s = adrc.load_scenario(scenario)
    results = [adrc.simulate(s, gamma=name) for name, _ in s.cases]
    assert len(results) == cases
    for r in results:
        assert r.iae.shape == (ny,) and r.int_u2.shape == (nu,)
        ref = reference_iae(np.asarray(r.design.F), np.asarray(r.design.L))
        np.testing.assert_allclose(r.iae, ref, rtol=rtol)
