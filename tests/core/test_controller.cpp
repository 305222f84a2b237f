// Runtime core: each expected value is worked out by hand from the update
// equations in core/gains.hpp, not taken from an earlier run.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "adrc/core/controller.hpp"

namespace {

using adrc::core::EsoForm;
namespace core = adrc::core;

// A 1-state plant with 1 extended state: NE = 2, scalar u and y.
using C2 = core::Controller<double, 1, 1, 1, 1>;

C2::GainsType gains2(EsoForm form) {
  const double inf = std::numeric_limits<double>::infinity();
  C2::GainsType g{};
  g.form = form;
  g.Ts = 0.01;
  g.Phi[0][0] = 1.0;  g.Phi[0][1] = 0.01;
  g.Phi[1][0] = 0.0;  g.Phi[1][1] = 1.0;
  g.Gam[0][0] = 0.02; g.Gam[1][0] = 0.0;
  g.Lp[0][0] = 0.3;   g.Lp[1][0] = 2.0;
  g.M[0][0] = 0.5;    g.M[1][0] = 4.0;
  g.Ct[0][0] = 1.0;   g.Ct[0][1] = 0.0;
  g.F[0][0] = 2.0;    g.F[0][1] = 1.0;
  g.G[0][0] = 3.0;
  g.use_measured_state = false;
  g.u_min[0] = -inf;  g.u_max[0] = inf;
  g.y_min[0] = -inf;  g.y_max[0] = inf;
  g.x_min[0] = -inf;  g.x_max[0] = inf;
  return g;
}

TEST(CoreController, PredictorStepByHand) {
  const auto g = gains2(EsoForm::predictor);
  C2 c(g);
  const double x0[2] = {0.1, -0.2}, u0[1] = {0.0};
  c.reset(x0, u0);
  double u[1];
  const double y[1] = {0.5};
  ASSERT_EQ(c.step(y, u), core::kOk);
  // u = -(2*0.1 + 1*(-0.2)) = 0; nu = 0.5 - 0.1 = 0.4
  EXPECT_DOUBLE_EQ(u[0], 0.0);
  // e+ = Phi e + Gam u + Lp nu
  EXPECT_DOUBLE_EQ(c.state()[0], 0.1 + 0.01 * -0.2 + 0.3 * 0.4);
  EXPECT_DOUBLE_EQ(c.state()[1], -0.2 + 2.0 * 0.4);
}

TEST(CoreController, CurrentStepByHand) {
  const auto g = gains2(EsoForm::current);
  C2 c(g);
  const double x0[2] = {0.1, -0.2}, u0[1] = {0.0};
  c.reset(x0, u0);
  double u[1];
  const double y[1] = {0.5};
  ASSERT_EQ(c.step(y, u), core::kOk);
  // nu = 0.4; e_c = [0.1 + 0.2, -0.2 + 1.6] = [0.3, 1.4]; u = -(0.6 + 1.4) = -2
  EXPECT_DOUBLE_EQ(u[0], -2.0);
  EXPECT_DOUBLE_EQ(c.state()[0], 0.3 + 0.01 * 1.4 + 0.02 * -2.0);
  EXPECT_DOUBLE_EQ(c.state()[1], 1.4);
}

TEST(CoreController, SaturatedInputFeedsTheObserver) {
  auto g = gains2(EsoForm::current);
  g.u_min[0] = -0.5;
  g.u_max[0] = 0.5;
  C2 c(g);
  const double x0[2] = {0.1, -0.2}, u0[1] = {0.0};
  c.reset(x0, u0);
  double u[1];
  const double y[1] = {0.5};
  const core::Status s = c.step(y, u);
  EXPECT_EQ(s, core::kSaturated);
  EXPECT_FALSE(core::is_fault(s));
  EXPECT_DOUBLE_EQ(u[0], -0.5);  // -2 clamped
  // The ESO sees the applied -0.5, not the unsaturated -2.
  EXPECT_DOUBLE_EQ(c.state()[0], 0.3 + 0.01 * 1.4 + 0.02 * -0.5);
}

TEST(CoreController, MeasuredStateTerm) {
  auto g = gains2(EsoForm::predictor);
  g.use_measured_state = true;
  C2 c(g);
  double u[1];
  const double y[1] = {0.0}, x[1] = {0.25};
  ASSERT_EQ(c.step(y, x, u), core::kOk);
  EXPECT_DOUBLE_EQ(u[0], -3.0 * 0.25);  // -G x, the estimate is zero
  // Without a measurement the G term is absent.
  c.reset();
  ASSERT_EQ(c.step(y, u), core::kOk);
  EXPECT_DOUBLE_EQ(u[0], 0.0);
}

class CoreControllerBadInput : public ::testing::TestWithParam<double> {};

TEST_P(CoreControllerBadInput, HoldsLastOutputAndKeepsState) {
  auto g = gains2(EsoForm::predictor);
  g.y_min[0] = -10;
  g.y_max[0] = 10;
  C2 c(g);
  double u[1];
  const double y_good[1] = {0.5};
  ASSERT_EQ(c.step(y_good, u), core::kOk);
  ASSERT_EQ(c.step(y_good, u), core::kOk);
  const double u_good = u[0];
  const double s0 = c.state()[0], s1 = c.state()[1];
  const double y_bad[1] = {GetParam()};
  const core::Status s = c.step(y_bad, u);
  EXPECT_TRUE(s & core::kInputFault);
  EXPECT_TRUE(core::is_fault(s));
  EXPECT_EQ(u[0], u_good);
  EXPECT_TRUE(std::isfinite(u[0]));
  EXPECT_EQ(c.state()[0], s0);
  EXPECT_EQ(c.state()[1], s1);
}

INSTANTIATE_TEST_SUITE_P(NonFiniteOrOutOfRange, CoreControllerBadInput,
                         ::testing::Values(std::numeric_limits<double>::quiet_NaN(),
                                           std::numeric_limits<double>::infinity(),
                                           -std::numeric_limits<double>::infinity(), 10.5, -11.0));

TEST(CoreController, NonFiniteMeasuredStateIsAFault) {
  auto g = gains2(EsoForm::predictor);
  g.use_measured_state = true;
  C2 c(g);
  double u[1] = {123.0};
  const double y[1] = {0.0}, x[1] = {std::numeric_limits<double>::quiet_NaN()};
  EXPECT_TRUE(c.step(y, x, u) & core::kInputFault);
  EXPECT_EQ(u[0], 0.0);  // held output after reset is zero
}

TEST(CoreController, OverflowingUpdateIsAStateFault) {
  // Gains so large that the update overflows to +-inf: the core must hold
  // the last good u and keep its finite state.
  auto g = gains2(EsoForm::predictor);
  g.Lp[0][0] = 1e308;
  g.Lp[1][0] = 1e308;
  C2 c(g);
  double u[1];
  const double y[1] = {1e10};
  const core::Status s = c.step(y, u);
  EXPECT_TRUE(s & core::kStateFault);
  EXPECT_EQ(u[0], 0.0);
  EXPECT_EQ(c.state()[0], 0.0);
  EXPECT_EQ(c.state()[1], 0.0);
}

TEST(CoreController, ScalarIsFiniteWithoutLibm) {
  EXPECT_TRUE(core::is_finite(1.0f));
  EXPECT_TRUE(core::is_finite(-3.4e38f));
  EXPECT_FALSE(core::is_finite(std::numeric_limits<float>::infinity()));
  EXPECT_FALSE(core::is_finite(std::numeric_limits<float>::quiet_NaN()));
  EXPECT_TRUE(core::is_finite(std::numeric_limits<double>::denorm_min()));
}

}  // namespace
