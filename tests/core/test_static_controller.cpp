// StaticController: the gains as a compile-time constant (the generated
// header's form). Each expected value is worked out by hand from the update
// equations in core/gains.hpp, as in test_controller.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "adrc/core/static_controller.hpp"

namespace {

namespace core = adrc::core;
using G2 = core::Gains<double, 1, 1, 1, 1>;

constexpr double kInf = std::numeric_limits<double>::infinity();

// The generated header's holder: a class template's static member has linkage.
template <int = 0>
struct Holder {
  static constexpr G2 gains = {core::EsoForm::predictor,
                               0.01,
                               {{1.0, 0.01}, {0.0, 1.0}},  // Phi
                               {{0.02}, {0.0}},            // Gam
                               {{0.3}, {2.0}},             // Lp
                               {{0.0}, {0.0}},             // M
                               {{1.0, 0.0}},               // Ct
                               {{2.0, 1.0}},               // F
                               {{0.0}},                    // G
                               false,
                               {-1.0},
                               {1.0},  // u limits
                               {-5.0},
                               {5.0},  // y range
                               {-kInf},
                               {kInf}};
};
template <int I>
constexpr G2 Holder<I>::gains;

using S2 = core::StaticController<G2, Holder<>::gains>;

TEST(CoreStaticController, PredictorStepByHand) {
  S2 c(Holder<>::gains);
  const double x0[2] = {0.1, -0.2}, u0[1] = {0.0};
  c.reset(x0, u0);
  double u[1];
  const double y[1] = {0.5};
  ASSERT_EQ(c.step(y, u), core::kOk);
  // u = -(2*0.1 + 1*(-0.2)) = 0; nu = 0.5 - 0.1 = 0.4
  EXPECT_DOUBLE_EQ(u[0], 0.0);
  EXPECT_DOUBLE_EQ(c.state()[0], 0.1 + 0.01 * -0.2 + 0.3 * 0.4);
  EXPECT_DOUBLE_EQ(c.state()[1], -0.2 + 2.0 * 0.4);
}

TEST(CoreStaticController, SaturatesAndFeedsTheAppliedInput) {
  S2 c;
  const double x0[2] = {1.0, 0.5}, u0[1] = {0.0};
  c.reset(x0, u0);
  double u[1];
  const double y[1] = {1.0};
  // -F e = -2.5 is clamped to u_min = -1
  ASSERT_EQ(c.step(y, u), core::kSaturated);
  EXPECT_DOUBLE_EQ(u[0], -1.0);
  // e0+ = 1 + 0.01*0.5 + 0.02*(-1) + 0.3*0 ; e1+ = 0.5
  EXPECT_DOUBLE_EQ(c.state()[0], 1.0 + 0.005 - 0.02);
  EXPECT_DOUBLE_EQ(c.state()[1], 0.5);
  EXPECT_DOUBLE_EQ(c.held_output()[0], -1.0);
}

TEST(CoreStaticController, OutOfRangeOrNaNHoldsTheLastOutput) {
  S2 c;
  const double x0[2] = {0.2, 0.0}, u0[1] = {0.0};
  c.reset(x0, u0);
  double u[1];
  const double y[1] = {0.2};
  ASSERT_EQ(c.step(y, u), core::kOk);
  const double held = u[0];
  EXPECT_DOUBLE_EQ(held, -0.4);
  const double s0 = c.state()[0], s1 = c.state()[1];
  for (double bad : {5.5, -7.0, std::nan(""), kInf}) {
    const double yb[1] = {bad};
    u[0] = 123.0;
    EXPECT_EQ(c.step(yb, u), core::kInputFault) << bad;
    EXPECT_DOUBLE_EQ(u[0], held);
    EXPECT_DOUBLE_EQ(c.state()[0], s0);
    EXPECT_DOUBLE_EQ(c.state()[1], s1);
  }
}

}  // namespace
