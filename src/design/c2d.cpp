#include "adrc/design/c2d.hpp"

#include <cmath>
#include <unsupported/Eigen/MatrixFunctions>

#include "check.hpp"
#include "solvers_internal.hpp"

namespace adrc::design {

Discretized c2d(const Matrix& A, const Matrix& B, double Ts, C2dMethod method) {
  detail::require_square("c2d", "A", A);
  detail::require_finite("c2d", "A", A);
  const Eigen::Index n = A.rows(), m = B.cols();
  detail::require_shape("c2d", "B", B, n, m);
  detail::require_finite("c2d", "B", B);
  if (!std::isfinite(Ts) || !(Ts > 0))
    detail::fail("c2d", "Ts must be finite and > 0, got Ts = " + detail::format_number(Ts));

  Discretized d;
  switch (method) {
    case C2dMethod::zoh: {
      // Van Loan: exp([[A, B], [0, 0]] Ts) = [[Ad, Bd], [0, I]].
      Matrix M = Matrix::Zero(n + m, n + m);
      M.topLeftCorner(n, n) = A * Ts;
      M.topRightCorner(n, m) = B * Ts;
      const Matrix E = M.exp();
      d.Ad = E.topLeftCorner(n, n);
      d.Bd = E.topRightCorner(n, m);
      break;
    }
    case C2dMethod::euler:
      d.Ad = Matrix::Identity(n, n) + A * Ts;
      d.Bd = B * Ts;
      break;
  }
  if (!d.Ad.allFinite() || !d.Bd.allFinite())
    detail::fail("c2d", "the discretization overflowed (A Ts too large?): A = " + detail::format(A) +
                            ", Ts = " + detail::format_number(Ts));
  return d;
}

}  // namespace adrc::design
