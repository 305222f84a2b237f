#include "adrc/design/lqr.hpp"

#include <utility>

#include "solvers_internal.hpp"

namespace adrc::design {
namespace {

LqrResult from(RiccatiSolution&& s) {
  LqrResult r;
  r.K = std::move(s.K);
  r.P = std::move(s.X);
  r.poles = std::move(s.poles);
  r.residual = s.residual;
  return r;
}

}  // namespace

// The Riccati gain is the LQR gain: G = R^{-1}B'P (CARE) or
// (R + B'PB)^{-1}B'PA (DARE), and solve_riccati has verified P and A - BK.
LqrResult lqr(const Matrix& A, const Matrix& B, const Matrix& Q, const Matrix& R) {
  return from(detail::solve_riccati("lqr", false, A, B, Q, R));
}

LqrResult dlqr(const Matrix& A, const Matrix& B, const Matrix& Q, const Matrix& R) {
  return from(detail::solve_riccati("dlqr", true, A, B, Q, R));
}

}  // namespace adrc::design
