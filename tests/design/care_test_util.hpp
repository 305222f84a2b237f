// Checks shared by the care / dare tests (test_care*.cpp): entrywise and
// independent relative residuals, and what every returned solution must
// satisfy.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>

#include "adrc/design/care.hpp"
#include "adrc/design/types.hpp"

namespace adrc::design::test {

// Largest entrywise relative error over the nonzero entries of ref.
inline double max_entry_rel(const Matrix& X, const Matrix& ref) {
  double e = 0;
  for (Eigen::Index i = 0; i < ref.rows(); ++i)
    for (Eigen::Index j = 0; j < ref.cols(); ++j)
      if (ref(i, j) != 0) e = std::max(e, std::abs(X(i, j) - ref(i, j)) / std::abs(ref(i, j)));
  return e;
}

// The relative residuals of care.hpp, written out independently of the
// library (full-pivoting LU for the solves, where the library uses Cholesky):
// ||Riccati(X)||_F / sum of the terms' Frobenius norms.
inline double care_residual(const Matrix& A, const Matrix& B, const Matrix& Q, const Matrix& R, const Matrix& X) {
  const Matrix AtX = A.transpose() * X;
  const Matrix XGX = (B.transpose() * X).transpose() * R.fullPivLu().solve(B.transpose() * X);
  return (AtX + X * A - XGX + Q).norm() / (AtX.norm() + (X * A).norm() + XGX.norm() + Q.norm());
}
inline double dare_residual(const Matrix& A, const Matrix& B, const Matrix& Q, const Matrix& R, const Matrix& X) {
  const Matrix AtXA = A.transpose() * X * A;
  const Matrix BtXA = B.transpose() * X * A;
  const Matrix corr = BtXA.transpose() * (R + B.transpose() * X * B).fullPivLu().solve(BtXA);
  return (AtXA - X - corr + Q).norm() / (AtXA.norm() + X.norm() + corr.norm() + Q.norm());
}

inline double cond(const Matrix& M) {
  const Eigen::JacobiSVD<Matrix> svd(M);
  return svd.singularValues()(0) / svd.singularValues()(svd.singularValues().size() - 1);
}

// What every returned solution must satisfy, checked from the outside: X
// symmetric, the reported residual is the residual of X and within
// kRiccatiResidualTol, G = R^{-1}B'X (CARE) or (R + B'XB)^{-1}B'XA (DARE),
// poles = eig(A - BG), all stable. The two evaluations of the residual and
// of G differ by the rounding of the solve with R (or R + B'XB), whose
// relative error is bounded by ~ cond * eps: tolerances 10 cond eps, plus
// 1e-14 absolute for the residual's own rounding.
inline void expect_valid(const RiccatiSolution& s, const Matrix& A, const Matrix& B, const Matrix& Q, const Matrix& R,
                         bool discrete) {
  const Eigen::Index n = A.rows();
  ASSERT_EQ(s.X.rows(), n);
  ASSERT_EQ(s.X.cols(), n);
  ASSERT_EQ(s.K.rows(), B.cols());
  ASSERT_EQ(s.K.cols(), n);
  ASSERT_EQ(s.poles.size(), n);
  EXPECT_EQ((s.X - s.X.transpose()).norm(), 0.0) << "X is returned symmetrized";
  const Matrix Rk = discrete ? Matrix(R + B.transpose() * s.X * B) : R;
  const double tol = 10 * cond(Rk) * std::numeric_limits<double>::epsilon();
  const double res = discrete ? dare_residual(A, B, Q, R, s.X) : care_residual(A, B, Q, R, s.X);
  EXPECT_LE(s.residual, kRiccatiResidualTol);
  EXPECT_NEAR(s.residual, res, 1e-14 + tol);
  const Matrix G = Rk.fullPivLu().solve(discrete ? Matrix(B.transpose() * s.X * A) : Matrix(B.transpose() * s.X));
  EXPECT_LE((s.K - G).norm(), tol * G.norm() + 1e-300);
  const Eigen::VectorXcd eig = Eigen::EigenSolver<Matrix>(A - B * s.K, false).eigenvalues();
  for (Eigen::Index i = 0; i < n; ++i) {
    if (discrete)
      EXPECT_LT(std::abs(eig(i)), 1.0);
    else
      EXPECT_LT(eig(i).real(), 0.0);
  }
  // poles is the spectrum of A - BG: compare both sorted by (Re, Im).
  auto sorted = [](Eigen::VectorXcd v) {
    std::sort(v.data(), v.data() + v.size(), [](auto a, auto b) {
      return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag();
    });
    return v;
  };
  const Eigen::VectorXcd a = sorted(s.poles), b = sorted(eig);
  EXPECT_LE((a - b).norm(), 1e-9 * (1 + b.norm()));
}

}  // namespace adrc::design::test
