// The IWP plant (adrc/sim/plants/iwp.hpp) under the paper's sampled ADRC
// (scenarios/paper_iwp.toml: Q = I, R = 30, L = [60, 1100, 6000], Gamma on the
// measured state, Ts = 1 ms, forward-Euler ESO), in the project's simulator.
// Disturbance: a torque pulse on the body, tau_d = J * 1 rad/s^2 for
// 0.1 <= t < 0.5 s (the design model's w = 1; the paper does not give its pulse).
#include <gtest/gtest.h>

#include <cmath>

#include "adrc/design/design.hpp"
#include "adrc/design/paper_plants.hpp"
#include "adrc/sim/plants/iwp.hpp"
#include "adrc/sim/simulate.hpp"

namespace {

using namespace adrc;

design::Design iwp_design(double g1, double g2) {
  design::DesignSpec s;
  s.plant = design::iwp_model();
  s.Q = design::Matrix::Identity(2, 2);
  s.R = design::Matrix::Constant(1, 1, 30);
  s.observer.gain = (design::Matrix(3, 1) << 60, 1100, 6000).finished();
  s.Gamma = (design::Matrix(2, 2) << g1, 0, g1, g2).finished();  // conventional: all 0
  s.gamma_acts_on = design::ActsOn::measured;
  s.Ts = 1e-3;
  return design::design(s);
}

struct Case {
  double g1, g2;
};
constexpr Case kCases[] = {{0, 0}, {1, 20}, {1, 50}};

sim::SimOptions pulse_options(double J) {
  sim::SimOptions o;
  o.T = 5;
  o.h = 1e-4;
  o.disturbance = {sim::Signal::pulse(0.1, 0.5, J * 1.0)};
  o.record_every = 50000;  // t = 0 and T
  return o;
}

TEST(IwpClosedLoop, IdealActuatorIsTheDesignModel) {
  // Independent value: the same design on the linear model iwp_model() (eq. 20)
  // with B_d = [0; 1/J]. The only difference is sin(theta) vs theta; the tilt
  // peaks at 0.012 rad, so the IAE differs by ~theta^2/6 = 2e-5 relative
  // (1e-5 observed). Tolerance 1e-4 relative.
  sim::IwpPlant P;
  P.p.actuator = sim::IwpActuator::ideal;
  const double J = P.p.J();
  const design::Matrix Bd = (design::Matrix(2, 1) << 0, 1 / J).finished();
  for (const Case& c : kCases) {
    const auto d = iwp_design(c.g1, c.g2);
    const auto o = pulse_options(J);
    const auto r = sim::simulate_plant<2, 1>(P, d, o);
    const auto rl = sim::simulate_lti(design::iwp_model(), d, o, Bd);
    EXPECT_NEAR(r.metrics["iae"][0] / rl.metrics["iae"][0], 1.0, 1e-4) << c.g2;
    EXPECT_NEAR(r.metrics["peak_abs_e"][0] / rl.metrics["peak_abs_e"][0], 1.0, 1e-4) << c.g2;
  }
}

TEST(IwpClosedLoop, Pi2ActuatorIsStabilizedAndGammaHelps) {
  // With the PI^2 speed loop (30 rad/s) between u and the wheel, all three
  // designs still stabilize the pendulum: the continuous-time linearization
  // (numpy, once) has its slowest oscillatory pair at -0.79 +- 10.7j for the
  // conventional ADRC, -5.0 +- 13.1j for [1, 20], -10.3 +- 13.5j for [1, 50]
  // (plus 0 and -0.016 rad/s in the unregulated wheel speed). After 5 s the
  // tilt is back below 1e-4 rad (peak ~1e-2); the IAE falls as Gamma grows
  // (Table 3's ordering), and each is at least the ideal actuator's.
  sim::IwpPlant P;  // defaults: PI^2, calibrated k_t
  sim::IwpPlant Pi = P;
  Pi.p.actuator = sim::IwpActuator::ideal;
  const auto o = pulse_options(P.p.J());
  double last_iae = INFINITY;
  for (const Case& c : kCases) {
    const auto d = iwp_design(c.g1, c.g2);
    const auto r = sim::simulate_plant<2, 1>(P, d, o);
    const auto ri = sim::simulate_plant<2, 1>(Pi, d, o);
    ASSERT_GE(r.trace.size(), 2u);
    EXPECT_LT(std::abs(r.trace.y_at(r.trace.size() - 1, 0)), 1e-4) << c.g2;
    EXPECT_LT(r.metrics["peak_abs_e"][0], 0.05) << c.g2;
    EXPECT_LT(r.metrics["iae"][0], last_iae) << c.g2;
    EXPECT_GE(r.metrics["iae"][0], ri.metrics["iae"][0]) << c.g2;
    last_iae = r.metrics["iae"][0];
  }
}

}  // namespace
