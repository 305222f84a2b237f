// dare on the DAREX benchmark collection: P. Benner, A.J. Laub, V. Mehrmann,
// "A collection of benchmark examples for the numerical solution of algebraic
// Riccati equations II: discrete-time case", TU Chemnitz-Zwickau, SPC 95_23
// (1995), SLICOT BB02AD; numbering as there (Example g.k = group g, number
// k). Reference values are the published solutions and closed forms derived
// in the comments. The data below are built from the report's formulas;
// during development they were compared with the output of SLICOT 5.0's
// BB02AD and agree exactly.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "care_test_util.hpp"
#include "matrix_util.hpp"
#include "adrc/design/care.hpp"

namespace adrc::design {
namespace {

using namespace test;
using ::testing::HasSubstr;

// DAREX 1.3 (Jonckheere 1981): A = [[0, 1], [0, 0]], B = [0; 1], R = 1,
// Q = [[1, 2], [2, 4]] (rank 1). With A'XA = diag(0, x11), B'XA = [0, x12],
// B'XB = x22: x11 = q11 = 1, x12 = q12 = 2 and
// x22 = x11 - x12^2 / (1 + x22) + q22, i.e. x22^2 - 4 x22 - 1 = 0,
// x22 = 2 + sqrt 5 (as published). Well conditioned: 1e-14.
TEST(DareDarex, Ex1_3_Jonckheere1981) {
  const Matrix A = mat(2, 2, {0, 1, 0, 0}), B = mat(2, 1, {0, 1}), Q = mat(2, 2, {1, 2, 2, 4}), R = scalar(1);
  const RiccatiSolution s = dare(A, B, Q, R);
  EXPECT_LE(rel(s.X, mat(2, 2, {1, 2, 2, 2 + std::sqrt(5.0)})), 1e-14);
  expect_valid(s, A, B, Q, R, true);
}

// DAREX 1.4 (Sun 1998), the DAREX example with an indefinite Q = diag(1e5,
// 1e3, -10): A = [[0, 0.1, 0], [0, 0, 0.01], [0, 0, 0]], B = [e1, e3],
// R = diag(0, 1), published X = diag(1e5, 1e3, 0). Its R is singular, which
// dare does not accept (R must be positive definite): refused, naming R.
// (The indefinite-Q DARE itself is covered by DareIndefiniteQ in
// test_care.cpp and the random cases of tests/python/test_care_indefinite.py.)
TEST(DareDarex, Ex1_4_Sun1998_SingularRRefused) {
  const Matrix A = mat(3, 3, {0, 0.1, 0, 0, 0, 0.01, 0, 0, 0}), B = mat(3, 2, {1, 0, 0, 0, 0, 1}),
               Q = mat(3, 3, {1e5, 0, 0, 0, 1e3, 0, 0, 0, -10}), R = mat(2, 2, {0, 0, 0, 1});
  EXPECT_THAT(error_of([&] { dare(A, B, Q, R); }),
              HasSubstr("dare: R must be symmetric positive definite, got smallest eigenvalue 0"));
}

// DAREX 2.1 (Laub 1979, Ex. 2, discrete): the data of CAREX 1.2 with R = eps.
// Published X = (1 + sqrt(1 + 4 eps)) / 2 [[9, 6], [6, 4]] (the golden ratio
// times Q at eps = 1). At eps = 1 well conditioned: 1e-13 (measured 4e-15).
// As eps grows the closed-loop pole moves to 1 - 1/sqrt(eps) (0.999 at
// eps = 1e6) and X's sensitivity grows with it: with a residual of 5e-15 the
// error is 7e-13 there, so 1e-11.
TEST(DareDarex, Ex2_1_Laub1979Ex2) {
  for (const double eps : {1.0, 1e6}) {
    const Matrix A = mat(2, 2, {4, 3, -4.5, -3.5}), B = mat(2, 1, {1, -1}), Q = mat(2, 2, {9, 6, 6, 4}),
                 R = scalar(eps);
    const RiccatiSolution s = dare(A, B, Q, R);
    EXPECT_LE(rel(s.X, 0.5 * (1 + std::sqrt(1 + 4 * eps)) * Q), eps == 1.0 ? 1e-13 : 1e-11) << "eps = " << eps;
    expect_valid(s, A, B, Q, R, true);
  }
}

// DAREX 2.3: increasingly badly scaled as eps -> oo: A = [[0, eps], [0, 0]],
// B = [0; 1], Q = I, R = 1. With A'XA = diag(0, eps^2 x11), B'XA =
// [0, eps x12]: x11 = 1, x12 = 0 and x22 = 1 + eps^2 (published). 1e-12
// entrywise (X spans 1 ... 1e12).
TEST(DareDarex, Ex2_3_BadlyScaled) {
  for (const double eps : {1.0, 1e6}) {
    const Matrix A = mat(2, 2, {0, eps, 0, 0}), B = mat(2, 1, {0, 1}), Q = Matrix::Identity(2, 2),
                 R = scalar(1);
    const RiccatiSolution s = dare(A, B, Q, R);
    EXPECT_LE(max_entry_rel(s.X, mat(2, 2, {1, 0, 0, 1 + eps * eps})), 1e-12) << "eps = " << eps;
    EXPECT_LE(std::abs(s.X(0, 1)), 1e-12 * s.X.norm());
    expect_valid(s, A, B, Q, R, true);
  }
}

// DAREX 2.4 (Petkov et al. 1989): A = V diag(0, 1, 3) V with V = I - (2/3) 11',
// B = I, R = eps I, Q = eps V V = eps I. In the basis V the DARE decouples into
// scalar DAREs (b = 1, q = r = eps): x_k from the closed form of
// DareClosedForm.Scalar, X = V diag(x_k) V. 1e-13 relative (well
// conditioned; X scales with eps).
TEST(DareDarex, Ex2_4_Petkov1989) {
  for (const double eps : {1.0, 1e6}) {
    const Matrix V = Matrix::Identity(3, 3) - (2.0 / 3.0) * Matrix::Ones(3, 3);
    const Eigen::Vector3d a(0, 1, 3);
    const Matrix A = V * a.asDiagonal() * V, B = Matrix::Identity(3, 3), R = eps * Matrix::Identity(3, 3),
                 Q = V * (eps * Matrix::Identity(3, 3)) * V;
    const RiccatiSolution s = dare(A, B, Q, R);
    Eigen::Vector3d x;
    for (int k = 0; k < 3; ++k) {
      const double p = eps * (a(k) * a(k) - 1) + eps;
      x(k) = (p + std::sqrt(p * p + 4 * eps * eps)) / 2;
    }
    EXPECT_LE(rel(s.X, V * x.asDiagonal() * V), 1e-13) << "eps = " << eps;
    expect_valid(s, A, B, Q, R, true);
  }
}

// DAREX 4.1 (Pappas et al. 1980, Ex. 3): A = upper shift (n x n), B = e_n,
// Q = I, R = 1. Published X = diag(1, 2, ..., n): then B'XA = n e_n'A = 0,
// so the DARE reduces to A'XA - X + I = diag(0, 1, ..., n-1) - X + I = 0.
// Well conditioned, but n = 100 means QZ on a 201-dimensional pencil, whose
// rounding grows with n (measured 2e-13): 1e-12.
TEST(DareDarex, Ex4_1_Pappas1980Ex3) {
  const int n = 100;
  Matrix A = Matrix::Zero(n, n), B = Matrix::Zero(n, 1);
  for (int i = 0; i + 1 < n; ++i) A(i, i + 1) = 1;
  B(n - 1, 0) = 1;
  const Matrix Q = Matrix::Identity(n, n), R = scalar(1);
  const RiccatiSolution s = dare(A, B, Q, R);
  const Eigen::VectorXd d = Eigen::VectorXd::LinSpaced(n, 1, n);
  EXPECT_LE(rel(s.X, d.asDiagonal().toDenseMatrix()), 1e-12);
  expect_valid(s, A, B, Q, R, true);
}

}  // namespace
}  // namespace adrc::design
