// care / dare in closed form: scalar and rotated-diagonal equations whose
// stabilizing solution is derived in the comments, for the standard (Q >= 0)
// and the general (indefinite Q) Riccati equation, and the refusal when no
// stabilizing solution exists. The benchmark collections are in
// test_care_carex.cpp and test_care_darex.cpp, input validation in
// test_care_validation.cpp; the checks every solution passes in
// care_test_util.hpp.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "care_test_util.hpp"
#include "matrix_util.hpp"
#include "adrc/design/care.hpp"
#include "adrc/design/portable.hpp"

namespace adrc::design {
namespace {

using namespace test;
using ::testing::HasSubstr;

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

}  // namespace
}  // namespace adrc::design
