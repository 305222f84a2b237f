// step() must never allocate: the global allocation functions are replaced
// for this test binary (tests/support/counting_allocator.hpp) and count every
// call while the controller runs.
#include <gtest/gtest.h>

#include <limits>

#include "adrc/core/controller.hpp"

#include "../support/counting_allocator.hpp"

namespace {

TEST(CoreNoAllocation, StepAllocatesNothing) {
  using C = adrc::core::Controller<double, 2, 1, 1, 1>;
  const double inf = std::numeric_limits<double>::infinity();
  C::GainsType g{};
  g.form = adrc::core::EsoForm::current;
  for (unsigned i = 0; i < 3; ++i) g.Phi[i][i] = 1.0;
  g.M[0][0] = 0.1;
  g.Ct[0][0] = 1.0;
  g.F[0][0] = 0.5;
  g.u_min[0] = -10;
  g.u_max[0] = 10;
  g.y_min[0] = g.x_min[0] = g.x_min[1] = -inf;
  g.y_max[0] = g.x_max[0] = g.x_max[1] = inf;
  C c(g);
  double u[1];
  // The counter must see allocations at all, or the test could not fail.
  const long before_probe = adrc_test::allocations().load();
  void* volatile probe = ::operator new(16);
  ::operator delete(probe);
  ASSERT_EQ(adrc_test::allocations().load(), before_probe + 1);

  const long before = adrc_test::allocations().load();
  for (int k = 0; k < 10000; ++k) {
    const double y[1] = {0.001 * k};
    c.step(y, u);
    const double nan[1] = {std::numeric_limits<double>::quiet_NaN()};
    c.step(nan, u);  // the fault path too
    const double um[1] = {0.5};
    if (k % 100 == 0) {  // the runtime features of issue 27
      const double du[1] = {0.1};
      c.set_rate_limit(du);
      c.disengage();
      c.track(y, um);
      c.engage(y, um, u);
      c.switch_gains(g, y, u);
    }
  }
  EXPECT_EQ(adrc_test::allocations().load(), before);
}

}  // namespace
