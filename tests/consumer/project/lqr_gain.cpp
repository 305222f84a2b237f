// adrc::design from outside the project: lqr (the CARE, SLICOT) on the
// double integrator x1' = x2, x2' = u, against its closed form.
//
// With Q = diag(q1, q2), R = r and P = [p1 p2; p2 p3], the CARE's entries
// give p2 = sqrt(q1 r) (1,1), p3 = sqrt(r (q2 + 2 p2)) (2,2), so
// K = B'P / r = [sqrt(q1 / r), sqrt((q2 + 2 sqrt(q1 r)) / r)].
// q1 = 8, q2 = 2, r = 2: K = [2, sqrt(5)].
#include <cmath>
#include <cstdio>

#include "adrc/design/lqr.hpp"

int main() {
  using adrc::design::Matrix;
  Matrix A(2, 2), B(2, 1), Q(2, 2), R(1, 1);
  A << 0, 1, 0, 0;
  B << 0, 1;
  Q << 8, 0, 0, 2;
  R << 2;
  const adrc::design::LqrResult lq = adrc::design::lqr(A, B, Q, R);
  const double want[2] = {2.0, std::sqrt(5.0)};
  // The problem is well conditioned (cond(P) ~ 5): the solver's K agrees with
  // the closed form to ~1e-15; 1e-10 leaves room for LAPACK builds and still
  // fails on any wrong gain.
  if (lq.K.rows() != 1 || lq.K.cols() != 2) {
    std::printf("FAIL K is %dx%d, expected 1x2\n", int(lq.K.rows()), int(lq.K.cols()));
    return 1;
  }
  int failures = 0;
  for (int j = 0; j < 2; ++j) {
    if (!(std::fabs(lq.K(0, j) - want[j]) <= 1e-10 * want[j])) {
      std::printf("FAIL K(0,%d) = %.17g, expected %.17g\n", j, lq.K(0, j), want[j]);
      ++failures;
    }
  }
  std::printf("lqr_gain: K = [%.15g, %.15g] %s\n", lq.K(0, 0), lq.K(0, 1),
              failures ? "FAILED" : "= [2, sqrt(5)], the closed form");
  return failures ? 1 : 0;
}
