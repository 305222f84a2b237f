// The Monte Carlo of the case study (bench/robust_setup.hpp) runs dopri5 at
// rtol 1e-6, atol 1e-8 on a 10 ms metric grid, not the sweep's 1e-8: this is
// the check that it may. Over the study's box (the true b of eq. 15 at 8,
// 10.5 and 13) and its 4 Gamma cases under d = 2 sin t, every metric of the
// run is compared with a converged run of the same loop (rtol 1e-13, atol
// 1e-15, where halving both moves no metric by more than 1e-11 relative).
//
// Tolerance 1e-6 relative, for each metric: measured worst 3.0e-7 (ITAE),
// 2.2e-7 (max |u|, at the start-up transient), 2.1e-7 (IAE). The integrals'
// error is set by the kinks of |e| and |u| at their zero crossings, which
// the error control does not see: at rtol 1e-8 the IAE is still 3e-8 off.
// The Monte Carlo's own sampling error is 1e-2 relative and more.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "adrc/sim/simulate.hpp"
#include "test_support.hpp"

namespace {

using namespace adrc;

sim::Metrics run(double g22, double b, double rtol, double atol) {
  const design::Design des = sim_test::case_study_design(g22, g22 == 0);
  sim::SimOptions o;
  o.T = 10;
  o.h = 1e-2;
  o.mode = sim::ControllerMode::continuous;
  o.integrator = sim::Integrator::dopri5;
  o.rtol = rtol;
  o.atol = atol;
  o.disturbance = {sim::Signal::sine(2, 1)};
  sim::PlantSpec plant = sim::builtin_plant("case_study");
  plant.values.set("b", b);
  return sim::simulate(plant, des, o).metrics;
}

TEST(Dopri5Tolerance, MonteCarloTolerancesKeepEveryMetricWithin1e6) {
  const char* names[] = {"iae",       "ise",    "itae",      "peak_abs_e",        "int_abs_u",
                         "int_u2",    "max_abs_u", "steady_state_error"};
  for (double g22 : {0.0, 1.0, 10.0, 100.0})
    for (double b : {8.0, 10.5, 13.0}) {
      const sim::Metrics ref = run(g22, b, 1e-13, 1e-15), mc = run(g22, b, 1e-6, 1e-8);
      for (const char* name : names) {
        const double r = ref[name][0], v = mc[name][0];
        ASSERT_TRUE(std::isfinite(r) && r != 0) << name;
        EXPECT_NEAR(v, r, 1e-6 * std::abs(r)) << name << ", Gamma_22 = " << g22 << ", b = " << b;
      }
    }
}

}  // namespace
