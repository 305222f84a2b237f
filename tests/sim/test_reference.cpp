// The reference v(t) (sim/reference.hpp), its map onto the design state
// (sim/state_reference.hpp) and the step metrics (metric_block.hpp), each
// against closed forms written out here.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

#include "adrc/sim/error.hpp"
#include "adrc/sim/metric_block.hpp"
#include "adrc/sim/reference.hpp"
#include "adrc/sim/state_reference.hpp"

namespace adrc::sim {
namespace {

std::vector<double> derivs(const ReferenceSignal& r, double t, unsigned K) {
  std::vector<double> out(K + 1);
  r.eval(t, K, out.data());
  return out;
}

// Published closed forms: the filtered steps 1 - e^{-x}, 1 - e^{-x}(1 + x) and
// their derivatives; the smoothsteps 3s^2 - 2s^3 and 10s^3 - 15s^4 + 6s^5
// (minimum jerk); the first-order filtered ramp tau - (1 - e^{-w tau})/w.
// Tolerance 1e-12: the same functions in a different arrangement of roundings.
TEST(Reference, ClosedForms) {
  const double w = 3.0;
  for (double tau : {0.0, 0.01, 0.3, 1.0, 2.5}) {
    const double x = w * tau, t = 1.0 + tau;
    ReferenceSignal s1 = ReferenceSignal::step(1.0, 2.0);
    s1.filtered({1, w, 0.0});
    const auto a = derivs(s1, t, 2);
    EXPECT_NEAR(a[0], 2 * (1 - std::exp(-x)), 1e-12);
    EXPECT_NEAR(a[1], 2 * w * std::exp(-x), 1e-12);
    EXPECT_NEAR(a[2], -2 * w * w * std::exp(-x), 1e-11);

    ReferenceSignal s2 = ReferenceSignal::step(1.0, 1.0);
    s2.filtered({2, w, 0.0});
    const auto b = derivs(s2, t, 3);
    EXPECT_NEAR(b[0], 1 - std::exp(-x) * (1 + x), 1e-12);
    EXPECT_NEAR(b[1], w * x * std::exp(-x), 1e-12);
    EXPECT_NEAR(b[2], w * w * std::exp(-x) * (1 - x), 1e-11);
    EXPECT_NEAR(b[3], w * w * w * std::exp(-x) * (x - 2), 1e-10);

    ReferenceSignal r1 = ReferenceSignal::ramp(1.0, 0.5);
    r1.filtered({1, w, 0.0});
    const auto c = derivs(r1, t, 1);
    EXPECT_NEAR(c[0], 0.5 * (tau - (1 - std::exp(-x)) / w), 1e-12);
    EXPECT_NEAR(c[1], 0.5 * (1 - std::exp(-x)), 1e-12);
  }
  for (double s : {0.0, 0.2, 0.5, 0.77, 1.0}) {
    const double D = 2.0, t = 0.5 + s * D;
    const auto m1 = derivs(ReferenceSignal::move(0.5, D, 4.0, 1), t - 1e-15 * (s == 1.0), 1);
    EXPECT_NEAR(m1[0], 4 * (3 * s * s - 2 * s * s * s), 1e-12);
    EXPECT_NEAR(m1[1], 4 * (6 * s - 6 * s * s) / D, 1e-12);
    const auto m2 = derivs(ReferenceSignal::move(0.5, D, 1.0, 2), t, 2);
    const double s3 = s * s * s;
    EXPECT_NEAR(m2[0], 10 * s3 - 15 * s3 * s + 6 * s3 * s * s, 1e-12);
    EXPECT_NEAR(m2[1], (30 * s * s - 60 * s3 + 30 * s3 * s) / D, 1e-12);
    EXPECT_NEAR(m2[2], (60 * s - 180 * s * s + 120 * s3) / (D * D), 1e-11);
  }
  const auto sn = derivs(ReferenceSignal::sine(2.0, 3.0, 0.4), 0.7, 3);
  EXPECT_NEAR(sn[0], 2 * std::sin(2.1 + 0.4), 1e-14);
  EXPECT_NEAR(sn[1], 6 * std::cos(2.1 + 0.4), 1e-13);
  EXPECT_NEAR(sn[2], -18 * std::sin(2.1 + 0.4), 1e-13);
  EXPECT_NEAR(sn[3], -54 * std::cos(2.1 + 0.4), 1e-12);
}

// Every derivative is the derivative of the one below it: central differences
// of order 2 with step 1e-5 on smooth stretches (truncation ~1e-10 times the
// third derivative, rounding ~1e-11 / 1e-5), so 1e-6 relative.
TEST(Reference, DerivativesAreConsistent) {
  std::vector<ReferenceSignal> refs;
  for (unsigned k = 1; k <= 6; ++k) {
    ReferenceSignal s = ReferenceSignal::step(0.2, 1.5) + ReferenceSignal::ramp(0.4, -0.7, 1.4);
    s.filtered({k, 4.0, 0.25});
    refs.push_back(s);
  }
  for (unsigned K = 1; K <= kMaxMoveSmoothness; ++K) refs.push_back(ReferenceSignal::move(0.1, 1.7, -2.0, K));
  refs.push_back(ReferenceSignal::sine(1.0, 5.0, 0.3) + ReferenceSignal::constant(0.5));
  for (const ReferenceSignal& r : refs)
    for (double t : {0.35, 0.9, 1.2, 1.6, 1.75}) {
      const unsigned K = 6;
      const double h = 1e-5;
      const auto lo = derivs(r, t - h, K), mid = derivs(r, t, K), hi = derivs(r, t + h, K);
      for (unsigned m = 1; m <= K; ++m) {
        const double fd = (hi[m - 1] - lo[m - 1]) / (2 * h);
        EXPECT_NEAR(mid[m], fd, 1e-6 * (1 + std::abs(fd))) << "t = " << t << ", derivative " << m;
      }
    }
}

// A prefilter of order k makes derivatives 0..k-1 continuous at the step
// (all zero at tau = 0; the k-th jumps); a move of smoothness K has derivatives 1..K zero at
// both ends, and reaches its length.
TEST(Reference, Smoothness) {
  for (unsigned k = 1; k <= 6; ++k) {
    ReferenceSignal s = ReferenceSignal::step(1.0, 1.0);
    s.filtered({k, 2.0, 0.0});
    const auto at = derivs(s, 1.0, k);
    for (unsigned m = 0; m < k; ++m) EXPECT_EQ(at[m], 0.0) << "order " << k << ", derivative " << m;
    EXPECT_GT(std::abs(at[k]), 0.0) << "the derivative k - 1 of the Erlang density is non-zero at tau = 0";
  }
  for (unsigned K = 1; K <= kMaxMoveSmoothness; ++K) {
    const ReferenceSignal mv = ReferenceSignal::move(1.0, 2.0, 3.0, K);
    // end: the last stage of the move's last grid step (t = 3, the step's midpoint before it).
    std::vector<double> end(K + 1);
    mv.eval(3.0, 3.0 - 1e-3, K, end.data());
    const auto start = derivs(mv, 1.0, K), after = derivs(mv, 3.0, K);
    EXPECT_NEAR(end[0], 3.0, 1e-15);
    EXPECT_EQ(after[0], 3.0);
    for (unsigned m = 1; m <= K; ++m) {
      EXPECT_EQ(start[m], 0.0);
      EXPECT_EQ(end[m], 0.0) << "K = " << K << ", derivative " << m;
    }
  }
  // Setpoint weight beta passes the share beta of the step at once.
  ReferenceSignal w = ReferenceSignal::step(0.0, 2.0);
  w.filtered({3, 5.0, 0.3});
  EXPECT_NEAR(w(0.0), 0.6, 1e-15);
  EXPECT_NEAR(w(100.0), 2.0, 1e-12) << "unit DC gain: the setpoint is reached for any weight";
}

TEST(Reference, ValidationNamesTheField) {
  const auto what = [](const ReferenceSignal& r) {
    try {
      r.validate("reference[0]");
    } catch (const SimError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(what(ReferenceSignal::ramp(2.0, 1.0, 1.0)).find("reference[0]: the ramp must end after it starts"),
            std::string::npos);
  EXPECT_NE(what(ReferenceSignal::move(0.0, 0.0, 1.0)).find("duration must be finite and > 0"), std::string::npos);
  EXPECT_NE(what(ReferenceSignal::move(0.0, 1.0, 1.0, 9)).find("smoothness must be <= 8, got 9"), std::string::npos);
  EXPECT_NE(what(ReferenceSignal::step(0.0, std::nan(""))).find("must be finite"), std::string::npos);
  ReferenceSignal f = ReferenceSignal::step(0.0, 1.0);
  f.filtered({2, -1.0, 0.0});
  EXPECT_NE(what(f).find("bandwidth must be finite and > 0, got -1"), std::string::npos);
  f.filtered({2, 1.0, 1.5});
  EXPECT_NE(what(f).find("setpoint weight must be in [0, 1], got 1.5"), std::string::npos);
}

// r = T^{-1} w: for the case study (eq. 16) T = I, r = (v, v'); for a
// controllable canonical form with C = [1 0 0], x_k = y^(k-1) needs no input
// (relative degree n) so T is the observability matrix; for two chains the
// outputs' derivatives interleave. C r = v always.
TEST(StateReference, MapsDerivativesOntoTheState) {
  design::Matrix A(2, 2), B(2, 1), C(1, 2);
  A << 0, 1, 1.0 / 40, 1.0 / 40;
  B << 0, 10;
  C << 1, 0;
  const StateReference cs = state_reference(A, B, C);
  ASSERT_EQ(cs.rho, std::vector<unsigned>{2});
  EXPECT_LT((cs.M - design::Matrix::Identity(2, 2)).norm(), 1e-15);

  std::mt19937 gen(7);
  std::normal_distribution<double> nd;
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Index n = 1 + trial % 5;
    design::Matrix An = design::Matrix::Random(n, n), Bn = design::Matrix::Zero(n, 1), Cn(1, n);
    for (Eigen::Index i = 0; i < n; ++i) Cn(0, i) = nd(gen);
    // Relative degree n: B_u orthogonal to C A^k, k < n - 1 (B_u = a multiple of
    // the last column of O^{-1}).
    design::Matrix O(n, n);
    design::Matrix row = Cn;
    for (Eigen::Index k = 0; k < n; ++k) {
      O.row(k) = row;
      row = row * An;
    }
    Bn = O.inverse().col(n - 1) * 2.0;
    const StateReference s = state_reference(An, Bn, Cn);
    ASSERT_EQ(s.rho, std::vector<unsigned>{static_cast<unsigned>(n)});
    // Tolerance: the inverse of an n <= 5 random O, relative 1e-9 times its condition number.
    const design::Matrix I = O * s.M;
    EXPECT_LT((I - design::Matrix::Identity(n, n)).norm(), 1e-9 * (1 + O.norm() * O.inverse().norm()));
  }

  design::Matrix A4 = design::Matrix::Zero(4, 4), B4 = design::Matrix::Zero(4, 2), C4 = design::Matrix::Zero(2, 4);
  A4(0, 1) = 1;
  A4(2, 3) = 1;
  A4(0, 2) = 0.5;  // coupling: y1' = x2 + 0.5 x3
  B4(1, 0) = 1;
  B4(3, 1) = 2;
  B4(1, 1) = 0.3;
  C4(0, 0) = 1;
  C4(1, 2) = 1;
  const StateReference two = state_reference(A4, B4, C4);
  ASSERT_EQ(two.rho, (std::vector<unsigned>{2, 2}));
  design::Vector w(4);
  w << 1.5, -0.2, 0.7, 0.4;  // v1, v1', v2, v2'
  const design::Vector r = two.M * w;
  EXPECT_NEAR(r(0), 1.5, 1e-15);
  EXPECT_NEAR(r(1) + 0.5 * r(2), -0.2, 1e-15) << "v1' = x2 + 0.5 x3";
  EXPECT_NEAR(r(2), 0.7, 1e-15);
  EXPECT_NEAR(r(3), 0.4, 1e-15);
}

TEST(StateReference, RefusesModelsWithZeroDynamics) {
  design::Matrix A(2, 2), B(2, 1), C(1, 2);
  A << 0, 1, 0, 0;
  B << 0, 1;
  C << 1, 1;  // y = x1 + x2: relative degree 1, a zero at s = -1
  try {
    state_reference(A, B, C);
    FAIL() << "expected a SimError";
  } catch (const SimError& e) {
    EXPECT_NE(std::string(e.what()).find("relative degrees to sum to n = 2 (a design model without zero dynamics); "
                                         "they are [1], sum 1"),
              std::string::npos)
        << e.what();
  }
  design::Matrix B1(2, 1), C2(1, 2);
  B1 << 1, 0;
  C2 << 0, 1;  // y = x2, x2' = 0: no input reaches it
  try {
    state_reference(A, B1, C2);
    FAIL() << "expected a SimError";
  } catch (const SimError& e) {
    EXPECT_NE(std::string(e.what()).find("output 0 has C_i A^k B_u = 0 for all k < n = 2"), std::string::npos)
        << e.what();
  }
}

// The step metrics of an underdamped second-order step response
// y = 1 - e^{-z w t}(cos(wd t) + z / sqrt(1 - z^2) sin(wd t)) against its
// closed forms: overshoot e^{-pi z / sqrt(1 - z^2)}, the 10% and 90% crossings
// and the last entry into the 2% band found by bisection on the closed form.
// Grid h = 1e-4: the crossings are interpolated linearly (error O(h^2 y''))
// and the overshoot is the grid maximum (error O(h^2 y'')), so 1e-6; the
// settling time is a grid time (error <= h).
TEST(StepMetrics, SecondOrderClosedForm) {
  const double z = 0.3, w = 2.0, wd = w * std::sqrt(1 - z * z), h = 1e-4, T = 15.0;
  const auto y = [&](double t) {
    return 1 - std::exp(-z * w * t) * (std::cos(wd * t) + z / std::sqrt(1 - z * z) * std::sin(wd * t));
  };
  const auto root = [&](std::function<double(double)> f, double a, double b) {
    for (int i = 0; i < 200; ++i) {
      const double m = 0.5 * (a + b);
      ((f(a) < 0) == (f(m) < 0) ? a : b) = m;
    }
    return 0.5 * (a + b);
  };
  const double t10 = root([&](double t) { return y(t) - 0.1; }, 0.0, 1.0);
  const double t90 = root([&](double t) { return y(t) - 0.9; }, 0.0, 1.5);
  // The last time |y - 1| = 0.02: scan for the last grid point outside, then refine.
  double last_out = 0;
  for (double t = 0; t <= T; t += 1e-3)
    if (std::abs(y(t) - 1) > 0.02) last_out = t;
  const double ts = root([&](double t) { return std::abs(y(t) - 1) - 0.02; }, last_out, last_out + 1e-3);

  using Block = MetricBlock<1, 1>;
  Block::Accum acc;
  const StepWindow win{0.0, 1.0, true};
  const SettleBand band;
  const std::size_t steps = static_cast<std::size_t>(T / h);
  for (std::size_t k = 0; k <= steps; ++k) {
    const double t = k * h;
    const double yy[1] = {y(t)}, e[1] = {y(t) - 1.0}, u[1] = {0.0};
    Block::observe(acc, t, e, yy, u, band, &win);
  }
  Metrics m;
  double integrals[Block::NINT > 0 ? Block::NINT : 1] = {};
  Block::finish(acc, integrals, T, band, &win, m);
  EXPECT_NEAR(m["overshoot"][0], std::exp(-M_PI * z / std::sqrt(1 - z * z)), 1e-6);
  EXPECT_NEAR(m["rise_time"][0], t90 - t10, 1e-6);
  EXPECT_NEAR(m["setpoint_settling_time"][0], ts, h);
  EXPECT_NEAR(m["steady_state_error"][0], y(steps * h) - 1.0, 1e-15);

  // No change: the step metrics are not defined.
  Block::Accum flat;
  const StepWindow zero{0.0, 0.0, true};
  for (std::size_t k = 0; k <= 10; ++k) {
    const double yy[1] = {0.0}, e[1] = {0.0}, u[1] = {0.0};
    Block::observe(flat, k * 0.1, e, yy, u, band, &zero);
  }
  Metrics mf;
  Block::finish(flat, integrals, 1.0, band, &zero, mf);
  EXPECT_TRUE(std::isnan(mf["rise_time"][0]));
  EXPECT_TRUE(std::isnan(mf["overshoot"][0]));
  EXPECT_TRUE(std::isnan(mf["setpoint_settling_time"][0]));
}

}  // namespace
}  // namespace adrc::sim
