// The sampled controller (zero-order hold, optional one-sample delay) against
// a discrete recurrence written out by hand for the first-order plant, and
// the float controller against the double one.
#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <vector>

#include "adrc/sim/plants/lti.hpp"
#include "adrc/sim/simulator.hpp"
#include "test_support.hpp"

namespace {

using namespace adrc;
using sim_test::FirstOrder;

constexpr double kTs = 0.01, kH = 1e-3, kT = 1.0, kX0 = 0.5, kD = 1.0, kUlim = 0.6;
constexpr int kSamples = 100, kStepSample = 5;  // d = kD from t = 5 Ts = 0.05

using Plant = sim::plants::Lti<1, 1, 1, 1>;

sim::SimOptions options(bool delay) {
  sim::SimOptions o;
  o.T = kT;
  o.h = kH;
  o.x0 = {kX0};
  o.one_sample_delay = delay;
  o.disturbance = {sim::Signal::step(kStepSample * kTs, kD)};
  o.record_every = static_cast<std::size_t>(std::lround(kTs / kH));  // one row per sample
  return o;
}

template <typename CtlScalar>
sim::Result run(const FirstOrder& p, bool delay) {
  const design::Design d = design::design(p.spec(kUlim, kTs));
  const Plant plant = sim::plants::make_lti<1, 1, 1, 1>(p.model());
  return sim::Simulator<Plant, 1, 1, CtlScalar>(plant, d, options(delay)).run();
}

// x(t_k) and e(t_k+) by hand, from the closed forms of FirstOrder:
//   forward-Euler predictor GESO: nu = y_k - e1, u_k = sat(-F e),
//     e1+ = e1 + Ts (a e1 + e2 + b u_k) + Ts L1 nu,  e2+ = e2 + Ts L2 nu;
//   exact ZOH of the plant: x_{k+1} = E x_k + (E - 1)/a (b u_applied + d_k),
//     E = exp(a Ts), u_applied = u_k (no delay) or u_{k-1}, u_{-1} = 0.
struct Recurrence {
  std::vector<double> x, e1, e2, u_applied;
  int saturated = 0;
};

Recurrence recurrence(const FirstOrder& p, bool delay) {
  Recurrence r;
  const double E = std::exp(p.a * kTs), G = (E - 1) / p.a;
  double x = kX0, e1 = 0, e2 = 0, u_prev = 0;
  for (int k = 0; k <= kSamples; ++k) {
    r.x.push_back(x);
    const double nu = x - e1;
    const double s = -(p.F1() * e1 + p.F2() * e2);
    const double u = std::clamp(s, -kUlim, kUlim);
    r.saturated += u != s ? 1 : 0;
    const double n1 = e1 + kTs * (p.a * e1 + e2 + p.b * u) + kTs * p.L1() * nu;
    const double n2 = e2 + kTs * p.L2() * nu;
    e1 = n1, e2 = n2;
    r.e1.push_back(e1);
    r.e2.push_back(e2);
    const double ua = delay ? u_prev : u;
    u_prev = u;
    r.u_applied.push_back(ua);
    x = E * x + G * (p.b * ua + (k >= kStepSample ? kD : 0.0));
  }
  return r;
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
