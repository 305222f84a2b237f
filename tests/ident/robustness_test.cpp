// Real-data conditions, each against the true parameters: offsets in input
// and output, a dead time of several samples, non-uniform sampling, several
// experiments with validation by experiment and by time, the other process
// models and the integrator chain; a drift and a saturated output are not
// fitted silently: the residual tests flag them.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "adrc/ident/identify.hpp"
#include "ident_test_data.hpp"

namespace adrc::ident {
namespace {

using testing::binary_input;
using testing::experiment;
using testing::rk4_response;
using testing::times;

// y for the FOPDT Kp e^{-Td s}/(1 + Tp1 s) at rest at u(t0), plus y0.
std::vector<double> fopdt(double K, double T, double L, double y0, const std::vector<double>& t,
                          const std::vector<double>& u) {
  Eigen::MatrixXd A(1, 1);
  A << -1 / T;
  Eigen::VectorXd B(1);
  B << K / T;
  Eigen::RowVectorXd C(1);
  C << 1;
  std::vector<double> w;
  for (const double v : u) w.push_back(v - u.front());
  std::vector<double> y = rk4_response(A, B, C, L, t, w, Eigen::VectorXd::Zero(1));
  for (double& v : y) v += y0;
  return y;
}

// |got - want| within k standard errors, and the SE itself sane.
void within(const Estimate& e, double want, double k = 4.5) {
  EXPECT_LE(std::abs(e.value - want), k * e.std_error) << e.name << " = " << e.value << " +- " << e.std_error
                                                        << ", true " << want;
  EXPECT_GT(e.std_error, 0) << e.name;
}

TEST(IdentRobustness, OffsetsDeadTimeOfSeveralSamplesNonUniform) {
  // Input between 3 and 4 (never 0), output around 50, Td = 7 samples, +-30% jitter.
  const std::vector<double> t = times(600, 0.1, 0.3, 3), u = binary_input(600, 3, 4, 4);
  std::vector<double> y = fopdt(-1.2, 2.0, 0.7, 50, t, u);
  testing::add_noise(y, 0.01, 5);
  IdentifyOptions o;
  o.model = parse_model("fopdt");
  const IdentifyResult r = identify({experiment(t, u, y)}, o);
  within(r.parameters[0], -1.2);
  within(r.parameters[1], 2.0);
  within(r.parameters[2], 0.7);
  within(r.experiments[0].initial[0], 50);
  EXPECT_GT(r.fit_percent, 95);
}

TEST(IdentRobustness, ValidationByExperimentAndByTime) {
  const std::vector<double> t1 = times(400, 0.05, 0, 1), t2 = times(300, 0.05, 0.2, 2);
  const std::vector<double> u1 = binary_input(400, 0, 1, 6), u2 = binary_input(300, -1, 2, 7);
  std::vector<double> y1 = fopdt(2, 0.5, 0.33, 1, t1, u1), y2 = fopdt(2, 0.5, 0.33, -3, t2, u2);
  testing::add_noise(y1, 0.01, 8);
  testing::add_noise(y2, 0.01, 9);
  const std::vector<Experiment> data{experiment(t1, u1, y1, "a.csv"), experiment(t2, u2, y2, "b.csv")};
  IdentifyOptions o;
  o.model = parse_model("fopdt");
  o.validation = parse_validation("experiment:b.csv");
  const IdentifyResult r = identify(data, o);
  EXPECT_TRUE(r.validated);
  EXPECT_TRUE(r.experiments[1].validation);
  within(r.parameters[0], 2);
  within(r.parameters[1], 0.5);
  within(r.parameters[2], 0.33);
  // The validation experiment's y0 is fitted with theta fixed: its SE leaves out theta's
  // uncertainty, so the check is absolute: 0.02, ~4 SE of Kp (0.002) times the input's 2.
  EXPECT_NEAR(r.experiments[1].initial[0].value, -3, 0.02);
  EXPECT_GT(r.fit_percent, 98);           // 0.01 noise on a response of about 3: ~99.3%
  EXPECT_EQ(r.samples, 400);

  o.validation = parse_validation("time:10..14");
  const IdentifyResult rt = identify(data, o);
  within(rt.parameters[1], 0.5);
  EXPECT_LT(rt.samples, 700);
  EXPECT_GT(rt.fit_percent, 98);
}

TEST(IdentRobustness, UnderdampedIntegratingAndZeroNoiseFree) {
  // Tolerance 1e-6 relative: the data's RK4 (400 sub-steps) is exact to ~1e-10.
  const std::vector<double> t = times(400, 0.05, 0.25, 11), u = binary_input(400, 0, 1, 12);
  struct Case {
    const char* model;
    std::vector<double> truth;  // theta
    Eigen::MatrixXd A;
    Eigen::VectorXd B;
    Eigen::RowVectorXd C;
  };
  const double K = 1.5, Tw = 0.3, zeta = 0.35, L = 0.17, T = 0.4, Tz = 0.2;
  Eigen::MatrixXd Au(2, 2), Ai(2, 2);
  Au << 0, 1, -1 / (Tw * Tw), -2 * zeta / Tw;
  Ai << 0, 1, 0, -1 / T;
  Eigen::VectorXd Bu(2), Bi(2);
  Bu << 0, K / (Tw * Tw);
  Bi << 0, K / T;
  Eigen::RowVectorXd C1(2), Cz(2);
  C1 << 1, 0;
  Cz << 1, Tz;
  for (const Case& c : {Case{"sopdt-underdamped", {K, Tw, zeta, L}, Au, Bu, C1},
                        Case{"integrating-zero", {K, T, L, Tz}, Ai, Bi, Cz}}) {
    std::vector<double> w;
    for (const double v : u) w.push_back(v - u.front());
    std::vector<double> y = rk4_response(c.A, c.B, c.C, L, t, w, Eigen::VectorXd::Zero(2));
    IdentifyOptions o;
    o.model = parse_model(c.model);
    const IdentifyResult r = identify({experiment(t, u, y)}, o);
    for (std::size_t j = 0; j < c.truth.size(); ++j)
      EXPECT_NEAR(r.parameters[j].value, c.truth[j], 1e-6 * std::abs(c.truth[j])) << c.model << " " << r.parameters[j].name;
  }
}

TEST(IdentRobustness, IntegratorChainGain) {
  // y'' = b0 u + f0 from y(0) = 0.5, y'(0) = -0.2: RK4 is exact on its polynomial pieces.
  const double b0 = 12.5, f0 = -3;
  const std::vector<double> t = times(300, 0.01, 0.3, 21), u = binary_input(300, -1, 1, 22);
  Eigen::MatrixXd A(3, 3);
  A << 0, 1, 0, 0, 0, 1, 0, 0, 0;  // the third state carries f0
  Eigen::VectorXd B(3), x0(3);
  B << 0, b0, 0;
  x0 << 0.5, -0.2, f0;
  Eigen::RowVectorXd C(3);
  C << 1, 0, 0;
  const std::vector<double> y = rk4_response(A, B, C, 0, t, u, x0);
  IdentifyOptions o;
  o.model = parse_model("adrc:2");
  const IdentifyResult r = identify({experiment(t, u, y)}, o);
  EXPECT_NEAR(r.parameters[0].value, b0, 1e-8 * b0);
  EXPECT_NEAR(r.experiments[0].initial[2].value, f0, 1e-7 * 3);
  EXPECT_NEAR(r.experiments[0].initial[0].value, 0.5, 1e-9);
}

TEST(IdentRobustness, DriftAndSaturationAreFlagged) {
  const std::vector<double> t = times(600, 0.05, 0, 31), u = binary_input(600, 0, 1, 32);
  std::vector<double> drift = fopdt(2, 0.5, 0.3, 0, t, u), clipped = drift;
  for (std::size_t k = 0; k < t.size(); ++k) {
    drift[k] += 0.05 * t[k];
    clipped[k] = std::min(clipped[k], 1.5);
  }
  testing::add_noise(drift, 0.01, 33);
  testing::add_noise(clipped, 0.01, 34);
  IdentifyOptions o;
  o.model = parse_model("fopdt");
  for (const auto& y : {drift, clipped}) {
    const IdentifyResult r = identify({experiment(t, u, y)}, o);
    ASSERT_FALSE(r.warnings.empty());
    EXPECT_NE(r.warnings.front().find("residuals correlated"), std::string::npos) << r.warnings.front();
  }
}

}  // namespace
}  // namespace adrc::ident
