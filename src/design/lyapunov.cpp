// Lyapunov and Stein equations in Eigen only: the Bartels-Stewart method
// (Bartels & Stewart, "Solution of the matrix equation AX + XB = C", Comm.
// ACM 15(9), 1972) on the complex Schur form A = U T U*, where the
// transformed equation is solved column by column by forward substitution:
//   A'X + XA = C:    (T* + t_jj I) y_j = f_j - sum_{k<j} y_k t_kj
//   A'XA - X = C:    (t_jj T* - I) y_j = f_j - T* sum_{k<j} y_k t_kj
// with F = U* C U, Y = U* X U (A real: A' = U T* U*). O(n^3).
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>

#include "adrc/design/portable.hpp"
#include "check.hpp"
#include "solvers_internal.hpp"

namespace adrc::design {
namespace {

using cplx = std::complex<double>;
using CMatrix = Eigen::MatrixXcd;

int bartels_stewart(bool discrete, Matrix& A, Matrix& C) {
  const Eigen::Index n = A.rows();
  if (n == 0) return 0;
  const Eigen::ComplexSchur<CMatrix> schur(A.cast<cplx>());
  if (schur.info() != Eigen::Success) return -2;
  const CMatrix& T = schur.matrixT();
  const CMatrix& U = schur.matrixU();
  const CMatrix F = U.adjoint() * C.cast<cplx>() * U;
  const CMatrix Ts = T.adjoint();  // lower triangular
  // A pivot below this is treated as zero: the equation is singular to
  // working precision (l_i + l_j, or l_i l_j - 1, at rounding level).
  const double tiny = 10 * std::numeric_limits<double>::epsilon() * std::max(1.0, T.diagonal().cwiseAbs().maxCoeff());
  CMatrix Y(n, n);
  Eigen::VectorXcd rhs(n), acc(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    acc.setZero();
    for (Eigen::Index k = 0; k < j; ++k) acc += Y.col(k) * T(k, j);
    if (!discrete)
      rhs = F.col(j) - acc;
    else
      rhs = F.col(j) - Ts * acc;
    for (Eigen::Index i = 0; i < n; ++i) {
      cplx s = rhs(i);
      for (Eigen::Index l = 0; l < i; ++l) s -= (discrete ? T(j, j) * Ts(i, l) : Ts(i, l)) * Y(l, j);
      const cplx pivot = discrete ? T(j, j) * Ts(i, i) - 1.0 : Ts(i, i) + T(j, j);
      if (!(std::abs(pivot) > tiny)) return -1;
      Y(i, j) = s / pivot;
    }
  }
  const Matrix X = (U * Y * U.adjoint()).real();
  C = 0.5 * (X + X.transpose());
  return C.allFinite() ? 0 : -1;
}

Matrix lyap_checked(const char* who, bool discrete, const Matrix& A, const Matrix& Q) {
  detail::require_square(who, "A", A);
  detail::require_finite(who, "A", A);
  detail::require_shape(who, "Q", Q, A.rows(), A.rows());
  detail::require_finite(who, "Q", Q);
  detail::require_symmetric(who, "Q", Q);
  // lyap: A X + X A' = -Q is the kernel's form with A' for A.
  Matrix At = A.transpose(), X = -Q;
  if (bartels_stewart(discrete, At, X) != 0)
    detail::fail(who, std::string("the ") + (discrete ? "Stein" : "Lyapunov") +
                          " equation is singular: A has eigenvalues with " +
                          (discrete ? "l_i l_j = 1" : "l_i + l_j = 0") + "; A = " + detail::format(A));
  return X;
}

}  // namespace

namespace detail {
const LyapunovKernel kLyapunovEigen = {"Bartels-Stewart (Eigen)", &bartels_stewart};
}  // namespace detail

namespace portable {
Matrix lyap(const Matrix& A, const Matrix& Q) { return lyap_checked("lyap", false, A, Q); }
Matrix dlyap(const Matrix& A, const Matrix& Q) { return lyap_checked("dlyap", true, A, Q); }
}  // namespace portable
}  // namespace adrc::design
