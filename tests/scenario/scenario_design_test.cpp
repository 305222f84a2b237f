// design_case on the shipped scenarios against numbers derived independently
// of the design layer: the 2x2 CARE in closed form (the same figures as
// scipy.linalg.solve_continuous_are), the observer gain from matching the
// characteristic polynomial, and the compensator of eqs. (7), (18), (23).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "adrc/scenario/scenario.hpp"
#include "scenario_test_util.hpp"

namespace adrc::scenario {
namespace {

using test::shipped;

void expect_rel(double actual, double expected, double rtol, const char* what) {
  EXPECT_NEAR(actual, expected, rtol * std::abs(expected)) << what;
}

// K_LQ for A = [[0, 1], [a21, a22]], B_u = [0; b], Q = diag(q1, q2), R = r:
// with beta = b^2/r, the CARE gives beta p12^2 - 2 a21 p12 - q1 = 0 and
// beta p22^2 - 2 a22 p22 - (2 p12 + q2) = 0, stabilizing roots, K = (b/r)[p12, p22].
std::pair<double, double> lqr_2x2(double a21, double a22, double b, double q1, double q2, double r) {
  const double beta = b * b / r;
  const double p12 = (a21 + std::sqrt(a21 * a21 + beta * q1)) / beta;
  const double p22 = (a22 + std::sqrt(a22 * a22 + beta * (2 * p12 + q2))) / beta;
  return {b / r * p12, b / r * p22};
}

TEST(ScenarioDesign, CaseStudyKlqAndL) {
  const Scenario s = load_scenario(shipped("paper_case_study.toml"));
  const design::Design d = design_case(s, s.cases[0]);
  ASSERT_EQ(d.lq.K.rows(), 1);
  ASSERT_EQ(d.lq.K.cols(), 2);
  // scipy.linalg.solve_continuous_are: [0.44972058, 0.31864928]; the paper prints 0.449, 0.318.
  expect_rel(d.lq.K(0, 0), 0.44972058, 1e-6, "K_LQ(0)");
  expect_rel(d.lq.K(0, 1), 0.31864928, 1e-6, "K_LQ(1)");
  const auto [k1, k2] = lqr_2x2(1.0 / 40, 1.0 / 40, 10, 20, 1, 100);
  expect_rel(d.lq.K(0, 0), k1, 1e-9, "K_LQ(0) closed form");
  expect_rel(d.lq.K(0, 1), k2, 1e-9, "K_LQ(1) closed form");

  // det(sI - (A~ - L C~)) = s^3 + (l1 - a) s^2 + (l2 - a - a l1) s + l3 with a = 1/40;
  // matching (s + 400)^3 = s^3 + 1200 s^2 + 480000 s + 6.4e7:
  const double a = 1.0 / 40;
  const double l1 = 1200 + a, l2 = 3 * 400.0 * 400.0 + a + a * l1, l3 = 400.0 * 400.0 * 400.0;
  EXPECT_DOUBLE_EQ(l2, 480030.025625);
  ASSERT_EQ(d.L.rows(), 3);
  ASSERT_EQ(d.L.cols(), 1);
  expect_rel(d.L(0, 0), l1, 1e-9, "l1");
  expect_rel(d.L(1, 0), l2, 1e-9, "l2");
  expect_rel(d.L(2, 0), l3, 1e-9, "l3");
  for (Eigen::Index i = 0; i < d.observer_poles.size(); ++i)
    EXPECT_LT(std::abs(d.observer_poles(i) - std::complex<double>(-400, 0)), 1.0);  // a triple root: ~0.14 apart
  EXPECT_FALSE(d.sampled.has_value());
  EXPECT_TRUE(d.warnings.empty());
}

TEST(ScenarioDesign, CaseStudyEveryCaseAndItsCompensator) {
  const Scenario s = load_scenario(shipped("paper_case_study.toml"));
  const auto designs = design_all(s);
  ASSERT_EQ(designs.size(), 4u);
  const auto [k1, k2] = lqr_2x2(1.0 / 40, 1.0 / 40, 10, 20, 1, 100);
  const double gamma22[] = {0, 1, 10, 100};
  for (std::size_t i = 0; i < designs.size(); ++i) {
    const design::Design& d = designs[i];
    SCOPED_TRACE(s.cases[i].name);
    // Eq. (18): u_D = (1/10) [0 10] (-Gamma e^ - [0; e3^]) = -(gamma22 e2^ + e3^) / 10 for diagonal Gamma.
    ASSERT_EQ(d.F.cols(), 3);
    expect_rel(d.F(0, 0), k1, 1e-9, "F(0)");
    expect_rel(d.F(0, 1), k2 + gamma22[i] / 10, 1e-9, "F(1)");
    expect_rel(d.F(0, 2), 0.1, 1e-12, "F(2)");
    EXPECT_EQ(d.G.size(), 0);  // acts on the estimate
    // Separation: the slowest pole is the slowest root of
    // s^2 + (10 F2 - 1/40) s + (10 F1 - 1/40), the LQ loop with Pi Gamma.
    const double c1 = 10 * d.F(0, 1) - 1.0 / 40, c0 = 10 * d.F(0, 0) - 1.0 / 40;
    const std::complex<double> disc = std::sqrt(std::complex<double>(c1 * c1 - 4 * c0, 0));
    const double slowest = std::max(((-c1 + disc) / 2.0).real(), ((-c1 - disc) / 2.0).real());
    EXPECT_NEAR(d.continuous.slowest_rate, slowest, 1e-6 * std::abs(slowest));
  }
  // The header's figures: diag(1,10) -0.349 against -1.58 for Gamma = 0.
  EXPECT_NEAR(designs[0].continuous.slowest_rate, -1.58, 0.005);
  EXPECT_NEAR(designs[2].continuous.slowest_rate, -0.349, 0.001);
}

TEST(ScenarioDesign, IwpKlqObserverAndMeasuredCompensator) {
  const Scenario s = load_scenario(shipped("paper_iwp.toml"));
  const auto designs = design_all(s);
  ASSERT_EQ(designs.size(), 3u);
  const double J = 1.89e-3 + 2.23e-4 + 0.04 * 0.081 * 0.081;
  const double a21 = (0.19 * 0.080 + 0.04 * 0.081) * 9.81 / J, a22 = -1.02e-3 / J, b = -2.23e-4 / J;
  const auto [k1, k2] = lqr_2x2(a21, a22, b, 1, 1, 30);
  const double gamma[][2] = {{0, 0}, {1, 20}, {1, 50}};
  for (std::size_t i = 0; i < designs.size(); ++i) {
    const design::Design& d = designs[i];
    SCOPED_TRACE(s.cases[i].name);
    // scipy.linalg.solve_continuous_are: [-1622.389, -181.396].
    expect_rel(d.lq.K(0, 0), -1622.389, 1e-5, "K_LQ(0)");
    expect_rel(d.lq.K(0, 1), -181.396, 1e-5, "K_LQ(1)");
    expect_rel(d.lq.K(0, 0), k1, 1e-9, "K_LQ(0) closed form");
    expect_rel(d.lq.K(0, 1), k2, 1e-9, "K_LQ(1) closed form");
    EXPECT_EQ(d.L, (design::Matrix(3, 1) << 60, 1100, 6000).finished());
    // Observer: sum of poles = -(l1 - a22), product = -l3.
    std::complex<double> sum = 0, prod = 1;
    for (Eigen::Index j = 0; j < d.observer_poles.size(); ++j) {
      sum += d.observer_poles(j);
      prod *= d.observer_poles(j);
    }
    EXPECT_NEAR(sum.real(), -(60 - a22), 1e-9 * 60);
    EXPECT_NEAR(prod.real(), -6000, 1e-9 * 6000);
    // Eq. (23): u_D = -(1/b) [Gamma x + x3^]: G = Gamma / b on the measured x, F = [K_LQ, 1/b].
    ASSERT_EQ(d.F.cols(), 3);
    expect_rel(d.F(0, 0), k1, 1e-9, "F(0)");
    expect_rel(d.F(0, 1), k2, 1e-9, "F(1)");
    expect_rel(d.F(0, 2), 1 / b, 1e-12, "F(2)");
    ASSERT_EQ(d.G.rows(), 1);
    ASSERT_EQ(d.G.cols(), 2);
    EXPECT_NEAR(d.G(0, 0), gamma[i][0] / b, 1e-9 * std::abs(1 / b));
    EXPECT_NEAR(d.G(0, 1), gamma[i][1] / b, 1e-9 * std::abs(1 / b));
    // Sampled at Ts = 1 ms.
    ASSERT_TRUE(d.sampled.has_value());
    ASSERT_TRUE(d.eso.has_value());
    EXPECT_EQ(d.eso->Ts, 0.001);
    EXPECT_NEAR(d.sampled->spectral_radius, d.sampled->poles.cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_NEAR(d.sampled->slowest_rate, std::log(d.sampled->spectral_radius) / 0.001, 1e-9);
  }
}

}  // namespace
}  // namespace adrc::scenario
