// Runtime core: each expected value is worked out by hand from the update
// equations in core/gains.hpp, not taken from an earlier run. Every case runs
// on both cores: Controller (gains read at run time) and StaticController
// (the gains a compile-time constant, the generated header's form).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "adrc/core/controller.hpp"
#include "adrc/core/static_controller.hpp"

namespace {

using adrc::core::EsoForm;
namespace core = adrc::core;

// A 1-state plant with 1 extended state: NE = 2, scalar u and y.
using G2 = core::Gains<double, 1, 1, 1, 1>;

constexpr double kInf = std::numeric_limits<double>::infinity();

// The gain sets the cases use.
enum Variant { kPredictor, kCurrent, kSaturating, kMeasured, kRanged, kOverflowing };

constexpr G2 gains2(Variant v) {
  G2 g{};
  g.form = v == kCurrent || v == kSaturating ? EsoForm::current : EsoForm::predictor;
  g.Ts = 0.01;
  g.Phi[0][0] = 1.0;  g.Phi[0][1] = 0.01;
  g.Phi[1][0] = 0.0;  g.Phi[1][1] = 1.0;
  g.Gam[0][0] = 0.02; g.Gam[1][0] = 0.0;
  g.Lp[0][0] = 0.3;   g.Lp[1][0] = 2.0;
  g.M[0][0] = 0.5;    g.M[1][0] = 4.0;
  g.Ct[0][0] = 1.0;   g.Ct[0][1] = 0.0;
  g.F[0][0] = 2.0;    g.F[0][1] = 1.0;
  g.G[0][0] = 3.0;
  g.use_measured_state = v == kMeasured;
  g.u_min[0] = -kInf; g.u_max[0] = kInf;
  g.y_min[0] = -kInf; g.y_max[0] = kInf;
  g.x_min[0] = -kInf; g.x_max[0] = kInf;
  if (v == kSaturating) {
    g.u_min[0] = -0.5;
    g.u_max[0] = 0.5;
  }
  if (v == kRanged) {
    g.y_min[0] = -10;
    g.y_max[0] = 10;
  }
  if (v == kOverflowing) {
    g.Lp[0][0] = 1e308;
    g.Lp[1][0] = 1e308;
  }
  return g;
}

// As the generated header holds them: a class template's static member has
// linkage, so it can be StaticController's template argument.
template <int V>
struct Holder {
  static constexpr G2 gains = gains2(static_cast<Variant>(V));
};
template <int V>
constexpr G2 Holder<V>::gains;

struct Runtime {
  template <int V>
  using Ctl = core::Controller<double, 1, 1, 1, 1>;
};
struct Static {
  template <int V>
  using Ctl = core::StaticController<G2, Holder<V>::gains>;
};

template <class Core>
class CoreController : public ::testing::Test {
 protected:
  template <int V>
  using Ctl = typename Core::template Ctl<V>;
};
using Cores = ::testing::Types<Runtime, Static>;
TYPED_TEST_SUITE(CoreController, Cores);

TYPED_TEST(CoreController, PredictorStepByHand) {
  typename TestFixture::template Ctl<kPredictor> c(Holder<kPredictor>::gains);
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

TYPED_TEST(CoreController, CurrentStepByHand) {
  typename TestFixture::template Ctl<kCurrent> c(Holder<kCurrent>::gains);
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

TYPED_TEST(CoreController, SaturatedInputFeedsTheObserver) {
  typename TestFixture::template Ctl<kSaturating> c(Holder<kSaturating>::gains);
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
  EXPECT_DOUBLE_EQ(c.held_output()[0], -0.5);
}

TYPED_TEST(CoreController, MeasuredStateTerm) {
  typename TestFixture::template Ctl<kMeasured> c(Holder<kMeasured>::gains);
  double u[1];
  const double y[1] = {0.0}, x[1] = {0.25};
  ASSERT_EQ(c.step(y, x, u), core::kOk);
  EXPECT_DOUBLE_EQ(u[0], -3.0 * 0.25);  // -G x, the estimate is zero
  // Without a measurement the G term is absent.
  c.reset();
  ASSERT_EQ(c.step(y, u), core::kOk);
  EXPECT_DOUBLE_EQ(u[0], 0.0);
}

TYPED_TEST(CoreController, BadInputHoldsLastOutputAndKeepsState) {
  for (const double bad : {std::numeric_limits<double>::quiet_NaN(), kInf, -kInf, 10.5, -11.0}) {
    typename TestFixture::template Ctl<kRanged> c(Holder<kRanged>::gains);
    double u[1];
    const double y_good[1] = {0.5};
    ASSERT_EQ(c.step(y_good, u), core::kOk);
    ASSERT_EQ(c.step(y_good, u), core::kOk);
    const double u_good = u[0];
    const double s0 = c.state()[0], s1 = c.state()[1];
    const double y_bad[1] = {bad};
    u[0] = 123.0;
    const core::Status s = c.step(y_bad, u);
    EXPECT_TRUE(s & core::kInputFault) << bad;
    EXPECT_TRUE(core::is_fault(s)) << bad;
    EXPECT_EQ(u[0], u_good) << bad;
    EXPECT_EQ(c.state()[0], s0) << bad;
    EXPECT_EQ(c.state()[1], s1) << bad;
  }
}

TYPED_TEST(CoreController, NonFiniteMeasuredStateIsAFault) {
  typename TestFixture::template Ctl<kMeasured> c(Holder<kMeasured>::gains);
  double u[1] = {123.0};
  const double y[1] = {0.0}, x[1] = {std::numeric_limits<double>::quiet_NaN()};
  EXPECT_TRUE(c.step(y, x, u) & core::kInputFault);
  EXPECT_EQ(u[0], 0.0);  // held output after reset is zero
}

TYPED_TEST(CoreController, OverflowingUpdateIsAStateFault) {
  // Gains so large that the update overflows to +-inf: the core must hold
  // the last good u and keep its finite state.
  typename TestFixture::template Ctl<kOverflowing> c(Holder<kOverflowing>::gains);
  double u[1];
  const double y[1] = {1e10};
  const core::Status s = c.step(y, u);
  EXPECT_TRUE(s & core::kStateFault);
  EXPECT_EQ(u[0], 0.0);
  EXPECT_EQ(c.state()[0], 0.0);
  EXPECT_EQ(c.state()[1], 0.0);
}

TEST(CoreScalar, IsFiniteWithoutLibm) {
  EXPECT_TRUE(core::is_finite(1.0f));
  EXPECT_TRUE(core::is_finite(-3.4e38f));
  EXPECT_FALSE(core::is_finite(std::numeric_limits<float>::infinity()));
  EXPECT_FALSE(core::is_finite(std::numeric_limits<float>::quiet_NaN()));
  EXPECT_TRUE(core::is_finite(std::numeric_limits<double>::denorm_min()));
}

}  // namespace
