// care / dare: closed forms, the CAREX and DAREX benchmark collections, and
// input validation.
//
// Reference values are independent of this code: closed forms derived in the
// comments, the solutions published with the benchmark collections, values
// from GNU Octave 7.3.0 with the control package 3.4.0 (`octave-cli`,
// `pkg load control; [X, L, G] = care(A, B, Q, R)`, printed with %.17g), and,
// where Octave itself is inaccurate, a 60-digit reference: Newton-Kleinman
// iteration (A_k' D + D A_k = -Res(X_k), Lyapunov equation solved by
// Kronecker product) in Python mpmath 1.2.1 at mp.dps = 60, on the double
// data, started from scipy 1.10.1's solve_continuous_are and iterated until
// ||Res||_F / ||X||_F < 1e-50; printed to 20 digits.
//
// CAREX: P. Benner, A.J. Laub, V. Mehrmann, "A collection of benchmark
// examples for the numerical solution of algebraic Riccati equations I:
// continuous-time case", TU Chemnitz-Zwickau, SPC 95_22 (1995; version 2.0,
// 1999). Numbering as in version 2.0 and SLICOT BB01AD (Example g.k = group
// g, number k): 1.x parameter-free fixed size, 2.x parameter-dependent fixed
// size, 3.x scalable, 4.x parameter-dependent scalable. DAREX: the same
// authors, "... II: discrete-time case", SPC 95_23, SLICOT BB02AD. The data
// below are built from the reports' formulas; during development they were
// compared with the output of SLICOT 5.0's BB01AD/BB02AD and agree exactly
// (CAREX 2.6's A to 1 ulp, from the evaluation order of V diag(.) V).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "matrix_util.hpp"
#include "riccati_examples.hpp"
#include "adrc/design/care.hpp"
#include "adrc/design/error.hpp"
#include "adrc/design/portable.hpp"

namespace {

using adrc::design::test::mat;
using adrc::design::test::scalar;
using adrc::design::test::rel;
using adrc::design::test::error_of;

using adrc::design::care;
using adrc::design::dare;
using adrc::design::DesignError;
using adrc::design::kRiccatiResidualTol;
using adrc::design::Matrix;
using adrc::design::RiccatiSolution;
using ::testing::HasSubstr;

const double kPi = std::acos(-1.0);



// Largest entrywise relative error over the nonzero entries of ref.
double max_entry_rel(const Matrix& X, const Matrix& ref) {
  double e = 0;
  for (Eigen::Index i = 0; i < ref.rows(); ++i)
    for (Eigen::Index j = 0; j < ref.cols(); ++j)
      if (ref(i, j) != 0) e = std::max(e, std::abs(X(i, j) - ref(i, j)) / std::abs(ref(i, j)));
  return e;
}

// The relative residuals of care.hpp, written out independently of the
// library (full-pivoting LU for the solves, where the library uses Cholesky):
// ||Riccati(X)||_F / sum of the terms' Frobenius norms.
double care_residual(const Matrix& A, const Matrix& B, const Matrix& Q, const Matrix& R, const Matrix& X) {
  const Matrix AtX = A.transpose() * X;
  const Matrix XGX = (B.transpose() * X).transpose() * R.fullPivLu().solve(B.transpose() * X);
  return (AtX + X * A - XGX + Q).norm() / (AtX.norm() + (X * A).norm() + XGX.norm() + Q.norm());
}
double dare_residual(const Matrix& A, const Matrix& B, const Matrix& Q, const Matrix& R, const Matrix& X) {
  const Matrix AtXA = A.transpose() * X * A;
  const Matrix BtXA = B.transpose() * X * A;
  const Matrix corr = BtXA.transpose() * (R + B.transpose() * X * B).fullPivLu().solve(BtXA);
  return (AtXA - X - corr + Q).norm() / (AtXA.norm() + X.norm() + corr.norm() + Q.norm());
}

double cond(const Matrix& M) {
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
void expect_valid(const RiccatiSolution& s, const Matrix& A, const Matrix& B, const Matrix& Q, const Matrix& R,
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

// ---------------------------------------------------------------------------
// Closed forms
// ---------------------------------------------------------------------------

// Scalar CARE 2 a x - (b^2 / r) x^2 + q = 0: the stabilizing (positive) root
// is x = r (a + sqrt(a^2 + b^2 q / r)) / b^2, with closed loop
// a - b^2 x / r = -sqrt(a^2 + b^2 q / r). Well conditioned for these data:
// 1e-14 relative is a few ulps of headroom over double rounding.
TEST(CareClosedForm, Scalar) {
  struct Case { double a, b, q, r; };
  for (const Case c : {Case{1, 1, 1, 1}, Case{-2, 0.5, 3, 0.1}, Case{0, 2, 5, 7}, Case{10, 1, 1e-3, 1},
                       Case{-1e-3, 3, 1e2, 1e2}}) {
    const Matrix A = scalar(c.a), B = scalar(c.b), Q = scalar(c.q), R = scalar(c.r);
    const RiccatiSolution s = care(A, B, Q, R);
    const double x = c.r * (c.a + std::sqrt(c.a * c.a + c.b * c.b * c.q / c.r)) / (c.b * c.b);
    EXPECT_NEAR(s.X(0, 0), x, 1e-14 * x) << c.a << " " << c.b << " " << c.q << " " << c.r;
    EXPECT_NEAR(s.poles(0).real(), -std::sqrt(c.a * c.a + c.b * c.b * c.q / c.r), 1e-13 * (1 + std::abs(c.a)));
    EXPECT_EQ(s.poles(0).imag(), 0.0);
    expect_valid(s, A, B, Q, R, false);
  }
}

// Two inputs, A = 0, B = I, Q = I: the CARE reads X R^{-1} X = I, so with a
// diagonal R = diag(r1, r2) the stabilizing solution is X = diag(sqrt r1,
// sqrt r2) and A - BG = -diag(1/sqrt r1, 1/sqrt r2). A full R = V diag V'
// (V a rotation) gives X = V diag(sqrt) V'. This is the small-CARE path with
// G = B R^{-1} B' formed from R's Cholesky factor (m > 1). Well conditioned:
// 1e-14 relative.
TEST(CareClosedForm, TwoInputsIntegrators) {
  const double c = std::cos(0.3), sn = std::sin(0.3);
  const Matrix V = mat(2, 2, {c, -sn, sn, c});
  for (const Matrix& D : {mat(2, 2, {1, 0, 0, 4}), mat(2, 2, {0.25, 0, 0, 9})}) {
    const Matrix R = V * D * V.transpose();
    const Matrix X = V * D.cwiseSqrt() * V.transpose();
    const Matrix A = Matrix::Zero(2, 2), B = Matrix::Identity(2, 2), Q = Matrix::Identity(2, 2);
    const RiccatiSolution s = care(A, B, Q, 0.5 * (R + R.transpose()));
    EXPECT_LE(rel(s.X, X), 1e-14);
    expect_valid(s, A, B, Q, 0.5 * (R + R.transpose()), false);
    std::vector<double> re = {s.poles(0).real(), s.poles(1).real()};
    std::vector<double> want = {-1 / std::sqrt(D(0, 0)), -1 / std::sqrt(D(1, 1))};
    std::sort(re.begin(), re.end());
    std::sort(want.begin(), want.end());
    EXPECT_NEAR(re[0], want[0], 1e-14 * std::abs(want[0]));
    EXPECT_NEAR(re[1], want[1], 1e-14 * std::abs(want[1]));
  }
}

// Scalar DARE a^2 x - x - a^2 b^2 x^2 / (r + b^2 x) + q = 0. Multiplying by
// (r + b^2 x): b^2 x^2 - (r (a^2 - 1) + q b^2) x - q r = 0, whose positive
// root is the stabilizing solution (q > 0):
//   x = (r (a^2 - 1) + q b^2 + sqrt((r (a^2 - 1) + q b^2)^2 + 4 b^2 q r)) / (2 b^2).
TEST(DareClosedForm, Scalar) {
  struct Case { double a, b, q, r; };
  for (const Case c : {Case{1, 1, 1, 1}, Case{0.5, 2, 3, 0.1}, Case{1.5, 0.3, 0.2, 4}, Case{-3, 1, 1, 1e-2},
                       Case{0, 1, 2, 1}}) {
    const Matrix A = scalar(c.a), B = scalar(c.b), Q = scalar(c.q), R = scalar(c.r);
    const RiccatiSolution s = dare(A, B, Q, R);
    const double p = c.r * (c.a * c.a - 1) + c.q * c.b * c.b;
    const double x = (p + std::sqrt(p * p + 4 * c.b * c.b * c.q * c.r)) / (2 * c.b * c.b);
    EXPECT_NEAR(s.X(0, 0), x, 1e-13 * x) << c.a << " " << c.b << " " << c.q << " " << c.r;
    const double g = c.b * x * c.a / (c.r + c.b * c.b * x);
    EXPECT_NEAR(s.K(0, 0), g, 1e-13 * (1 + std::abs(g)));
    expect_valid(s, A, B, Q, R, true);
  }
}

// Scalar CARE with q < 0 (the general Riccati equation): the same roots,
// x = r (a + sqrt(d)) / b^2 with d = a^2 + b^2 q / r, stabilizing (closed
// loop -sqrt(d)) iff d > 0; x < 0 for a < 0. For a < 0 the reference uses
// the cancellation-free form x = q / (sqrt(d) - a). The Hamiltonian's
// eigenvalues are +-sqrt(d), at least 0.45 from the axis here, so X is well
// conditioned: 1e-13 relative.
TEST(CareIndefiniteQ, ScalarClosedForm) {
  struct Case { double a, b, q, r; };
  for (const Case c : {Case{2, 1, -3, 1}, Case{-2, 1, -3, 1}, Case{1, 2, -0.2, 1}, Case{-5, 0.5, -80, 1},
                       Case{0.5, 3, -0.01, 2}}) {
    const Matrix A = scalar(c.a), B = scalar(c.b), Q = scalar(c.q), R = scalar(c.r);
    const RiccatiSolution s = care(A, B, Q, R);
    const double d = c.a * c.a + c.b * c.b * c.q / c.r;
    const double x = c.a >= 0 ? c.r * (c.a + std::sqrt(d)) / (c.b * c.b) : c.q / (std::sqrt(d) - c.a);
    EXPECT_NEAR(s.X(0, 0), x, 1e-13 * std::abs(x)) << c.a << " " << c.b << " " << c.q << " " << c.r;
    EXPECT_NEAR(s.poles(0).real(), -std::sqrt(d), 1e-13 * (1 + std::abs(c.a)));
    expect_valid(s, A, B, Q, R, false);
  }
}

// d = a^2 + b^2 q / r <= 0: the Hamiltonian's eigenvalues +-sqrt(d) lie on
// the imaginary axis (+-i at d = -1, +-2i at d = -4), and no real X
// makes a - b^2 x / r < 0. (A, B) is controllable: refused as "no
// stabilizing solution", naming the eigenvalue on the axis.
TEST(CareIndefiniteQ, NoStabilizingSolutionRefused) {
  for (const double q : {-2.0, -5.0}) {
    const std::string msg = error_of([q] { care(scalar(1), scalar(1), scalar(q), scalar(1)); });
    if (adrc::design::kWithSlicot) {
      EXPECT_THAT(msg, HasSubstr("care: SB02OD failed with INFO = 5"));
    }
    EXPECT_THAT(msg, HasSubstr("no stabilizing solution exists"));
    EXPECT_THAT(msg, HasSubstr("Hamiltonian's eigenvalue closest to the imaginary axis is"));
  }
  EXPECT_THAT(error_of([] { care(scalar(1), scalar(1), scalar(-2), scalar(1)); }), HasSubstr("is 0+1j (|Re| = "));
}

// Scalar DARE with q < 0: the roots of b^2 x^2 - p x - q r = 0,
// p = r (a^2 - 1) + q b^2 (DareClosedForm.Scalar), computed without
// cancellation (x1 = (p + sign(p) sqrt(disc)) / (2 b^2), x2 = -q r / (b^2 x1));
// the stabilizing one has |a r / (r + b^2 x)| < 1. At (0.5, 1, -10, 1) it is
// x = -9.72 with r + b^2 x = -8.72 < 0: the general DARE's R + B'XB need not
// be positive definite, only nonsingular. Closed-loop poles <= 0.61 in
// modulus, well conditioned: 1e-13 relative.
TEST(DareIndefiniteQ, ScalarClosedForm) {
  struct Case { double a, b, q, r; };
  for (const Case c : {Case{0.5, 1, -10, 1}, Case{2, 1, -0.5, 1}, Case{3, 0.5, -1, 2}, Case{-1.5, 1, -0.2, 3}}) {
    const Matrix A = scalar(c.a), B = scalar(c.b), Q = scalar(c.q), R = scalar(c.r);
    const RiccatiSolution s = dare(A, B, Q, R);
    const double b2 = c.b * c.b, p = c.r * (c.a * c.a - 1) + c.q * b2, disc = p * p + 4 * b2 * c.q * c.r;
    ASSERT_GT(disc, 0);
    const double x1 = (p + std::copysign(std::sqrt(disc), p)) / (2 * b2), x2 = -c.q * c.r / (b2 * x1);
    const auto stable = [&](double x) { return std::abs(c.a * c.r / (c.r + b2 * x)) < 1; };
    ASSERT_NE(stable(x1), stable(x2));
    const double x = stable(x1) ? x1 : x2;
    EXPECT_NEAR(s.X(0, 0), x, 1e-13 * std::abs(x)) << c.a << " " << c.b << " " << c.q << " " << c.r;
    expect_valid(s, A, B, Q, R, true);
  }
}

// Two inputs, R + B'XB indefinite at the solution: the scalar DAREs
// (a, q) = (0.5, -10) and (2, -0.5) of DareIndefiniteQ.ScalarClosedForm
// (b = r = 1), rotated: A = V diag(a) V', B = V, Q = V diag(q) V', R = I,
// so X = V diag(x) V' and R + B'XB = diag(1 + x) = diag(-8.72, 3.28). The
// gain then comes from an LU solve (Cholesky fails). 1e-13 relative.
TEST(DareIndefiniteQ, TwoInputsIndefiniteRPlusBXB) {
  const double c = std::cos(0.7), sn = std::sin(0.7);
  const Matrix V = mat(2, 2, {c, -sn, sn, c});
  const Eigen::Vector2d a(0.5, 2), q(-10, -0.5);
  Eigen::Vector2d x;
  for (int k = 0; k < 2; ++k) {
    const double p = a(k) * a(k) - 1 + q(k), disc = p * p + 4 * q(k);
    const double x1 = (p + std::copysign(std::sqrt(disc), p)) / 2, x2 = -q(k) / x1;
    x(k) = std::abs(a(k) / (1 + x1)) < 1 ? x1 : x2;
  }
  const Matrix A = V * a.asDiagonal() * V.transpose(), B = V, R = Matrix::Identity(2, 2);
  const Matrix Q0 = V * q.asDiagonal() * V.transpose(), Q = 0.5 * (Q0 + Q0.transpose());
  const RiccatiSolution s = dare(A, B, Q, R);
  EXPECT_LE(rel(s.X, V * x.asDiagonal() * V.transpose()), 1e-13);
  expect_valid(s, A, B, Q, R, true);
  const Eigen::VectorXd e = Eigen::SelfAdjointEigenSolver<Matrix>(R + B.transpose() * s.X * B).eigenvalues();
  EXPECT_LT(e(0), 0.0);
  EXPECT_GT(e(1), 0.0);
}

// p^2 + 4 b^2 q r < 0 (a = 1, q = -1, b = r = 1: p = -1, disc = -3): no
// real solution; the symplectic pencil's eigenvalues (1 +- i sqrt 3) / 2 lie
// on the unit circle.
TEST(DareIndefiniteQ, NoStabilizingSolutionRefused) {
  const std::string msg = error_of([] { dare(scalar(1), scalar(1), scalar(-1), scalar(1)); });
  EXPECT_THAT(msg, HasSubstr("dare: "));
  EXPECT_THAT(msg, HasSubstr("no stabilizing solution"));
  EXPECT_THAT(msg, HasSubstr("symplectic pencil's eigenvalue closest to the unit circle is 0.5"));
}

// ---------------------------------------------------------------------------
// CAREX, group 1: parameter-free, fixed size
// ---------------------------------------------------------------------------

// CAREX 1.1 (Laub 1979, Ex. 1), the double integrator with Q = diag(1, 2),
// R = 1. Published solution X = [[2, 1], [1, 2]]. Well conditioned: 1e-14.
TEST(CareCarex, Ex1_1_Laub1979Ex1) {
  const Matrix A = mat(2, 2, {0, 1, 0, 0}), B = mat(2, 1, {0, 1}), Q = mat(2, 2, {1, 0, 0, 2}), R = scalar(1);
  const RiccatiSolution s = care(A, B, Q, R);
  EXPECT_LE(rel(s.X, mat(2, 2, {2, 1, 1, 2})), 1e-14);
  EXPECT_LE(s.residual, 1e-14);  // a few ulps of the terms
  expect_valid(s, A, B, Q, R, false);
}

// CAREX 1.2 (Laub 1979, Ex. 2), uncontrollable-unobservable data: A has
// eigenvalues 1 and -1/2. Published X = (1 + sqrt 2) [[9, 6], [6, 4]].
// Well conditioned: 1e-14.
TEST(CareCarex, Ex1_2_Laub1979Ex2) {
  const Matrix A = mat(2, 2, {4, 3, -4.5, -3.5}), B = mat(2, 1, {1, -1}), Q = mat(2, 2, {9, 6, 6, 4}),
               R = scalar(1);
  const RiccatiSolution s = care(A, B, Q, R);
  EXPECT_LE(rel(s.X, (1 + std::sqrt(2.0)) * Q), 1e-14);
  EXPECT_LE(s.residual, 1e-14);  // a few ulps of the terms (~ 5 * 2.2e-16)
  expect_valid(s, A, B, Q, R, false);
}

// ---------------------------------------------------------------------------
// CAREX, group 2: parameter-dependent, fixed size
// ---------------------------------------------------------------------------

// CAREX 2.1 (Arnold/Laub 1984, Ex. 1): A = diag(1, -2), B = [eps; 0],
// Q = [[1, 1], [1, 1]], R = 1; (A, B) becomes unstabilizable as eps -> 0.
// Entrywise (G = diag(eps^2, 0)):
//   (1,1): 2 x11 - eps^2 x11^2 + 1 = 0  ->  x11 = (1 + sqrt(1 + eps^2)) / eps^2
//   (1,2): -x12 - eps^2 x11 x12 + 1 = 0 ->  x12 = 1 / (1 + eps^2 x11)
//   (2,2): -4 x22 - eps^2 x12^2 + 1 = 0 ->  x22 = (1 - eps^2 x12^2) / 4
// At eps = 1e-6, SB02OD's Schur vectors are ill-conditioned (rcond 1.5e-12):
// its X has a relative residual of 4e-6 and a relative error of 8e-6 (Octave's
// care, the same routine without refinement, returns X11 = 2000015788953.991
// instead of 2000000000000.5). The Newton refinement in care.cpp brings the
// error to rounding level; 1e-10 entrywise fails without it.
TEST(CareCarex, Ex2_1_ArnoldLaub1984Ex1) {
  for (const double eps : {1.0, 1e-6}) {
    const Matrix A = mat(2, 2, {1, 0, 0, -2}), B = mat(2, 1, {eps, 0}), Q = mat(2, 2, {1, 1, 1, 1}),
                 R = scalar(1);
    const RiccatiSolution s = care(A, B, Q, R);
    const double e2 = eps * eps;
    const double x11 = (1 + std::sqrt(1 + e2)) / e2, x12 = 1 / (1 + e2 * x11), x22 = (1 - e2 * x12 * x12) / 4;
    EXPECT_LE(max_entry_rel(s.X, mat(2, 2, {x11, x12, x12, x22})), 1e-10) << "eps = " << eps;
    EXPECT_LE(s.residual, 1e-12);
    expect_valid(s, A, B, Q, R, false);
  }
}

// CAREX 2.2 (Arnold/Laub 1984, Ex. 3): the control weighting R = [[1 + eps,
// 1], [1, 1]] becomes singular as eps -> 0; eps = 1e-8 gives cond(R) = 4e8.
// Q = C'C with C = [10, 100]. No closed form.
//   60-digit reference (see top): X = [[74.700062938388359661,
//   829.9560093138179201], [829.9560093138179201, 9221.3602958296080013]].
//   Octave care: X = [[74.700062726884198, 829.95600754794737],
//   [829.95600754794737, 9221.360281085661]], relative residual 1.5e-6,
//   i.e. above kRiccatiResidualTol; that is where care.cpp refines.
// Tolerances: 1e-10 against the reference (measured 2e-12: the refined X is
// as accurate as the data's conditioning allows, cond(R) = 4e8 enters only
// through the solves with R); 1e-8 against Octave (its own error is 1.6e-9).
TEST(CareCarex, Ex2_2_ArnoldLaub1984Ex3) {
  const double eps = 1e-8;
  const Matrix A = mat(2, 2, {-0.1, 0, 0, -0.02}), B = mat(2, 2, {0.1, 0, 0.001, 0.01});
  const Matrix C = mat(1, 2, {10, 100});
  const Matrix Q = C.transpose() * C, R = mat(2, 2, {1 + eps, 1, 1, 1});
  const RiccatiSolution s = care(A, B, Q, R);
  const Matrix ref = mat(2, 2, {74.700062938388359661, 829.9560093138179201, 829.9560093138179201,
                                9221.3602958296080013});
  const Matrix octave = mat(2, 2, {74.700062726884198, 829.95600754794737, 829.95600754794737, 9221.360281085661});
  EXPECT_LE(rel(s.X, ref), 1e-10);
  EXPECT_LE(rel(s.X, octave), 1e-8);
  EXPECT_LE(s.residual, 1e-12);
  expect_valid(s, A, B, Q, R, false);
}

// CAREX 2.3 (Kenney/Laub/Wette 1989, Ex. 2): A = [[0, eps], [0, 0]], B = [0; 1],
// Q = I, R = 1; ill conditioned as eps -> oo. Entrywise:
//   (1,1): 1 - x12^2 = 0 -> x12 = 1;  (1,2): eps x11 - x12 x22 = 0;
//   (2,2): 2 eps x12 - x22^2 + 1 = 0 -> x22 = sqrt(1 + 2 eps), x11 = x22 / eps.
// SB02OD alone is off by 4e-11 at eps = 1e6 (Octave too); after refinement
// the error is at rounding level, so 1e-12 entrywise.
TEST(CareCarex, Ex2_3_KenneyLaubWette1989Ex2) {
  for (const double eps : {1.0, 1e6}) {
    const Matrix A = mat(2, 2, {0, eps, 0, 0}), B = mat(2, 1, {0, 1}), Q = Matrix::Identity(2, 2),
                 R = scalar(1);
    const RiccatiSolution s = care(A, B, Q, R);
    const double x22 = std::sqrt(1 + 2 * eps);
    EXPECT_LE(max_entry_rel(s.X, mat(2, 2, {x22 / eps, 1, 1, x22})), 1e-12) << "eps = " << eps;
    expect_valid(s, A, B, Q, R, false);
  }
}

// CAREX 2.4 (Bai/Qian 1994): A = [[1 + eps, 1], [1, 1 + eps]], B = R = I,
// Q = eps^2 I; the Hamiltonian is ill conditioned as eps -> 0. A is symmetric
// with eigenvectors (1, 1)/sqrt2 (eigenvalue 2 + eps) and (1, -1)/sqrt2 (eps),
// so X decouples into scalar CAREs 2 l x - x^2 + eps^2 = 0:
//   x = l + sqrt(l^2 + eps^2),  X = U diag(x1, x2) U'.
// At eps = 1e-7 the Hamiltonian's eigenvalues +-sqrt2 eps approach the
// imaginary axis and X's condition number is ~ 1/eps: eps_mach / eps = 2e-9
// is the accuracy to expect (measured 6e-11; scipy's solver: 5e-11).
TEST(CareCarex, Ex2_4_BaiQian1994) {
  for (const double eps : {1.0, 1e-7}) {
    const Matrix A = mat(2, 2, {1 + eps, 1, 1, 1 + eps}), B = Matrix::Identity(2, 2),
                 Q = eps * eps * Matrix::Identity(2, 2), R = Matrix::Identity(2, 2);
    const RiccatiSolution s = care(A, B, Q, R);
    const double l1 = 2 + eps, l2 = eps;
    const double x1 = l1 + std::sqrt(l1 * l1 + eps * eps), x2 = l2 + std::sqrt(l2 * l2 + eps * eps);
    const Matrix X = 0.5 * mat(2, 2, {x1 + x2, x1 - x2, x1 - x2, x1 + x2});
    EXPECT_LE(rel(s.X, X), eps == 1.0 ? 1e-14 : 2e-9) << "eps = " << eps;
    expect_valid(s, A, B, Q, R, false);
  }
}

// CAREX 2.5 (Laub 1992, H-infinity type), an indefinite Q: A = [[3 - eps, 1],
// [4, 2 - eps]], B = [1; 1], R = 1, Q = [[4 eps - 11, 2 eps - 5], [2 eps - 5,
// 2 eps - 2]] (eigenvalues of opposite sign for eps < 2.3). Published X =
// [[2, 1], [1, 1]] for every eps; the closed loop A - BB'X = [[-eps, -1],
// [1, -eps]] has poles -eps +- i, the Hamiltonian's eigenvalues are
// +-eps +- i. The stable and unstable subspaces are 2 eps apart, so X's
// error grows like eps_mach / eps: 1e-13 at eps = 1 and 0.1, 1e-9 at
// eps = 1e-4. At eps = 0 (BB01AD's default) they meet on the axis and no
// stabilizing solution exists: refused, naming that.
TEST(CareCarex, Ex2_5_Laub1992_IndefiniteQ) {
  const Matrix X = mat(2, 2, {2, 1, 1, 1});
  for (const double eps : {1.0, 0.1, 1e-4}) {
    const Matrix A = mat(2, 2, {3 - eps, 1, 4, 2 - eps}), B = mat(2, 1, {1, 1}), R = scalar(1),
                 Q = mat(2, 2, {4 * eps - 11, 2 * eps - 5, 2 * eps - 5, 2 * eps - 2});
    const RiccatiSolution s = care(A, B, Q, R);
    EXPECT_LE(rel(s.X, X), eps >= 0.1 ? 1e-13 : 1e-9) << "eps = " << eps;
    expect_valid(s, A, B, Q, R, false);
    for (Eigen::Index i = 0; i < 2; ++i) EXPECT_NEAR(s.poles(i).real(), -eps, 1e-9) << "eps = " << eps;
  }
  const std::string msg = error_of([] {
    care(mat(2, 2, {3, 1, 4, 2}), mat(2, 1, {1, 1}), mat(2, 2, {-11, -5, -5, -2}), scalar(1));
  });
  EXPECT_THAT(msg, HasSubstr("care: "));
  EXPECT_THAT(msg, HasSubstr("no stabilizing solution"));
}

// CAREX 2.6 (Petkov/Christov/Konstantinov 1987): increasingly badly scaled
// Hamiltonian as eps -> oo. With the orthogonal symmetric V = I - (2/3) 11',
// A = V diag(eps, 2 eps, 3 eps) V, B = I, R = eps I, Q = V diag(1/eps, 1, eps) V.
// In the basis V the CARE decouples: 2 a x - x^2 / eps + w = 0 with
// (a, w) = (k eps, w_k), so x_k = eps (a_k + sqrt(a_k^2 + w_k / eps)) and
// X = V diag(x_k) V. At eps = 1e6, X ~ 1e12 with entries that cancel to
// O(1e-2); the relative Frobenius error is 2e-15 here (scipy, which balances
// the pencil, is off by 5e-4), so 1e-12.
TEST(CareCarex, Ex2_6_Petkov1987) {
  for (const double eps : {1.0, 1e6}) {
    const Matrix V = Matrix::Identity(3, 3) - (2.0 / 3.0) * Matrix::Ones(3, 3);
    const Eigen::Vector3d a(eps, 2 * eps, 3 * eps), w(1 / eps, 1, eps);
    const Matrix A = V * a.asDiagonal() * V, Q = V * w.asDiagonal() * V;
    const Matrix B = Matrix::Identity(3, 3), R = eps * Matrix::Identity(3, 3);
    const RiccatiSolution s = care(A, B, Q, R);
    Eigen::Vector3d x;
    for (int k = 0; k < 3; ++k) x(k) = eps * (a(k) + std::sqrt(a(k) * a(k) + w(k) / eps));
    EXPECT_LE(rel(s.X, V * x.asDiagonal() * V), 1e-12) << "eps = " << eps;
    expect_valid(s, A, B, Q, R, false);
  }
}

// CAREX 2.7 (Chow/Kokotovic 1976): magnetic tape control, a singularly
// perturbed system with eps = 1e-6 (entries up to 1e6). Q = C'C with C
// selecting x1 and x3, R = 1. No closed form.
//   60-digit reference: X listed below (rows).
//   Octave care agrees with it to 5.9e-10 (relative residual 7e-10).
// 1e-12 against the reference (measured 1e-16 after refinement), 2e-9
// against Octave.
TEST(CareCarex, Ex2_7_ChowKokotovic1976) {
  const double eps = 1e-6;
  const Matrix A = mat(4, 4, {0, 0.4, 0, 0,                                   //
                              0, 0, 0.345, 0,                                 //
                              0, -0.524 / eps, -0.465 / eps, 0.262 / eps,     //
                              0, 0, 0, -1 / eps});
  const Matrix B = mat(4, 1, {0, 0, 0, 1 / eps});
  const Matrix C = mat(2, 4, {1, 0, 0, 0, 0, 0, 1, 0});
  const Matrix Q = C.transpose() * C, R = scalar(1);
  const RiccatiSolution s = care(A, B, Q, R);
  const Matrix ref = mat(4, 4, {7.3840246665620464635, 5.9047620552793491741, 3.9930823441951485934e-6, 1.0e-6,
                                5.9047620552793491741, 7.1516063012717559575, 3.7996988590417910838e-6,
                                8.6123471826656065399e-7, 3.9930823441951485934e-6, 3.7996988590417910838e-6,
                                1.0402935802354252318e-6, 1.8035961902063097938e-7, 1.0e-6,
                                8.6123471826656065399e-7, 1.8035961902063097938e-7, 4.6187574179129047685e-8});
  const Matrix octave =
      mat(4, 4, {7.3840246647908696, 5.9047620516008008, 3.9930823442191954e-06, 9.9999999903971193e-07,
                 5.9047620516008008, 7.1516062956669826, 3.7996988577159425e-06, 8.612347169580931e-07,
                 3.9930823442191954e-06, 3.7996988577159425e-06, 1.0402935801726082e-06, 1.8035961911286526e-07,
                 9.9999999903971193e-07, 8.612347169580931e-07, 1.8035961911286526e-07, 4.6187574197140638e-08});
  EXPECT_LE(rel(s.X, ref), 1e-12);
  EXPECT_LE(rel(s.X, octave), 2e-9);
  expect_valid(s, A, B, Q, R, false);
}

// CAREX 2.8 (Arnold/Laub 1984, Ex. 2): two lightly damped oscillators
// (damping -eps and +eps) driven by one input, Q = C'C with C = [1, 1, 1, 1],
// R = 1; poor separation of the closed-loop spectrum as eps -> 0.
// At eps = 1e-2: 60-digit reference below; Octave agrees to 5e-13. The closed
// loop has eigenvalues -5e-5 +- 0.99995i, X is moderately ill conditioned:
// 1e-9 (measured ~1e-12).
// At the report's default eps = 1e-6 the problem is ill conditioned beyond
// double precision: this code, Octave (identical X) and scipy all reach a
// relative residual ~1e-15, yet differ from the 60-digit reference
// (X = I + O(1e-6)) by 1.5e-3, 1.5e-3 and 3.4e-4. So X is checked only to
// 1e-2 there; the residual and the stabilizing property are the real test.
TEST(CareCarex, Ex2_8_ArnoldLaub1984Ex2) {
  const auto data = [](double eps) {
    return mat(4, 4, {-eps, 1, 0, 0, -1, -eps, 0, 0, 0, 0, eps, 1, 0, 0, -1, eps});
  };
  const Matrix B = Matrix::Ones(4, 1), Q = Matrix::Ones(4, 4), R = scalar(1);
  {
    const Matrix A = data(1e-2);
    const RiccatiSolution s = care(A, B, Q, R);
    const Matrix ref = mat(4, 4, {0.98024653846421495573, 9.9019750985856365055e-7, -1.0000999799940001836e-8,
                                  0.0099004949391084440804, 9.9019750985856365055e-7, 1.000049498637179498,
                                  -0.010100504935857806634, 1.0000999799940001836e-8, -1.0000999799940001836e-8,
                                  -0.010100504935857806634, 1.0202535390391586862, -1.0102025101334348745e-6,
                                  0.0099004949391084440804, 1.0000999799940001836e-8, -1.0102025101334348745e-6,
                                  1.0000504988621957443});
    const Matrix octave = mat(4, 4, {0.98024653846372434, 9.9019751108549848e-07, -1.0000501336870503e-08,
                                     0.0099004949391026751, 9.9019751108549848e-07, 1.0000494986366806,
                                     -0.010100504935852146, 1.0001499994947288e-08, -1.0000501336870503e-08,
                                     -0.010100504935852146, 1.0202535390386496, -1.0102025096989449e-06,
                                     0.0099004949391026751, 1.0001499994947288e-08, -1.0102025096989449e-06,
                                     1.0000504988616958});
    EXPECT_LE(rel(s.X, ref), 1e-9);
    EXPECT_LE(rel(s.X, octave), 1e-9);
    expect_valid(s, A, B, Q, R, false);
  }
  {
    const Matrix A = data(1e-6);
    const RiccatiSolution s = care(A, B, Q, R);
    const Matrix ref = mat(4, 4, {0.9999980000024999965, 9.9999900000199986174e-19, -1.000000000000999819e-24,
                                  9.9999900000049995425e-7, 9.9999900000199986174e-19, 1.0000000000004999995,
                                  -1.0000010000004999552e-6, 1.000000000000999819e-24, -1.000000000000999819e-24,
                                  -1.0000010000004999552e-6, 1.0000020000025000035, -1.0000010000019998667e-18,
                                  9.9999900000049995425e-7, 1.000000000000999819e-24, -1.0000010000019998667e-18,
                                  1.0000000000005000005});
    EXPECT_LE(rel(s.X, ref), 1e-2);
    EXPECT_LE(s.residual, 1e-13);
    expect_valid(s, A, B, Q, R, false);
  }
}

// ---------------------------------------------------------------------------
// CAREX, group 3: parameter-free, scalable
// ---------------------------------------------------------------------------

// CAREX 3.1 (Laub 1979, Ex. 4): a string of l = 20 high-speed vehicles,
// n = 2l - 1 = 39 states (velocities x_{2k-1}, distances x_{2k}), m = 20
// inputs: A(2k-1, 2k-1) = -1, A(2k, 2k-1) = 1, A(2k, 2k+1) = -1,
// B(2k-1, k) = 1, Q = 10 C'C with C selecting the distances, R = I.
// No closed form; Octave care (summary of its 39 x 39 X):
//   trace 212.92340385908039, ||X||_F 51.437191951180729,
//   X(1,1) 1.4202104129359965, X(39,39) 1.4202104129359867.
// scipy's solve_continuous_are agrees with Octave to 4e-15 (relative,
// Frobenius). Well conditioned (residual 4e-15): 1e-12.
TEST(CareCarex, Ex3_1_Laub1979Ex4_StringOfVehicles) {
  const adrc::design::test::RiccatiExample ex =
      adrc::design::test::find_example(adrc::design::test::carex_examples(), "CAREX 3.1");
  const Matrix &A = ex.A, &B = ex.B, &Q = ex.Q, &R = ex.R;
  const int n = static_cast<int>(A.rows());
  const RiccatiSolution s = care(A, B, Q, R);
  EXPECT_NEAR(s.X.trace(), 212.92340385908039, 1e-12 * 212.9);
  EXPECT_NEAR(s.X.norm(), 51.437191951180729, 1e-12 * 51.4);
  EXPECT_NEAR(s.X(0, 0), 1.4202104129359965, 1e-12 * 1.42);
  EXPECT_NEAR(s.X(n - 1, n - 1), 1.4202104129359867, 1e-12 * 1.42);
  EXPECT_LE(s.residual, 1e-13);
  expect_valid(s, A, B, Q, R, false);
}

// CAREX 3.2 (Laub 1979, Ex. 5): circulant A (-2 on the diagonal, 1 on both
// cyclic neighbours), B = Q = R = I, n = 64. A is symmetric with eigenvalues
// l_k = -2 + 2 cos(2 pi k / n) on the Fourier basis, so
//   X = circulant with X(i, j) = (1/n) sum_k x_k cos(2 pi k (i - j) / n),
//   x_k = l_k + sqrt(l_k^2 + 1).
// Well conditioned: 1e-13 (measured 8e-15 at n = 64).
TEST(CareCarex, Ex3_2_Laub1979Ex5_Circulant) {
  const adrc::design::test::RiccatiExample ex =
      adrc::design::test::find_example(adrc::design::test::carex_examples(), "CAREX 3.2");
  const int n = static_cast<int>(ex.A.rows());
  const Matrix &A = ex.A, &I = ex.B;
  const RiccatiSolution s = care(A, I, I, I);
  Matrix X(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      double sum = 0;
      for (int k = 0; k < n; ++k) {
        const double lk = -2 + 2 * std::cos(2 * kPi * k / n);
        sum += (lk + std::sqrt(lk * lk + 1)) * std::cos(2 * kPi * k * (i - j) / n);
      }
      X(i, j) = sum / n;
    }
  EXPECT_LE(rel(s.X, X), 1e-13);
  EXPECT_LE(s.residual, 1e-13);
  expect_valid(s, A, I, I, I, false);
}

// ---------------------------------------------------------------------------
// CAREX, group 4: parameter-dependent, scalable
// ---------------------------------------------------------------------------

// CAREX 4.1 (Laub 1979, Ex. 6): a chain of n = 21 integrators, A = upper
// shift, B = e_n, Q = q e_1 e_1', R = r (q = r = 1): "ill-conditioned Riccati
// equation": X's eigenvalues span 0 ... 2.4e9. SB02OD's X has a relative
// residual of 7e-8, above kRiccatiResidualTol; care.cpp's Newton refinement
// brings it to 2e-14.
//   60-digit reference (441 unknowns in the Kronecker Lyapunov solves):
//   trace 2463965790.5930758828, X(1,1) = X(21,21) 13.381489999654753616.
//   Octave care (SB02OD unrefined): trace 2463965265.3173013, X(1,1)
//   13.381489425781638, i.e. off by 2e-7 and 4e-8.
// Tolerances: 1e-8 against the reference (measured 1.4e-9: the equation is
// so ill conditioned that a residual at rounding level still leaves ~1e-9);
// 1e-6 against Octave.
TEST(CareCarex, Ex4_1_Laub1979Ex6_IllConditioned) {
  const int n = 21;
  Matrix A = Matrix::Zero(n, n), B = Matrix::Zero(n, 1), Q = Matrix::Zero(n, n);
  for (int i = 0; i + 1 < n; ++i) A(i, i + 1) = 1;
  B(n - 1, 0) = 1;
  Q(0, 0) = 1;
  const Matrix R = scalar(1);
  const RiccatiSolution s = care(A, B, Q, R);
  EXPECT_NEAR(s.X.trace(), 2463965790.5930758828, 1e-8 * 2.46e9);
  EXPECT_NEAR(s.X(0, 0), 13.381489999654753616, 1e-8 * 13.4);
  EXPECT_NEAR(s.X(n - 1, n - 1), 13.381489999654753616, 1e-8 * 13.4);
  EXPECT_NEAR(s.X.trace(), 2463965265.3173013, 1e-6 * 2.46e9);
  EXPECT_NEAR(s.X(0, 0), 13.381489425781638, 1e-6 * 13.4);
  EXPECT_LE(s.residual, 1e-12);
  expect_valid(s, A, B, Q, R, false);
}

// ---------------------------------------------------------------------------
// DAREX
// ---------------------------------------------------------------------------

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
// (The indefinite-Q DARE itself is covered by DareIndefiniteQ above and the
// random cases of tests/python/test_care_indefinite.py.)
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

// ---------------------------------------------------------------------------
// Failures: thrown, never returned
// ---------------------------------------------------------------------------


const Matrix kA = mat(2, 2, {0, 1, 1.0 / 40, 1.0 / 40}), kB = mat(2, 1, {0, 10}), kQ = mat(2, 2, {20, 0, 0, 1}),
             kR = scalar(100);

TEST(CareValidation, ANotSquare) {
  const std::string msg = error_of([] { care(Matrix::Zero(2, 3), kB, kQ, kR); });
  EXPECT_THAT(msg, HasSubstr("care: A must be square"));
  EXPECT_THAT(msg, HasSubstr("2x3"));
}

TEST(CareValidation, BRowsNotN) {
  const std::string msg = error_of([] { care(kA, Matrix::Zero(3, 1), kQ, kR); });
  EXPECT_THAT(msg, HasSubstr("care: B must be 2x1, got 3x1"));
}

TEST(CareValidation, BWithoutColumns) {
  EXPECT_THAT(error_of([] { care(kA, Matrix::Zero(2, 0), kQ, Matrix::Zero(0, 0)); }),
              HasSubstr("care: B must have at least one column"));
}

TEST(CareValidation, QWrongShape) {
  EXPECT_THAT(error_of([] { care(kA, kB, Matrix::Identity(3, 3), kR); }), HasSubstr("care: Q must be 2x2, got 3x3"));
}

TEST(CareValidation, RWrongShape) {
  EXPECT_THAT(error_of([] { care(kA, kB, kQ, Matrix::Identity(2, 2)); }), HasSubstr("care: R must be 1x1, got 2x2"));
}

TEST(CareValidation, NonFinite) {
  Matrix A = kA;
  A(1, 0) = std::nan("");
  EXPECT_THAT(error_of([&] { care(A, kB, kQ, kR); }), HasSubstr("care: A must be finite, got A(1,0) = nan"));
  Matrix B = kB;
  B(0, 0) = INFINITY;
  EXPECT_THAT(error_of([&] { care(kA, B, kQ, kR); }), HasSubstr("care: B must be finite, got B(0,0) = inf"));
  Matrix Q = kQ;
  Q(0, 1) = -INFINITY;
  EXPECT_THAT(error_of([&] { care(kA, kB, Q, kR); }), HasSubstr("care: Q must be finite"));
  EXPECT_THAT(error_of([&] { care(kA, kB, kQ, scalar(std::nan(""))); }), HasSubstr("care: R must be finite"));
}

TEST(CareValidation, QNotSymmetric) {
  const std::string msg = error_of([] { care(kA, kB, mat(2, 2, {20, 1, 0, 1}), kR); });
  EXPECT_THAT(msg, HasSubstr("care: Q must be symmetric"));
  EXPECT_THAT(msg, HasSubstr("[[20, 1], [0, 1]]"));
}

// An indefinite Q is the general Riccati equation: solved when a stabilizing
// solution exists (lqr still refuses it: test_lqr.cpp). The asymmetric
// check still applies (QNotSymmetric above, and for dare here).
TEST(CareValidation, IndefiniteQAccepted) {
  for (const Matrix& Q : {mat(2, 2, {20, 0, 0, -1e-3}), mat(2, 2, {1, 1.001, 1.001, 1})}) {
    expect_valid(care(kA, kB, Q, kR), kA, kB, Q, kR, false);
    expect_valid(dare(0.1 * kA, kB, Q, kR), 0.1 * kA, kB, Q, kR, true);
  }
  const std::string msg = error_of([] { dare(kA, kB, mat(2, 2, {20, -1, 0, 1}), kR); });
  EXPECT_THAT(msg, HasSubstr("dare: Q must be symmetric, got Q = [[20, -1], [0, 1]] (max |M - M'| = 1)"));
}

// A singular but semidefinite 2x2 Q with off-diagonal terms (Q = C'C, C =
// [1, 1], eigenvalues 0 and 2) is accepted.
TEST(CareValidation, SingularSemidefiniteQAccepted) {
  const Matrix Q = mat(2, 2, {1, 1, 1, 1});
  const RiccatiSolution s = care(kA, kB, Q, kR);
  expect_valid(s, kA, kB, Q, kR, false);
}

TEST(CareValidation, RNotPositiveDefinite) {
  EXPECT_THAT(error_of([] { care(kA, kB, kQ, scalar(-1)); }),
              HasSubstr("care: R must be symmetric positive definite, got smallest eigenvalue -1 (R = [[-1]])"));
  EXPECT_THAT(error_of([] { care(kA, kB, kQ, scalar(0)); }), HasSubstr("care: R must be symmetric positive definite"));
  EXPECT_THAT(error_of([] { care(kA, mat(2, 2, {0, 0, 10, 1}), kQ, mat(2, 2, {1, 2, 2, 1})); }),
              HasSubstr("care: R must be symmetric positive definite, got smallest eigenvalue -1"));
}

// diag(1, -1) with B = [0; 1]: the unstable mode 1 is not reachable.
TEST(CareValidation, NotStabilizable) {
  const std::string msg =
      error_of([] { care(mat(2, 2, {1, 0, 0, -1}), mat(2, 1, {0, 1}), Matrix::Identity(2, 2), scalar(1)); });
  EXPECT_THAT(msg, HasSubstr("care: (A, B) must be stabilizable, but the eigenvalue 1 of A"));
  EXPECT_THAT(msg, HasSubstr("is uncontrollable"));
}

// A marginal mode on the imaginary axis that Q does not see (A = 0, Q = 0):
// the Hamiltonian has eigenvalues on the axis, no stabilizing solution
// exists although (A, B) is controllable. The routine's failure is reported
// with its INFO meaning, not returned.
TEST(CareValidation, NoStabilizingSolutionReportsSolverInfo) {
  const std::string msg = error_of([] { care(scalar(0), scalar(1), scalar(0), scalar(1)); });
  if (adrc::design::kWithSlicot) {
    EXPECT_THAT(msg, HasSubstr("care: SB02OD failed with INFO = 5: the number of stable eigenvalues found is not n"));
  } else {  // the portable solver names its own cause (portable.hpp)
    EXPECT_THAT(msg, HasSubstr("care: no stabilizing solution exists"));
  }
}

TEST(DareValidation, NamesDare) {
  EXPECT_THAT(error_of([] { dare(kA, kB, kQ, scalar(-1)); }),
              HasSubstr("dare: R must be symmetric positive definite"));
  // |2| > 1 unreachable: not stabilizable in discrete time; 0.5 is fine.
  EXPECT_THAT(error_of([] { dare(mat(2, 2, {2, 0, 0, 0.5}), mat(2, 1, {0, 1}), Matrix::Identity(2, 2), scalar(1)); }),
              HasSubstr("dare: (A, B) must be stabilizable, but the eigenvalue 2 of A (|lambda| >= 1)"));
  EXPECT_NO_THROW(dare(mat(2, 2, {0.5, 0, 0, 2}), mat(2, 1, {0, 1}), Matrix::Identity(2, 2), scalar(1)));
}

}  // namespace
