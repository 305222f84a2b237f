// linearize: numerical Jacobians against closed-form derivatives. The step
// rule (header) leaves a rounding error of about 3 eps max|f| / h ~ 1e-10
// max|f| per entry and a truncation error O(h^4); each tolerance below says
// which applies.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "matrix_util.hpp"
#include "adrc/design/error.hpp"
#include "adrc/design/linearize.hpp"

namespace {

using adrc::design::linearize;
using adrc::design::Linearization;
using adrc::design::Matrix;
using adrc::design::OutputFunction;
using adrc::design::Vector;
using adrc::design::VectorFunction;
using adrc::design::test::error_of;
using adrc::design::test::mat;
using ::testing::AllOf;
using ::testing::HasSubstr;

Vector vec(std::initializer_list<double> v) {
  Vector r(static_cast<Eigen::Index>(v.size()));
  Eigen::Index k = 0;
  for (const double e : v) r(k++) = e;
  return r;
}

constexpr double kPi = 3.14159265358979323846;

double max_abs(const Matrix& M) { return M.size() ? M.cwiseAbs().maxCoeff() : 0.0; }

// The largest entry error of the four Jacobians against closed forms.
double actual_error(const Linearization& l, const Matrix& A, const Matrix& Bu, const Matrix& Bd, const Matrix& C) {
  return std::max({max_abs(l.A - A), max_abs(l.Bu - Bu), max_abs(l.Bd - Bd), max_abs(l.C - C)});
}

TEST(Linearize, StepRuleConstant) {
  const Linearization l = linearize([](const double* x, const double*, const double*, double* o) { o[0] = x[0]; },
                                    [](const double* x, double* y) { y[0] = x[0]; }, vec({0}), Vector(), Vector(), 1);
  EXPECT_EQ(l.step_rule_c, std::cbrt(DBL_EPSILON));
  EXPECT_NEAR(l.step_rule_c, 6.0554544523933395e-06, 1e-20);  // DBL_EPSILON^(1/3) = 2^(-52/3)
}

// A linear system: no truncation error, and the points z +- h are exact, so
// what is left is the rounding of f's values: 3 eps |f| / h = 1.1e-10 |f| per
// rounding (h >= 6.06e-6); f sums up to five products (~3 roundings), |f| <= 30
// here: 3 * 1.1e-10 * 30 = 1e-8.
TEST(Linearize, LinearSystemIsExactUpToRounding) {
  const Matrix A = mat(3, 3, {0, 1, 0, -2, -3, 0.5, 1e-3, 0, -7});
  const Matrix Bu = mat(3, 2, {0, 1, 4, 0, -1, 2});
  const Matrix Bd = mat(3, 1, {0, 1, 0});
  const Matrix C = mat(2, 3, {1, 0, 0, 0, 0.5, 2});
  const VectorFunction f = [&](const double* x, const double* u, const double* d, double* o) {
    Eigen::Map<Vector>(o, 3) = A * Eigen::Map<const Vector>(x, 3) + Bu * Eigen::Map<const Vector>(u, 2) +
                               Bd * Eigen::Map<const Vector>(d, 1);
  };
  const OutputFunction h = [&](const double* x, double* y) { Eigen::Map<Vector>(y, 2) = C * Eigen::Map<const Vector>(x, 3); };
  const Vector x = vec({1.5, -2, 3}), u = vec({0.25, -4}), d = vec({0.1});
  const Linearization l = linearize(f, h, x, u, d, 2);
  ASSERT_EQ(l.A.rows(), 3);
  ASSERT_EQ(l.Bu.cols(), 2);
  ASSERT_EQ(l.Bd.cols(), 1);
  ASSERT_EQ(l.C.rows(), 2);
  const double tol = 3 * 1.1e-10 * l.f0.cwiseAbs().maxCoeff();
  EXPECT_LE(actual_error(l, A, Bu, Bd, C), tol);
  EXPECT_LE(actual_error(l, A, Bu, Bd, C), l.error_estimate);
  EXPECT_LE(l.error_estimate, tol);
  // C x is small (|y| <= 6.5): the same bound, scaled.
  EXPECT_LE(max_abs(l.C - C), 3 * 1.1e-10 * 6.5);
  // f0 = A x + B_u u + B_d d: one evaluation of the same products; rounding only.
  const Vector f0 = A * x + Bu * u + Bd * d;
  EXPECT_LE((l.f0 - f0).cwiseAbs().maxCoeff(), 1e-14);
}

// x1' = x2, x2' = -a sin(x1) - c x2 + b u + d, y = (x1, sin(x2)):
//   A = [[0, 1], [-a cos(x1), -c]], B_u = [0; b], B_d = [0; 1],
//   C = [[1, 0], [0, cos(x2)]].
// |f| <= ~15, so rounding ~ 1e-10 * 15; 1e-8 absolute is a safe bound and the
// error estimate must cover the actual error.
TEST(Linearize, PendulumAtSeveralOperatingPoints) {
  const double a = 9.81, b = 2.5, c = 0.3;
  const VectorFunction f = [&](const double* x, const double* u, const double* d, double* o) {
    o[0] = x[1];
    o[1] = -a * std::sin(x[0]) - c * x[1] + b * u[0] + d[0];
  };
  const OutputFunction h = [](const double* x, double* y) {
    y[0] = x[0];
    y[1] = std::sin(x[1]);
  };
  for (const double x1 : {0.0, 0.7, kPi / 2, 3.0, -kPi}) {
    for (const double x2 : {0.0, -1.3}) {
      const double u = 0.4, dist = -0.1;
      const Linearization l = linearize(f, h, vec({x1, x2}), vec({u}), vec({dist}), 2);
      const Matrix A = mat(2, 2, {0, 1, -a * std::cos(x1), -c});
      const Matrix C = mat(2, 2, {1, 0, 0, std::cos(x2)});
      const double err = actual_error(l, A, mat(2, 1, {0, b}), mat(2, 1, {0, 1}), C);
      EXPECT_LE(err, 1e-8) << "x1 = " << x1 << ", x2 = " << x2;
      EXPECT_LE(err, l.error_estimate) << "x1 = " << x1 << ", x2 = " << x2;
      EXPECT_LE(l.error_estimate, 1e-8);
      // Not an equilibrium in general: f0 is reported (one evaluation of f; rounding only).
      EXPECT_NEAR(l.f0(0), x2, 0.0);
      EXPECT_NEAR(l.f0(1), -a * std::sin(x1) - c * x2 + b * u + dist, 1e-14);
    }
  }
}

// Large |x|: the step scales with max(1, |z|), so the relative accuracy is
// the same as near 1. f = (x1^2 + x2^3 / 1e10, x1 x2) at (1e6, -2e5):
//   A = [[2 x1, 3 x2^2 / 1e10], [x2, x1]] = [[2e6, 12], [-2e5, 1e6]].
// |f| ~ 1e12 -> rounding ~ 1e-10 * 1e12 / |z| relative to entries ~1e6:
// 1e-9 relative to max|A| = 2e6 bounds it.
TEST(Linearize, LargeStatesUseScaledSteps) {
  const VectorFunction f = [](const double* x, const double*, const double*, double* o) {
    o[0] = x[0] * x[0] + x[1] * x[1] * x[1] / 1e10;
    o[1] = x[0] * x[1];
  };
  const OutputFunction h = [](const double* x, double* y) { y[0] = 1e-6 * x[0] * x[0]; };
  const double x1 = 1e6, x2 = -2e5;
  const Linearization l = linearize(f, h, vec({x1, x2}), Vector(), Vector(), 1);
  const Matrix A = mat(2, 2, {2 * x1, 3 * x2 * x2 / 1e10, x2, x1});
  const Matrix C = mat(1, 2, {2e-6 * x1, 0});
  EXPECT_LE(max_abs(l.A - A), 1e-9 * max_abs(A));
  EXPECT_LE(max_abs(l.C - C), 1e-9 * max_abs(C));
  EXPECT_LE(actual_error(l, A, Matrix(2, 0), Matrix(2, 0), C), l.error_estimate);
  EXPECT_EQ(l.Bu.rows(), 2);
  EXPECT_EQ(l.Bu.cols(), 0);
  EXPECT_EQ(l.Bd.cols(), 0);
}

// The estimate must bound the actual error everywhere on a grid of points of
// a smooth nonlinear f (with both rounding- and truncation-dominated
// entries), and stay small (1e-7: rounding ~1e-10 * max|f| with |f| <= ~30;
// truncation of D(h/2) ~ f''' h^2 / 24 with f''' <= ~1e3 for sin(10 x2)).
TEST(Linearize, ErrorEstimateBoundsActualError) {
  const VectorFunction f = [](const double* x, const double* u, const double*, double* o) {
    o[0] = std::exp(x[0]) * std::sin(x[1]) + u[0] * u[0];
    o[1] = std::tanh(3 * x[0] * x[1]) + std::sin(10 * x[1]) * u[0];
  };
  const OutputFunction h = [](const double* x, double* y) { y[0] = std::atan(x[0] - x[1]); };
  int points = 0;
  for (double x1 = -2; x1 <= 2; x1 += 0.37) {
    for (double x2 = -1.5; x2 <= 1.5; x2 += 0.29) {
      const double u = 0.3 * x1 - 0.2 * x2;
      const Linearization l = linearize(f, h, vec({x1, x2}), vec({u}), Vector(), 1);
      const double e = std::exp(x1), th = std::tanh(3 * x1 * x2), sech2 = 1 - th * th;
      const Matrix A = mat(2, 2, {e * std::sin(x2), e * std::cos(x2),  //
                                  3 * x2 * sech2, 3 * x1 * sech2 + 10 * std::cos(10 * x2) * u});
      const Matrix Bu = mat(2, 1, {2 * u, std::sin(10 * x2)});
      const double g = 1 / (1 + (x1 - x2) * (x1 - x2));
      const Matrix C = mat(1, 2, {g, -g});
      const double err = actual_error(l, A, Bu, Matrix(2, 0), C);
      EXPECT_LE(err, l.error_estimate) << "x = (" << x1 << ", " << x2 << ")";
      EXPECT_LE(l.error_estimate, 1e-7) << "x = (" << x1 << ", " << x2 << ")";
      ++points;
    }
  }
  EXPECT_GT(points, 100);
}

// The IWP with an ideal actuator (docs/iwp_model.md), theta'' =
// ((m_b l_b + m_w l) g sin(theta) - C_b theta' - I_w u + tau_d) / J,
// J = I_b + I_w + m_w l^2, at 0: A = [[0, 1], [(m_b l_b + m_w l) g / J, -C_b / J]],
// B_u = [0; -I_w / J], B_d = [0; 1 / J]. 1e-7 relative as specified (the
// expected accuracy is ~1e-10 relative).
TEST(Linearize, InertiaWheelPendulumAtUpright) {
  const double m_b = 0.19, m_w = 0.04, l_b = 0.080, l = 0.081, C_b = 1.02e-3, I_b = 1.89e-3, I_w = 2.23e-4,
               g = 9.81;
  const double J = I_b + I_w + m_w * l * l;
  const double k = (m_b * l_b + m_w * l) * g;
  const VectorFunction f = [&](const double* x, const double* u, const double* d, double* o) {
    o[0] = x[1];
    o[1] = (k * std::sin(x[0]) - C_b * x[1] - I_w * u[0] + d[0]) / J;
  };
  const OutputFunction h = [](const double* x, double* y) { y[0] = x[0]; };
  const Linearization lin = linearize(f, h, vec({0, 0}), vec({0}), vec({0}), 1);
  const Matrix A = mat(2, 2, {0, 1, k / J, -C_b / J});
  const Matrix Bu = mat(2, 1, {0, -I_w / J});
  const Matrix Bd = mat(2, 1, {0, 1 / J});
  EXPECT_LE(max_abs(lin.A - A), 1e-7 * max_abs(A));
  EXPECT_LE(max_abs(lin.Bu - Bu), 1e-7 * max_abs(Bu));
  EXPECT_LE(max_abs(lin.Bd - Bd), 1e-7 * max_abs(Bd));
  EXPECT_LE(max_abs(lin.C - mat(1, 2, {1, 0})), 1e-10);  // h linear: rounding only
  EXPECT_EQ(lin.f0, Vector::Zero(2));                     // the upright is an equilibrium: exact
}

// 4 (n + m + p) + 1 calls of f and 4 n + 1 of h, as the header says.
TEST(Linearize, NumberOfEvaluations) {
  int nf = 0, nh = 0;
  const VectorFunction f = [&](const double* x, const double* u, const double* d, double* o) {
    ++nf;
    o[0] = x[0] + u[0] + d[0] + d[1];
    o[1] = x[1];
  };
  const OutputFunction h = [&](const double* x, double* y) {
    ++nh;
    y[0] = x[0];
  };
  linearize(f, h, vec({1, 2}), vec({3}), vec({4, 5}), 1);
  EXPECT_EQ(nf, 4 * (2 + 1 + 2) + 1);
  EXPECT_EQ(nh, 4 * 2 + 1);
}

// ---- errors ----------------------------------------------------------------

const OutputFunction kIdentity1 = [](const double* x, double* y) { y[0] = x[0]; };

TEST(LinearizeErrors, NonFiniteAtAPerturbedPoint) {
  // sqrt(x1) at x1 = 0: fine at the point, NaN at x1 - h.
  const VectorFunction f = [](const double* x, const double*, const double*, double* o) {
    o[0] = x[1];
    o[1] = std::sqrt(x[0]);
  };
  EXPECT_THAT(error_of([&] { linearize(f, kIdentity1, vec({0, 0.5}), Vector(), Vector(), 1); }),
              AllOf(HasSubstr("linearize: f gave dx[1] = nan"), HasSubstr("at x = [-6.05545445e-06, 0.5]"),
                    HasSubstr("(x[0] - 6.05545445e-06, for A = df/dx)")));
  const VectorFunction fu = [](const double* x, const double* u, const double*, double* o) {
    o[0] = x[0] + std::sqrt(u[0]);
  };
  EXPECT_THAT(error_of([&] { linearize(fu, kIdentity1, vec({1}), vec({0}), Vector(), 1); }),
              AllOf(HasSubstr("f gave dx[0] = nan"), HasSubstr("u = [-6.05545445e-06]"),
                    HasSubstr("for B_u = df/du")));
  const VectorFunction fd = [](const double* x, const double*, const double* d, double* o) {
    o[0] = x[0] + 1 / d[0];
  };
  EXPECT_THAT(error_of([&] { linearize(fd, kIdentity1, vec({1}), Vector(), vec({0}), 1); }),
              AllOf(HasSubstr("f gave dx[0] = inf"), HasSubstr("(the operating point, for f0)")));
  const VectorFunction lin = [](const double* x, const double*, const double*, double* o) { o[0] = x[0]; };
  const OutputFunction hlog = [](const double* x, double* y) { y[0] = std::log(x[0] - 1); };
  EXPECT_THAT(error_of([&] { linearize(lin, hlog, vec({1 + 1e-6}), Vector(), Vector(), 1); }),
              AllOf(HasSubstr("h gave y[0] = nan"), HasSubstr("for C = dh/dx")));
}

TEST(LinearizeErrors, ArgumentsAndSizes) {
  const VectorFunction f = [](const double* x, const double*, const double*, double* o) { o[0] = x[0]; };
  EXPECT_THAT(error_of([&] { linearize(f, kIdentity1, Vector(), Vector(), Vector(), 1); }),
              HasSubstr("linearize: x must have at least one state, got size 0"));
  EXPECT_THAT(error_of([&] { linearize(f, kIdentity1, vec({1}), Vector(), Vector(), 0); }),
              HasSubstr("r must be at least 1 (outputs), got 0"));
  EXPECT_THAT(error_of([&] { linearize(VectorFunction(), kIdentity1, vec({1}), Vector(), Vector(), 1); }),
              HasSubstr("f is empty"));
  EXPECT_THAT(error_of([&] { linearize(f, OutputFunction(), vec({1}), Vector(), Vector(), 1); }),
              HasSubstr("h is empty"));
  EXPECT_THAT(error_of([&] { linearize(f, kIdentity1, vec({1}), vec({std::nan("")}), Vector(), 1); }),
              HasSubstr("the operating point must be finite, got u[0] = nan"));
  // f writes one value too many / too few for n = 2.
  const VectorFunction three = [](const double*, const double*, const double*, double* o) { o[0] = o[1] = o[2] = 0; };
  EXPECT_THAT(error_of([&] { linearize(three, kIdentity1, vec({1, 2}), Vector(), Vector(), 1); }),
              HasSubstr("f wrote past dx[1]: expected 2 values"));
  const VectorFunction one = [](const double*, const double*, const double*, double* o) { o[0] = 0; };
  EXPECT_THAT(error_of([&] { linearize(one, kIdentity1, vec({1, 2}), Vector(), Vector(), 1); }),
              HasSubstr("f gave dx[1] = nan (non-finite, or not written)"));
}

TEST(LinearizeErrors, ExceptionsOfFPropagate) {
  const VectorFunction f = [](const double*, const double*, const double*, double*) {
    throw std::runtime_error("from f");
  };
  EXPECT_THROW(linearize(f, kIdentity1, vec({1}), Vector(), Vector(), 1), std::runtime_error);
}

}  // namespace
