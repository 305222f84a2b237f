// lqr / dlqr: closed form, the paper's two designs, Octave cross-checks and
// error messages.
//
// Octave values: GNU Octave 7.3.0, control package 3.4.0, `octave-cli` with
// `pkg load control; [K, S, P] = lqr(A, B, Q, R)` (or dlqr), printed with
// %.17g. (Octave's lqr also calls SLICOT SB02OD, so for the well-conditioned
// problems here agreement to ~1e-15 is expected; the closed form and the
// paper's numbers are the independent checks.)
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <functional>
#include <string>
#include <vector>

#include "matrix_util.hpp"
#include "adrc/design/error.hpp"
#include "adrc/design/lqr.hpp"

namespace {

using adrc::design::test::mat;
using adrc::design::test::scalar;
using adrc::design::test::rel;
using adrc::design::test::error_of;

using adrc::design::DesignError;
using adrc::design::dlqr;
using adrc::design::lqr;
using adrc::design::LqrResult;
using adrc::design::Matrix;
using ::testing::HasSubstr;


// Each expected pole matched by one computed pole within tol (both are
// conjugate-closed spectra of size <= 2 here, so match each expected pole to
// its nearest computed one).
void expect_poles(const Eigen::VectorXcd& got, const std::vector<std::complex<double>>& want, double tol) {
  ASSERT_EQ(got.size(), Eigen::Index(want.size()));
  for (const auto& w : want) {
    double best = INFINITY;
    for (Eigen::Index i = 0; i < got.size(); ++i) best = std::min(best, std::abs(got(i) - w));
    EXPECT_LE(best, tol * std::abs(w)) << "pole " << w.real() << " + " << w.imag() << "i";
  }
}

// Double integrator x1' = x2, x2' = u, Q = diag(q1, q2), R = r. With
// P = [[p1, p2], [p2, p3]], the CARE A'P + PA - PBB'P / r + Q = 0 reads
//   (1,1): -p2^2 / r + q1 = 0        -> p2 = sqrt(q1 r)
//   (1,2): p1 - p2 p3 / r = 0        -> p1 = p2 p3 / r
//   (2,2): 2 p2 - p3^2 / r + q2 = 0  -> p3 = sqrt(r (2 p2 + q2))
// so K = B'P / r = [p2, p3] / r = [sqrt(q1 / r), sqrt(2 sqrt(q1 / r) + q2 / r)]
// (e.g. Anderson & Moore, Optimal Control: Linear Quadratic Methods, the
// double-integrator example; CAREX 1.1 is q1 = 1, q2 = 2, r = 1). The closed
// loop is s^2 + k2 s + k1. Pole tolerance: 1e-12 relative for distinct
// poles; 1e-7 for the double pole of k2^2 = 4 k1 (q1 = 1, q2 = 2, r = 1:
// (s + 1)^2), whose computed eigenvalues split by ~ sqrt(eps). X and K are
// well conditioned: 1e-14 relative.
TEST(LqrClosedForm, DoubleIntegrator) {
  struct Case { double q1, q2, r; };
  for (const Case c : {Case{1, 2, 1}, Case{1, 0, 1}, Case{100, 1, 0.01}, Case{0.3, 7, 2}, Case{1e4, 0, 1e-2}}) {
    const Matrix A = mat(2, 2, {0, 1, 0, 0}), B = mat(2, 1, {0, 1}), Q = mat(2, 2, {c.q1, 0, 0, c.q2});
    const LqrResult l = lqr(A, B, Q, scalar(c.r));
    const double k1 = std::sqrt(c.q1 / c.r), k2 = std::sqrt(2 * std::sqrt(c.q1 / c.r) + c.q2 / c.r);
    EXPECT_LE(rel(l.K, mat(1, 2, {k1, k2})), 1e-14) << c.q1 << " " << c.q2 << " " << c.r;
    const double p2 = std::sqrt(c.q1 * c.r), p3 = std::sqrt(c.r * (2 * p2 + c.q2));
    EXPECT_LE(rel(l.P, mat(2, 2, {p2 * p3 / c.r, p2, p2, p3})), 1e-14);
    // Roots of s^2 + k2 s + k1.
    const std::complex<double> disc = std::sqrt(std::complex<double>(k2 * k2 - 4 * k1));
    expect_poles(l.poles, {(-k2 + disc) / 2.0, (-k2 - disc) / 2.0}, disc == 0.0 ? 1e-7 : 1e-12);
    EXPECT_LE(l.residual, 1e-14);
  }
}

// The paper's case study: A = [[0, 1], [1/40, 1/40]], B = [0; 10],
// Q = diag(20, 1), R = 100 -> K_LQ = [0.449721, 0.318649] (6 digits, so
// 5e-7 absolute). scipy 1.10.1, solve_continuous_are (QZ on the extended
// pencil, an independent implementation), K = R^{-1}B'X =
// [0.44972058, 0.31864928] (printed to 8 digits: 5e-9). Octave lqr:
//   K = [0.44972058315779651, 0.31864927903058576]
//   S = [[14.138221493297586, 4.4972058315779648], [4.4972058315779648, 3.1864927903058575]]
//   P = -1.5807463951529319 +- 1.404794172036949i
// 1e-13 against Octave (well conditioned, residual 9e-16).
TEST(LqrPaper, CaseStudy) {
  const Matrix A = mat(2, 2, {0, 1, 1.0 / 40, 1.0 / 40}), B = mat(2, 1, {0, 10});
  const LqrResult l = lqr(A, B, mat(2, 2, {20, 0, 0, 1}), scalar(100));
  EXPECT_NEAR(l.K(0, 0), 0.449721, 5e-7);
  EXPECT_NEAR(l.K(0, 1), 0.318649, 5e-7);
  EXPECT_NEAR(l.K(0, 0), 0.44972058, 5e-9);
  EXPECT_NEAR(l.K(0, 1), 0.31864928, 5e-9);
  EXPECT_LE(rel(l.K, mat(1, 2, {0.44972058315779651, 0.31864927903058576})), 1e-13);
  EXPECT_LE(rel(l.P, mat(2, 2, {14.138221493297586, 4.4972058315779648, 4.4972058315779648, 3.1864927903058575})),
            1e-13);
  expect_poles(l.poles, {{-1.5807463951529319, 1.404794172036949}, {-1.5807463951529319, -1.404794172036949}},
               1e-13);
  EXPECT_LE(l.residual, 1e-14);
}

// The paper's inverted wheel pendulum: J = 1.89e-3 + 2.23e-4 + 0.04 * 0.081^2,
// A = [[0, 1], [(0.19 * 0.080 + 0.04 * 0.081) * 9.81 / J, -1.02e-3 / J]],
// B = [0; -2.23e-4 / J], Q = I, R = 30 -> K ~ [-1622.389, -181.396] (3
// decimals: 5e-4 absolute). Octave lqr:
//   K = [-1622.3892582139822, -181.39637141821242]
//   S = [[4637056.7404174684, 518460.31473522272], [518460.31473522272, 57968.098186772899]]
//   P = -8.9440677109204927, -8.5143361326881077
// scipy 1.10.1 solve_continuous_are: K = [-1622.3892581846, -181.3963714149]
// (10 decimals), 1.8e-11 relative from Octave's.
// 1e-12 against Octave (P ~ 5e6 for |B| ~ 0.1: residual 3e-15, X's
// conditioning ~ 1e3), 1e-10 against scipy.
TEST(LqrPaper, InvertedWheelPendulum) {
  const double J = 1.89e-3 + 2.23e-4 + 0.04 * 0.081 * 0.081;
  const Matrix A = mat(2, 2, {0, 1, (0.19 * 0.080 + 0.04 * 0.081) * 9.81 / J, -1.02e-3 / J});
  const Matrix B = mat(2, 1, {0, -2.23e-4 / J});
  const LqrResult l = lqr(A, B, Matrix::Identity(2, 2), scalar(30));
  EXPECT_NEAR(l.K(0, 0), -1622.389, 5e-4);
  EXPECT_NEAR(l.K(0, 1), -181.396, 5e-4);
  EXPECT_LE(rel(l.K, mat(1, 2, {-1622.3892582139822, -181.39637141821242})), 1e-12);
  EXPECT_LE(rel(l.K, mat(1, 2, {-1622.3892581846, -181.3963714149})), 1e-10);
  EXPECT_LE(rel(l.P, mat(2, 2, {4637056.7404174684, 518460.31473522272, 518460.31473522272, 57968.098186772899})),
            1e-12);
  expect_poles(l.poles, {{-8.9440677109204927, 0}, {-8.5143361326881077, 0}}, 1e-12);
  EXPECT_LE(l.residual, 1e-13);
}

// dlqr on the double integrator sampled at T = 0.1 (A = [[1, T], [0, 1]],
// B = [T^2 / 2; T]), Q = diag(1, 0.1), R = 0.01. Octave dlqr:
//   K = [7.6129579727359999, 4.5849349891723099]
//   S = [[6.022540785844539, 1.0124228365658265], [1.0124228365658265, 0.60911464074552224]]
//   P = 0.75172085560954449 +- 0.12036214599326234i
// 1e-13 (well conditioned, residual 3e-16).
TEST(LqrDiscrete, OctaveDoubleIntegrator) {
  const Matrix A = mat(2, 2, {1, 0.1, 0, 1}), B = mat(2, 1, {0.005, 0.1});
  const LqrResult l = dlqr(A, B, mat(2, 2, {1, 0, 0, 0.1}), scalar(0.01));
  EXPECT_LE(rel(l.K, mat(1, 2, {7.6129579727359999, 4.5849349891723099})), 1e-13);
  EXPECT_LE(rel(l.P, mat(2, 2, {6.022540785844539, 1.0124228365658265, 1.0124228365658265, 0.60911464074552224})),
            1e-13);
  expect_poles(l.poles, {{0.75172085560954449, 0.12036214599326234}, {0.75172085560954449, -0.12036214599326234}},
               1e-13);
  // u = -K x: the returned poles are those of A - B K.
  expect_poles(Eigen::EigenSolver<Matrix>(A - B * l.K, false).eigenvalues(),
               {{0.75172085560954449, 0.12036214599326234}, {0.75172085560954449, -0.12036214599326234}}, 1e-13);
  EXPECT_LE(l.residual, 1e-14);
}

// Scalar dlqr against the closed form of the scalar DARE (see
// DareClosedForm.Scalar): x from b^2 x^2 - (r (a^2 - 1) + q b^2) x - q r = 0,
// K = a b x / (r + b^2 x); an unstable a = 1.2 is stabilized: |a - b K| < 1.
TEST(LqrDiscrete, ScalarClosedForm) {
  const double a = 1.2, b = 0.5, q = 2, r = 0.3;
  const LqrResult l = dlqr(scalar(a), scalar(b), scalar(q), scalar(r));
  const double p = r * (a * a - 1) + q * b * b;
  const double x = (p + std::sqrt(p * p + 4 * b * b * q * r)) / (2 * b * b);
  const double k = a * b * x / (r + b * b * x);
  EXPECT_NEAR(l.P(0, 0), x, 1e-14 * x);
  EXPECT_NEAR(l.K(0, 0), k, 1e-14 * k);
  EXPECT_NEAR(l.poles(0).real(), a - b * k, 1e-14);
  EXPECT_LT(std::abs(a - b * k), 1.0);
}


// The LQ problem needs Q >= 0: lqr and dlqr refuse an indefinite Q, naming Q
// and its smallest eigenvalue, although care and dare solve these equations
// (test_care_carex.cpp: CAREX 2.5, CareValidation.IndefiniteQAccepted). A singular
// semidefinite Q (closed-form smallest eigenvalue exactly 0) is accepted, and
// an asymmetric Q is refused as such.
TEST(LqrValidation, IndefiniteQRefused) {
  const Matrix A = mat(2, 2, {0, 1, 1.0 / 40, 1.0 / 40}), B = mat(2, 1, {0, 10}), R = scalar(100);
  EXPECT_THAT(error_of([&] { lqr(A, B, mat(2, 2, {20, 0, 0, -1e-3}), R); }),
              HasSubstr("lqr: Q must be positive semidefinite, got smallest eigenvalue -0.001 "
                        "(Q = [[20, 0], [0, -0.001]])"));
  EXPECT_THAT(error_of([&] { dlqr(0.1 * A, B, mat(2, 2, {1, 1.001, 1.001, 1}), R); }),
              HasSubstr("dlqr: Q must be positive semidefinite, got smallest eigenvalue -0.001"));
  // CAREX 2.5 at eps = 1 (published X = [[2, 1], [1, 1]], solved by care).
  EXPECT_THAT(error_of([] { lqr(mat(2, 2, {2, 1, 4, 1}), mat(2, 1, {1, 1}), mat(2, 2, {-7, -3, -3, 0}), scalar(1)); }),
              HasSubstr("lqr: Q must be positive semidefinite, got smallest eigenvalue -8.10977"));
  EXPECT_NO_THROW(lqr(A, B, mat(2, 2, {1, 1, 1, 1}), R));
  EXPECT_THAT(error_of([&] { dlqr(A, B, mat(2, 2, {1, 0, 1, 1}), R); }), HasSubstr("dlqr: Q must be symmetric"));
}

// Errors name the function the user called (lqr / dlqr), not the solver.
TEST(LqrValidation, MessagesNameTheCaller) {
  const Matrix A = mat(2, 2, {0, 1, 0, 0}), B = mat(2, 1, {0, 1});
  EXPECT_THAT(error_of([&] { lqr(A, B, Matrix::Identity(2, 2), scalar(-2)); }),
              HasSubstr("lqr: R must be symmetric positive definite, got smallest eigenvalue -2"));
  EXPECT_THAT(error_of([&] { dlqr(A, B, Matrix::Identity(3, 3), scalar(1)); }),
              HasSubstr("dlqr: Q must be 2x2, got 3x3"));
  EXPECT_THAT(error_of([&] { lqr(mat(2, 2, {1, 0, 0, 2}), B, Matrix::Identity(2, 2), scalar(1)); }),
              HasSubstr("lqr: (A, B) must be stabilizable, but the eigenvalue 1 of A"));
  EXPECT_THAT(error_of([&] { lqr(Matrix::Zero(3, 2), B, Matrix::Identity(2, 2), scalar(1)); }),
              HasSubstr("lqr: A must be square"));
}

}  // namespace
