// Single-input pole placement without SLICOT: reduce (A, b) by orthogonal
// similarity to the controller-Hessenberg form (the controllability staircase
// for m = 1: U'b = beta e1, H = U'AU upper Hessenberg with nonzero
// subdiagonal), then Ackermann's formula there. The controllability matrix of
// (H, beta e1) is upper triangular with last diagonal entry
// beta h21 h32 ... h(n,n-1), so K_H = e_n' phi(H) / (beta prod h(i+1,i)),
// evaluated as a row-vector recurrence, one factor (H - p I) (or one real
// quadratic for a conjugate pair) at a time, each scaled by a subdiagonal
// entry: no controllability matrix is formed or inverted (the source of
// acker's ill conditioning). K = K_H U'. (The Hessenberg approach to SISO
// placement: G. Miminis & C. C. Paige, "An algorithm for pole assignment of
// time invariant linear systems", Int. J. Control 35(2), 1982; P. Hr.
// Petkov, N. D. Christov & M. M. Konstantinov, "A computational algorithm
// for pole assignment of linear single-input systems", IEEE TAC 29(11),
// 1984.) The gain is unique for m = 1, so place verifies it like SB01BD's.
// Refined iteratively (below).
#include <Eigen/Eigenvalues>
#include <Eigen/Householder>
#include <cmath>
#include <string>

#include "adrc/design/ctrb.hpp"
#include "check.hpp"
#include "solvers_internal.hpp"

namespace adrc::design::detail {

namespace {

Matrix hessenberg_ackermann(const char* who, const Matrix& A, const Matrix& b, const ComplexVector& poles) {
  const Eigen::Index n = A.rows();
  // P b = beta e1 (Householder), then the Hessenberg form of P A P keeps e1.
  Vector essential(n > 1 ? n - 1 : 0);
  double tau = 0, beta = 0;
  const Vector bv = b.col(0);
  bv.makeHouseholder(essential, tau, beta);
  Vector hv(n);
  hv(0) = 1;
  hv.tail(n - 1) = essential;
  const Matrix P = Matrix::Identity(n, n) - tau * hv * hv.transpose();
  const Eigen::HessenbergDecomposition<Matrix> hess(P * A * P);
  const Matrix U = P * Matrix(hess.matrixQ());
  const Matrix H = hess.matrixH();
  const double scale = std::max(A.norm(), b.norm());
  const auto sub = [&](Eigen::Index i) { return H(i + 1, i); };  // h(i+2, i+1), 1-based
  if (!(std::abs(beta) > kRankRtol * scale))
    fail(who, "the input vector is numerically zero (||b|| = " + format_number(b.norm()) + ")");
  for (Eigen::Index i = 0; i + 1 < n; ++i)
    if (!(std::abs(sub(i)) > kRankRtol * scale))
      fail(who, "(A, b) is not controllable to working precision: the controller-Hessenberg form has a "
                "subdiagonal entry " + format_number(sub(i)) + " (staircase step " + std::to_string(i + 1) +
                    "); A = " + format(A) + ", b = " + format(b));
  // w' = e_n' phi(H) / (prod of the subdiagonal), the t-th factor scaled by
  // h(n-t+1, n-t) (t = 1 .. n-1) so that w stays O(1).
  Eigen::RowVectorXd w = Eigen::RowVectorXd::Unit(n, n - 1);
  Eigen::Index t = 0;
  const auto divide = [&]() {
    ++t;
    if (t <= n - 1) w /= sub(n - 1 - t);
  };
  for (Eigen::Index i = 0; i < n; ++i) {
    const std::complex<double> p = poles(i);
    if (p.imag() == 0) {
      w = w * H - p.real() * w;
      divide();
    } else {  // (H - p)(H - conj p) = H^2 - 2 Re p H + |p|^2 I
      const Eigen::RowVectorXd wh = w * H;
      w = wh * H - 2 * p.real() * wh + std::norm(p) * w;
      divide();
      divide();
      ++i;  // its conjugate follows (split_conjugates)
    }
  }
  return (w / beta) * U.transpose();
}

}  // namespace

// Then iterative refinement: the same formula on A - bK, whose poles are
// already close to the requested ones, gives a small correction dK computed
// to a small relative error: K + dK. Two steps reduce the formula's rounding
// (which grows with ||phi(H)||) to that of forming A - bK.
Matrix place_siso(const char* who, const Matrix& A, const Matrix& b, const ComplexVector& poles) {
  Matrix K = hessenberg_ackermann(who, A, b, poles);
  for (int step = 0; step < 2; ++step) K += hessenberg_ackermann(who, A - b * K, b, poles);
  return K;
}

}  // namespace adrc::design::detail
