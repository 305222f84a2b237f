// The sampled controller (zero-order hold, optional one-sample delay) against
// a discrete recurrence written out by hand for the first-order plant, and
// the float controller against the double one.
#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <vector>

#include <Eigen/Eigenvalues>

#include "adrc/design/loop_analysis.hpp"
#include "first_order_recurrence.hpp"
#include "test_support.hpp"

namespace {

using namespace adrc;
using sim_test::FirstOrder;

using namespace sim_test::sampled;

template <typename CtlScalar>
sim::Result run(const FirstOrder& p, bool delay, double input_delay = 0, std::size_t record_every = 0) {
  const design::Design d = design::design(p.spec(kUlim, kTs));
  sim::SimOptions o = options(delay, input_delay);
  if (record_every) o.record_every = record_every;
  return sim::Simulator<Plant, 1, 1, CtlScalar>(plant(p), d, o).run();
}

TEST(SimSampled, ZohAndOneSampleDelayMatchTheRecurrence) {
  const FirstOrder p;
  for (const bool delay : {false, true}) {
    const sim::Result r = run<double>(p, delay);
    const Recurrence ref = recurrence(p, delay);
    ASSERT_TRUE(r.sampled);
    ASSERT_EQ(r.trace.size(), static_cast<std::size_t>(kSamples + 1));
    EXPECT_GT(ref.saturated, 0) << "the scenario should reach the limit";
    // RK4 on x' = a x + const with h = 1e-3, |a| = 1: local truncation
    // h^5 / 120 ~ 1e-17; the rest is rounding in a differently ordered
    // arithmetic: 1e-12 on O(1) states.
    for (int k = 0; k <= kSamples; ++k) {
      EXPECT_NEAR(r.trace.t[k], k * kTs, 1e-12);
      EXPECT_NEAR(r.trace.x_at(k, 0), ref.x[k], 1e-12) << "delay " << delay << " k " << k;
      if (k < kSamples) {  // no sample at T: the last row keeps the previous estimate
        EXPECT_NEAR(r.trace.ehat_at(k, 0), ref.e1[k], 1e-12) << "delay " << delay << " k " << k;
        EXPECT_NEAR(r.trace.ehat_at(k, 1), ref.e2[k], 1e-12) << "delay " << delay << " k " << k;
        EXPECT_NEAR(r.trace.u_at(k, 0), ref.u_applied[k], 1e-12) << "delay " << delay << " k " << k;
      }
    }
  }
  // The delay changes the response (the comparison above can tell them apart).
  EXPECT_GT(std::abs(recurrence(p, true).x[20] - recurrence(p, false).x[20]), 1e-3);
}

TEST(SimSampled, InputDelayMatchesTheRecurrence) {
  // tau: 1.3 Ts (a multiple of h), 1.25 Ts (between grid points: breakpoints),
  // 2 Ts, and 0.5 Ts on top of one_sample_delay. Every grid point is recorded
  // (breakpoints add rows); the rows at t_k are compared.
  const FirstOrder p;
  for (const auto& [delay, tau] : {std::pair{false, 0.013}, {false, 0.0125}, {false, 0.02}, {true, 0.005}}) {
    const sim::Result r = run<double>(p, delay, tau, 1);
    const Recurrence ref = recurrence(p, delay, tau);
    int k = 0;
    for (std::size_t i = 0; i < r.trace.size() && k <= kSamples; ++i) {
      if (std::abs(r.trace.t[i] - k * kTs) > 1e-9 * kTs) continue;
      // as above: RK4's truncation ~1e-17 per step, the rest rounding
      EXPECT_NEAR(r.trace.x_at(i, 0), ref.x[k], 1e-12) << "tau " << tau << " k " << k;
      if (k < kSamples) {
        EXPECT_NEAR(r.trace.u_at(i, 0), ref.u_applied[k], 1e-12) << "tau " << tau << " k " << k;
      }
      ++k;
    }
    EXPECT_EQ(k, kSamples + 1) << "tau " << tau << ": every sample time is a grid point";
  }
  // input_delay = Ts is one_sample_delay; the fractional delay differs from both neighbours
  const sim::Result a = run<double>(p, false, kTs), b = run<double>(p, true);
  EXPECT_EQ(a.metrics["iae"][0], b.metrics["iae"][0]);
  const double x13 = recurrence(p, false, 0.013).x[30];
  EXPECT_GT(std::abs(x13 - recurrence(p, false, 0.01).x[30]), 1e-4);
  EXPECT_GT(std::abs(x13 - recurrence(p, false, 0.02).x[30]), 1e-4);
}

TEST(SimSampled, TheLoopAnalysisOfADelayHasTheRecurrencesPoles) {
  // The unsaturated recurrence above as a linear map of [x, e1, e2, u_{k-1},
  // .., u_{k-D}], D = j + [f > 0], written out by hand; its eigenvalues are
  // the sampled loop's poles with the same input delay (loop_analysis.cpp's
  // modified z-transform, a different construction).
  const FirstOrder p;
  const design::Design d = design::design(p.spec(0, kTs));
  for (const double tau : {0.0, 0.004, 0.01, 0.013, 0.0251}) {
    const int j = static_cast<int>(std::floor(tau / kTs + 1e-9));
    const double f = tau / kTs - j > 1e-9 ? tau / kTs - j : 0.0;
    const int D = j + (f > 0 ? 1 : 0);
    const double E = std::exp(p.a * kTs), E0 = std::exp(p.a * (1 - f) * kTs);
    const double G0 = (E0 - 1) / p.a, G1 = E0 * (std::exp(p.a * f * kTs) - 1) / p.a;
    const int N = 3 + D;
    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(N, N);
    const Eigen::RowVector3d u(0, -p.F1(), -p.F2());  // u_k as a row of [x, e1, e2]
    // e1+ = e1 + Ts (a e1 + e2 + b u) + Ts L1 (x - e1); e2+ = e2 + Ts L2 (x - e1)
    M.block(1, 0, 1, 3) = Eigen::RowVector3d(kTs * p.L1(), 1 + kTs * p.a - kTs * p.L1(), kTs) + kTs * p.b * u;
    M.block(2, 0, 1, 3) = Eigen::RowVector3d(kTs * p.L2(), -kTs * p.L2(), 1);
    M(0, 0) = E;
    const auto add_input = [&](int i, double g) {  // x+ += b g u_{k-i}
      if (i == 0)
        M.block(0, 0, 1, 3) += p.b * g * u;
      else
        M(0, 2 + i) += p.b * g;
    };
    add_input(j, G0);
    if (f > 0) add_input(j + 1, G1);
    if (D > 0) M.block(3, 0, 1, 3) = u;  // the register u_{k-1}+ = u_k
    for (int i = 1; i < D; ++i) M(3 + i, 2 + i) = 1;
    design::LoopOptions o;
    o.sampled = true;
    o.input_delay = tau;
    const design::LoopAnalysis a = design::analyze_loop(p.model(), d, o);
    const Eigen::VectorXcd want = M.eigenvalues(), got = a.poles;
    ASSERT_EQ(got.size(), want.size()) << "tau " << tau;
    // eigenvalues of two 3..6-state maps built differently, all simple here:
    // each has a partner within 1e-9 (|pole| <= 1), matched one to one
    std::vector<bool> used(static_cast<std::size_t>(got.size()), false);
    for (Eigen::Index i = 0; i < want.size(); ++i) {
      Eigen::Index best = -1;
      for (Eigen::Index k = 0; k < got.size(); ++k)
        if (!used[k] && (best < 0 || std::abs(got[k] - want[i]) < std::abs(got[best] - want[i]))) best = k;
      used[best] = true;
      EXPECT_LT(std::abs(got[best] - want[i]), 1e-9) << "tau " << tau << " pole " << want[i];
    }
  }
}

TEST(SimSampled, InputDelayIsCheckedAndNeedsTheSampledLoop) {
  const FirstOrder p;
  const design::Design d = design::design(p.spec(kUlim, kTs));
  const Plant lti = plant(p);
  for (const double bad : {-1e-3, std::nan(""), HUGE_VAL}) {
    const sim::SimOptions o = options(false, bad);
    EXPECT_THROW((sim::Simulator<Plant, 1, 1, double>(lti, d, o)), sim::SimError) << bad;
  }
  sim::SimOptions o = options(false, 0.01);
  o.mode = sim::ControllerMode::continuous;
  try {
    sim::Simulator<Plant, 1, 1, double> s(lti, d, o);
    ADD_FAILURE() << "a continuous controller with a delay was accepted";
  } catch (const sim::SimError& e) {
    EXPECT_NE(std::string(e.what()).find("input_delay = 0.01 s needs the sampled controller"), std::string::npos)
        << e.what();
  }
  o = options(false, 1e300);  // longer than the run: the plant never sees u, and nothing huge is allocated
  o.mode = sim::ControllerMode::sampled;
  const sim::Result r = sim::Simulator<Plant, 1, 1, double>(lti, d, o).run();
  EXPECT_EQ(r.metrics["max_abs_u"][0], 0.0);
}

TEST(SimSampled, FloatControllerStaysCloseToDouble) {
  const FirstOrder p;
  const sim::Result rd = run<double>(p, false), rf = run<float>(p, false);
  ASSERT_EQ(rd.trace.size(), rf.trace.size());
  double max_x = 0, max_dx = 0;
  for (std::size_t k = 0; k < rd.trace.size(); ++k) {
    max_x = std::max(max_x, std::abs(rd.trace.x_at(k, 0)));
    max_dx = std::max(max_dx, std::abs(rd.trace.x_at(k, 0) - rf.trace.x_at(k, 0)));
  }
  // The float controller rounds e and u at every sample (relative FLT_EPSILON
  // = 1.2e-7, on estimates up to |e2| ~ 1.5 and gains up to L2 Ts = 4); the
  // loop is contractive (eigenvalues 0.8, 0.8 and 1 - 4.1 Ts), so the errors
  // sum to a few hundred epsilons at most: 1e3 FLT_EPSILON relative to max |x|.
  EXPECT_LT(max_dx, 1e3 * FLT_EPSILON * max_x);
  EXPECT_GT(max_dx, 0.0);  // the float path really ran in float
  EXPECT_NEAR(rd.metrics["iae"][0], rf.metrics["iae"][0], 1e3 * FLT_EPSILON * rd.metrics["iae"][0]);
}

}  // namespace
