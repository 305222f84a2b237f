// CARE by Laub's Schur method (A. J. Laub, "A Schur method for solving
// algebraic Riccati equations", IEEE TAC 24(6), 1979) in Eigen only: the
// complex Schur form H = U T U* of the scaled Hamiltonian, reordered so that
// the n eigenvalues with Re < 0 lead (adjacent swaps by a unitary 2x2
// rotation whose first column is the eigenvector of the second eigenvalue,
// as LAPACK ZTREXC), then X = U21 U11^{-1}. The fallback of the sign
// function (riccati_portable.cpp) for Hamiltonians with eigenvalues so close
// to the axis that its X loses symmetry (CAREX 2.8 at eps = 1e-6).
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>
#include <complex>
#include <string>

#include "check.hpp"
#include "riccati_verify.hpp"

namespace adrc::design::detail {
namespace {

using cplx = std::complex<double>;
using CMatrix = Eigen::MatrixXcd;

// Swaps T(k, k) and T(k+1, k+1), updating U.
void swap_adjacent(CMatrix& T, CMatrix& U, Eigen::Index k) {
  const cplx t12 = T(k, k + 1), d = T(k + 1, k + 1) - T(k, k);
  const double r = std::hypot(std::abs(t12), std::abs(d));
  if (r == 0) return;  // equal eigenvalues, nothing to swap
  const cplx c = t12 / r, s = d / r;
  Eigen::Matrix2cd G;
  G << c, -std::conj(s), s, std::conj(c);
  T.middleRows(k, 2) = G.adjoint() * T.middleRows(k, 2);
  T.middleCols(k, 2) = T.middleCols(k, 2) * G;
  U.middleCols(k, 2) = U.middleCols(k, 2) * G;
  T(k + 1, k) = 0;
}

}  // namespace

Matrix care_schur(const RiccatiVerifier& v, const Matrix& A, const Matrix& G, const Matrix& Q) {
  const Eigen::Index n = A.rows(), n2 = 2 * n;
  double scale = 1;
  const Matrix H = scaled_hamiltonian(A, G, Q, scale);
  Eigen::ComplexSchur<CMatrix> schur(H.cast<cplx>());
  if (schur.info() != Eigen::Success) v.fail_solver("the complex Schur form of the Hamiltonian did not converge", false);
  CMatrix T = schur.matrixT(), U = schur.matrixU();
  Eigen::Index stable = 0;
  for (Eigen::Index i = 0; i < n2; ++i)
    if (T(i, i).real() < 0) {
      for (Eigen::Index k = i - 1; k >= stable; --k) swap_adjacent(T, U, k);
      ++stable;
    }
  if (stable != n)
    v.fail_solver("no stabilizing solution exists: the Hamiltonian has " + std::to_string(stable) +
                      " eigenvalues with Re < 0 in its Schur form, not n = " + std::to_string(n),
                  true);
  const Eigen::FullPivLU<CMatrix> lu(U.topLeftCorner(n, n));
  if (!lu.isInvertible())
    v.fail_solver("no stabilizing solution exists: U11 of the ordered Schur vectors is singular", true);
  const CMatrix X = U.bottomLeftCorner(n, n) * lu.inverse();
  return scale * X.real();
}

}  // namespace adrc::design::detail
