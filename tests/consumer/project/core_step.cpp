// adrc::core as a firmware project uses it: C++14, gains written by hand,
// three steps of the controller, each output checked against the value worked
// out by hand from the equations of adrc/core/gains.hpp.
#include <cmath>
#include <cstdio>

#include "adrc/core/controller.hpp"

static_assert(__cplusplus == 201402L, "this check is compiled as C++14");

namespace {

int failures = 0;

// A few double roundings of numbers of order 1: 1e-12 is far above them and
// far below any wrong gain, sign or order of operations (differences >= 0.01).
void expect_near(const char* what, double got, double want) {
  if (!(std::fabs(got - want) <= 1e-12)) {
    std::printf("FAIL %s: %.17g, expected %.17g\n", what, got, want);
    ++failures;
  }
}

void expect_status(const char* what, adrc::core::Status got, adrc::core::Status want) {
  if (got != want) {
    std::printf("FAIL %s: status %u, expected %u\n", what, unsigned(got), unsigned(want));
    ++failures;
  }
}

}  // namespace

int main() {
  using adrc::core::Status;
  // One plant state, one extended state, one input, one output; current form.
  adrc::core::Gains<double, 1, 1, 1, 1> g = {};
  g.form = adrc::core::EsoForm::current;
  g.Ts = 0.1;
  g.Phi[0][0] = 1;
  g.Phi[0][1] = 0.1;
  g.Phi[1][1] = 1;
  g.Gam[0][0] = 0.1;
  g.M[0][0] = 0.5;
  g.M[1][0] = 0.25;
  g.Ct[0][0] = 1;
  g.F[0][0] = 2;
  g.F[0][1] = 1;
  g.u_min[0] = -0.8;
  g.u_max[0] = 0.8;
  g.y_min[0] = -10;
  g.y_max[0] = 10;
  adrc::core::Controller<double, 1, 1, 1, 1> c(g);

  double y[1] = {0.5};
  double u[1] = {0};
  // Step 1, e = 0: nu = 0.5, e_c = e + M nu = (0.25, 0.125),
  // u = -F e_c = -(2 * 0.25 + 0.125) = -0.625, inside the limits;
  // e+ = Phi e_c + Gam u = (0.25 + 0.0125 - 0.0625, 0.125) = (0.2, 0.125).
  expect_status("step 1", c.step(y, u), adrc::core::kOk);
  expect_near("step 1 u", u[0], -0.625);
  expect_near("step 1 e1", c.state()[0], 0.2);
  expect_near("step 1 e2", c.state()[1], 0.125);
  // Step 2: nu = 0.3, e_c = (0.35, 0.2), -F e_c = -0.9: saturated at u_min.
  expect_status("step 2", c.step(y, u), adrc::core::kSaturated);
  expect_near("step 2 u", u[0], -0.8);
  // Step 3: y outside [y_min, y_max] is a fault; the last u is held.
  y[0] = 11;
  expect_status("step 3", c.step(y, u), adrc::core::kInputFault);
  expect_near("step 3 u", u[0], -0.8);

  std::printf("core_step: %s\n", failures ? "FAILED" : "ok (C++14, three steps as worked out by hand)");
  return failures ? 1 : 0;
}
