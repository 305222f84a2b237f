// The closed loops of the DC motor and the cart-pendulum builtins under
// their LQ + ESO designs (plant_registry_test_util.hpp): bounded, settled,
// and Gamma acting, in continuous and sampled mode.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "adrc/design/design.hpp"
#include "adrc/sim/plant_registry.hpp"
#include "adrc/sim/simulate.hpp"
#include "plant_registry_test_util.hpp"

namespace {

using namespace adrc;
using sim_test::builtin_with;
using sim_test::cart_design;
using sim_test::motor_design;

// ---------------------------------------------------------------- closed loops

// Bounded and settled: the run returns (no SimError: every state stayed
// below divergence_bound), every output's error settles into the band of
// 2 % of its peak before `settle_by`, and the last sample is inside it.
void expect_settles(const sim::Result& r, double settle_by, const std::vector<double>& peak_bound,
                    const std::string& what) {
  const sim::Metrics& m = r.metrics;
  ASSERT_EQ(m["iae"].size(), peak_bound.size()) << what;
  for (std::size_t j = 0; j < peak_bound.size(); ++j) {
    SCOPED_TRACE(what + ", output " + std::to_string(j));
    EXPECT_TRUE(std::isfinite(m["iae"][j]));
    EXPECT_GT(m["iae"][j], 0.0);
    EXPECT_GT(m["peak_abs_e"][j], 0.0);
    EXPECT_LT(m["peak_abs_e"][j], peak_bound[j]);
    EXPECT_EQ(m["settled"][j], 1.0);
    EXPECT_LT(m["settling_time"][j], settle_by);
    EXPECT_NEAR(m["settle_band"][j], 0.02 * m["peak_abs_e"][j], 1e-12 * m["peak_abs_e"][j]);
    ASSERT_GE(r.trace.size(), 2u);
    EXPECT_LE(std::abs(r.trace.y_at(r.trace.size() - 1, j)), m["settle_band"][j]);
  }
}

TEST(PlantClosedLoop, DcMotorRejectsALoadTorqueStep) {
  // Holding theta = 0 against a load torque step of 1e-2 N m at t = 0.2 s
  // (200 rad/s^2 on the shaft, 5x the Coulomb torque T_c = 2e-3 N m, which
  // is part of the total disturbance). The ESO (200 rad/s) estimates it
  // within a few 1/200 s; the peak of theta is about the linear estimate
  // d_acc / (omega_o omega_n) = 200 / (200 * 40) = 0.025 rad (observed
  // 0.024-0.027), bounded here by twice that, 0.05 rad.
  //  - Smooth friction (omega_c = 0.05 rad/s): the loop settles into 2 % of
  //    the peak by t = 1.5 s (observed 1.00-1.05 s) and is inside it at T.
  //  - The default ideal sign(omega): the loop converges until omega reaches
  //    0, where the friction jumps by 2 T_c whenever omega changes sign; the
  //    fixed-step RK4 then chatters on omega = 0 and theta hunts slowly
  //    (observed up to 3.4 % of the peak, decaying by t ~ 18 s). Bounded:
  //    |theta| <= 10 % of the peak over [1 s, T], no divergence.
  // Both in continuous and sampled (Ts = 1 ms) mode, Gamma_22 = 0 and 20.
  const design::Design d0 = motor_design(0, false);
  const double beta = 500 * 500 / 1.0, p12 = std::sqrt(10.0) / 500,
               p22 = (-25.2 + std::sqrt(25.2 * 25.2 + beta * (2 * p12 + 0.01))) / beta;
  EXPECT_NEAR(d0.lq.K(0, 0), 500 * p12, 1e-9 * 500 * p12);  // the closed form of motor_design's comment
  EXPECT_NEAR(d0.lq.K(0, 1), 500 * p22, 1e-9 * 500 * p22);

  sim::SimOptions o;
  o.T = 3;
  o.h = 1e-4;
  o.disturbance = {sim::Signal::step(0.2, 1e-2)};
  o.record_every = 10;  // 1 ms
  for (const double omega_c : {0.05, 0.0}) {
    const sim::PlantSpec plant = builtin_with("dc_motor", {{"omega_c", omega_c}});
    for (const bool sampled : {false, true}) {
      o.mode = sampled ? sim::ControllerMode::sampled : sim::ControllerMode::continuous;
      std::vector<double> iae;
      for (const double g22 : {0.0, 20.0}) {
        const std::string what = std::string(sampled ? "sampled" : "continuous") + ", omega_c = " +
                                 std::to_string(omega_c) + ", Gamma22 = " + std::to_string(g22);
        const design::Design d = motor_design(g22, sampled);
        sim::Result r;
        ASSERT_NO_THROW(r = sim::simulate(plant, d, o)) << what;
        EXPECT_EQ(r.sampled, sampled) << what;
        if (omega_c > 0) {
          expect_settles(r, 1.5, {0.05}, what);
        } else {
          const double peak = r.metrics["peak_abs_e"][0];
          EXPECT_LT(peak, 0.05) << what;
          double late = 0;
          for (std::size_t k = 0; k < r.trace.size(); ++k)
            if (r.trace.t[k] >= 1.0) late = std::max(late, std::abs(r.trace.y_at(k, 0)));
          EXPECT_LE(late, 0.1 * peak) << what;
        }
        iae.push_back(r.metrics["iae"][0]);
        RecordProperty(std::string("iae_") + (sampled ? "sampled" : "continuous") + "_omega_c_" +
                           (omega_c > 0 ? "0.05" : "0") + "_g22_" + std::to_string(static_cast<int>(g22)),
                       std::to_string(r.metrics["iae"][0]));
      }
      EXPECT_NE(iae[0], iae[1]) << "Gamma must act";  // the direction depends on the plant
    }
  }
}

TEST(PlantClosedLoop, CartPendulumRejectsAForcePulse) {
  // Balancing upright at the cart's origin against a 0.5 N push on the cart
  // for 0.5 <= t < 0.7 s (matched: it enters where F does, so the ESO's two
  // channels see B_u d and Pi cancels it). Bounded: |p| < 0.05 m and |phi| <
  // 0.05 rad (peaks observed 4-5e-3 m and 6e-3 rad; 0.05 rad keeps sin(phi)
  // within 0.04 % of phi, the design model's regime). Settled into 2 % of
  // each peak by t = 8 s: the slowest closed-loop pole of the linear design
  // is at Re = -1.23 1/s (Gamma = 0) or -0.99 1/s (Gamma = 5 I), so
  // ln(50) / 0.99 ~ 4 s after the pulse plus its transient (observed
  // 4.1 s and 5.5 s for p, 2.5-2.9 s for phi); inside the band at T = 10 s.
  const design::Design d0 = cart_design(0, false);
  EXPECT_EQ(d0.aug.A.rows(), 6);  // n + q = 4 + 2
  EXPECT_EQ(d0.L.cols(), 2);
  EXPECT_LT(d0.continuous.slowest_rate, -1.0);
  sim::SimOptions o;
  o.T = 10;
  o.h = 1e-4;
  o.disturbance = {sim::Signal::pulse(0.5, 0.7, 0.5)};
  o.record_every = 1000;
  const sim::PlantSpec plant = sim::builtin_plant("cart_pendulum");
  for (const bool sampled : {false, true}) {
    o.mode = sampled ? sim::ControllerMode::sampled : sim::ControllerMode::continuous;
    std::vector<double> iae;
    for (const double gamma : {0.0, 5.0}) {
      const std::string what = std::string(sampled ? "sampled" : "continuous") + ", Gamma = " +
                               std::to_string(gamma) + " I";
      const design::Design d = cart_design(gamma, sampled);
      sim::Result r;
      ASSERT_NO_THROW(r = sim::simulate(plant, d, o)) << what;
      expect_settles(r, 8.0, {0.05, 0.05}, what);
      iae.push_back(r.metrics["iae"][1]);
      RecordProperty(std::string("iae_phi_") + (sampled ? "sampled" : "continuous") + "_gamma_" +
                         std::to_string(static_cast<int>(gamma)),
                     std::to_string(r.metrics["iae"][1]));
    }
    EXPECT_NE(iae[0], iae[1]) << "Gamma must act";
  }
}

}  // namespace
