// c2d: zero-order hold against closed forms, forward Euler, bad arguments.
//
// Tolerance for zoh: Eigen's matrix exponential (scaling and squaring with a
// Pade approximant) is accurate to a few eps times the condition of e^{M}
// for these small, well-conditioned matrices: 1e-14 relative (entrywise
// against the closed forms' own double rounding).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

#include "matrix_util.hpp"
#include "adrc/design/c2d.hpp"
#include "adrc/design/error.hpp"

namespace {

using adrc::design::test::mat;
using adrc::design::test::error_of;

using adrc::design::c2d;
using adrc::design::C2dMethod;
using adrc::design::DesignError;
using adrc::design::Discretized;
using adrc::design::Matrix;
using ::testing::HasSubstr;


constexpr double kTol = 1e-14;

void expect_close(const Matrix& got, const Matrix& want, double tol) {
  ASSERT_EQ(got.rows(), want.rows());
  ASSERT_EQ(got.cols(), want.cols());
  for (Eigen::Index i = 0; i < want.rows(); ++i)
    for (Eigen::Index j = 0; j < want.cols(); ++j)
      EXPECT_NEAR(got(i, j), want(i, j), tol * std::max(1.0, std::abs(want(i, j)))) << "(" << i << "," << j << ")";
}

// x' = a x + b u held over Ts: Ad = e^{a Ts}, Bd = (e^{a Ts} - 1) / a * b
// (= b Ts for a = 0).
TEST(C2dZoh, Scalar) {
  struct Case { double a, b, Ts; };
  for (const Case c : {Case{-2, 3, 0.1}, Case{0.5, -1, 0.01}, Case{-40, 1, 1e-3}, Case{3, 2, 1.5}}) {
    const Discretized d = c2d(Matrix::Constant(1, 1, c.a), Matrix::Constant(1, 1, c.b), c.Ts);
    const double e = std::exp(c.a * c.Ts);
    EXPECT_NEAR(d.Ad(0, 0), e, kTol * e) << c.a;
    const double bd = std::expm1(c.a * c.Ts) / c.a * c.b;
    EXPECT_NEAR(d.Bd(0, 0), bd, kTol * std::abs(bd)) << c.a;
  }
  const Discretized d = c2d(Matrix::Zero(1, 1), Matrix::Constant(1, 1, 2.0), 0.25);
  EXPECT_EQ(d.Ad(0, 0), 1.0);
  EXPECT_NEAR(d.Bd(0, 0), 0.5, kTol);
}

// Double integrator: e^{A T} = I + A T (A^2 = 0), Bd = [T^2 / 2; T].
TEST(C2dZoh, DoubleIntegrator) {
  for (const double T : {1e-3, 0.1, 2.0}) {
    const Discretized d = c2d(mat(2, 2, {0, 1, 0, 0}), mat(2, 1, {0, 1}), T);
    expect_close(d.Ad, mat(2, 2, {1, T, 0, 1}), kTol);
    expect_close(d.Bd, mat(2, 1, {T * T / 2, T}), kTol);
  }
}

// Undamped oscillator A = [[0, w], [-w, 0]], B = [0; 1]:
// e^{A s} = [[cos ws, sin ws], [-sin ws, cos ws]], e^{A s} B = [sin ws; cos ws],
// Bd = int_0^T = [(1 - cos wT) / w; sin wT / w], the first entry written as
// 2 sin^2(wT / 2) / w to avoid the cancellation in 1 - cos wT (which would
// make the reference itself inaccurate to ~1e-10 at wT = 1e-3).
TEST(C2dZoh, Oscillator) {
  for (const double w : {1.0, 2 * std::acos(-1.0) * 50}) {
    const double T = 1e-3;
    const Discretized d = c2d(mat(2, 2, {0, w, -w, 0}), mat(2, 1, {0, 1}), T);
    const double c = std::cos(w * T), s = std::sin(w * T);
    expect_close(d.Ad, mat(2, 2, {c, s, -s, c}), kTol);
    const double h = std::sin(w * T / 2);
    EXPECT_NEAR(d.Bd(0), 2 * h * h / w, kTol * 2 * h * h / w) << w;
    EXPECT_NEAR(d.Bd(1), s / w, kTol * s / w) << w;
  }
}

// The semigroup property of the zero-order hold, on a non-normal 3-state,
// 2-input system: Ad(2T) = Ad(T)^2, Bd(2T) = Ad(T) Bd(T) + Bd(T).
TEST(C2dZoh, Semigroup) {
  const Matrix A = mat(3, 3, {-1, 2, 0, 0, -0.5, 3, 0.2, 0, -2}), B = mat(3, 2, {1, 0, 0, 0, 0.5, 1});
  const double T = 0.05;
  const Discretized d1 = c2d(A, B, T), d2 = c2d(A, B, 2 * T);
  expect_close(d2.Ad, d1.Ad * d1.Ad, 1e-13);
  expect_close(d2.Bd, d1.Ad * d1.Bd + d1.Bd, 1e-13);
}

// Ad = I + A Ts, Bd = B Ts; one rounding per entry: 1e-15.
TEST(C2dEuler, Trivial) {
  const Matrix A = mat(2, 2, {0, 1, -4, -0.4}), B = mat(2, 1, {0, 2});
  const Discretized d = c2d(A, B, 0.01, C2dMethod::euler);
  expect_close(d.Ad, mat(2, 2, {1, 0.01, -0.04, 0.996}), 1e-15);
  expect_close(d.Bd, mat(2, 1, {0, 0.02}), 1e-15);
}


TEST(C2dValidation, BadTs) {
  const Matrix A = Matrix::Identity(2, 2), B = Matrix::Ones(2, 1);
  for (const double Ts : {0.0, -1e-3, std::nan(""), double(INFINITY)}) {
    EXPECT_THAT(error_of([&] { c2d(A, B, Ts); }), HasSubstr("c2d: Ts must be finite and > 0, got Ts = ")) << Ts;
    EXPECT_THAT(error_of([&] { c2d(A, B, Ts, C2dMethod::euler); }), HasSubstr("c2d: Ts must be finite and > 0"));
  }
  EXPECT_THAT(error_of([&] { c2d(A, B, -1); }), HasSubstr("got Ts = -1"));
}

TEST(C2dValidation, Shapes) {
  EXPECT_THAT(error_of([] { c2d(Matrix::Zero(2, 3), Matrix::Zero(2, 1), 0.1); }), HasSubstr("c2d: A must be square"));
  EXPECT_THAT(error_of([] { c2d(Matrix::Zero(2, 2), Matrix::Zero(3, 1), 0.1); }),
              HasSubstr("c2d: B must be 2x1, got 3x1"));
  Matrix A = Matrix::Zero(2, 2);
  A(0, 1) = std::nan("");
  EXPECT_THAT(error_of([&] { c2d(A, Matrix::Zero(2, 1), 0.1); }), HasSubstr("c2d: A must be finite, got A(0,1) = nan"));
}

}  // namespace
