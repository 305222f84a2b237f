// State-space frequency response and system norms against closed forms and
// a direct complex solve.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "adrc/design/norms.hpp"
#include "adrc/design/state_space.hpp"
#include "matrix_util.hpp"

namespace adrc::design {
namespace {

using test::mat;

StateSpace ss(Matrix A, Matrix B, Matrix C, Matrix D, double Ts = 0) { return {A, B, C, D, Ts}; }

// A random stable system: A = -(shift) I + random, shifted until stable.
StateSpace random_stable(std::mt19937& g, int n, int m, int p, double Ts) {
  std::normal_distribution<double> N(0, 1);
  StateSpace s;
  s.A = Matrix::NullaryExpr(n, n, [&] { return N(g); });
  s.B = Matrix::NullaryExpr(n, m, [&] { return N(g); });
  s.C = Matrix::NullaryExpr(p, n, [&] { return N(g); });
  s.D = Matrix::NullaryExpr(p, m, [&] { return N(g); });
  s.Ts = Ts;
  const ComplexVector e = poles(s);
  if (Ts > 0) {
    s.A /= 1.05 * e.cwiseAbs().maxCoeff();  // spectral radius 1/1.05
  } else {
    s.A -= (e.real().maxCoeff() + 0.5) * Matrix::Identity(n, n);
  }
  return s;
}

TEST(FrequencyResponse, HessenbergSolveMatchesADirectSolve) {
  // Tolerance 1e-11 relative: both are backward stable solves of systems with
  // condition numbers below ~1e3 here.
  std::mt19937 g(7);
  for (int trial = 0; trial < 50; ++trial) {
    const int n = 1 + trial % 9, m = 1 + trial % 3, p = 1 + trial % 2;
    const StateSpace s = random_stable(g, n, m, p, trial % 2 ? 0.01 : 0);
    const FrequencyResponse fr(s);
    for (double w : {0.0, 0.1, 1.0, 7.0, 100.0}) {
      const std::complex<double> z = fr.variable(w);
      const ComplexMatrix ref =
          s.C.cast<std::complex<double>>() *
              (z * ComplexMatrix::Identity(n, n) - s.A.cast<std::complex<double>>())
                  .partialPivLu()
                  .solve(s.B.cast<std::complex<double>>()) +
          s.D.cast<std::complex<double>>();
      EXPECT_LT((fr(w) - ref).norm(), 1e-11 * (1 + ref.norm())) << "trial " << trial << " w " << w;
    }
  }
}

TEST(Hinfnorm, SecondOrderResonancePeakIsTheClosedForm) {
  // G = wn^2/(s^2 + 2 zeta wn s + wn^2): peak 1/(2 zeta sqrt(1 - zeta^2)) at
  // wn sqrt(1 - 2 zeta^2). AB13DD runs at tol 1e-10: 1e-8 relative allowed.
  for (double zeta : {0.05, 0.2, 0.5}) {
    const double wn = 3;
    const StateSpace s = ss(mat(2, 2, {0, 1, -wn * wn, -2 * zeta * wn}), mat(2, 1, {0, wn * wn}),
                            mat(1, 2, {1, 0}), Matrix::Zero(1, 1));
    const PeakGain p = hinfnorm(s);
    EXPECT_NEAR(p.value, 1 / (2 * zeta * std::sqrt(1 - zeta * zeta)), 1e-8 * p.value);
    EXPECT_NEAR(p.frequency, wn * std::sqrt(1 - 2 * zeta * zeta), 1e-4 * wn);
  }
}

TEST(Hinfnorm, UnstableIsInfiniteAndAStaticGainIsItsNorm) {
  EXPECT_TRUE(std::isinf(hinfnorm(ss(test::scalar(1), test::scalar(1), test::scalar(1), test::scalar(0))).value));
  const PeakGain p = hinfnorm(ss(Matrix(0, 0), Matrix(0, 2), Matrix(2, 0), mat(2, 2, {3, 0, 0, 4})));
  EXPECT_DOUBLE_EQ(p.value, 4);
}

TEST(Hinfnorm, IsAttainedAndBoundsADenseGridOnRandomSystems) {
  // The norm is a supremum: the gain at the returned frequency equals it
  // (1e-9 relative, AB13DD's tolerance 1e-10 with margin), and no point of a
  // dense grid exceeds it.
  std::mt19937 g(11);
  for (int trial = 0; trial < 40; ++trial) {
    const double Ts = trial % 2 ? 0.05 : 0;
    const StateSpace s = random_stable(g, 1 + trial % 6, 1 + trial % 3, 1 + (trial / 3) % 3, Ts);
    const PeakGain p = hinfnorm(s);
    const FrequencyResponse fr(s);
    const auto sv = [&](double w) {
      return Eigen::JacobiSVD<ComplexMatrix>(std::isinf(w) ? ComplexMatrix(s.D.cast<std::complex<double>>()) : fr(w))
          .singularValues()(0);
    };
    EXPECT_NEAR(sv(p.frequency), p.value, 1e-9 * p.value) << "trial " << trial;
    const double wmax = Ts > 0 ? 3.14159265358979 / Ts : 1e3;
    for (int k = 0; k <= 2000; ++k) {
      const double w = Ts > 0 ? wmax * k / 2000.0 : 1e-3 * std::pow(1e6, k / 2000.0);
      EXPECT_LE(sv(w), p.value * (1 + 1e-9)) << "trial " << trial << " w " << w;
    }
  }
}

TEST(H2norm, FirstOrderClosedForms) {
  // 1/(s + a): sqrt(1/(2a)). 1/(z - a): impulse response 0, 1, a, a^2, ...,
  // so sqrt(1/(1 - a^2)). Tolerance 1e-12 relative: one Lyapunov solve.
  for (double a : {0.5, 2.0, 40.0})
    EXPECT_NEAR(h2norm(ss(test::scalar(-a), test::scalar(1), test::scalar(1), test::scalar(0))),
                std::sqrt(1 / (2 * a)), 1e-12);
  for (double a : {-0.9, 0.1, 0.7})
    EXPECT_NEAR(h2norm(ss(test::scalar(a), test::scalar(1), test::scalar(1), test::scalar(0), 0.1)),
                std::sqrt(1 / (1 - a * a)), 1e-12);
  // Discrete feedthrough counts: 2 + 1/(z - 0.5): sqrt(4 + 1/(1 - 0.25)).
  EXPECT_NEAR(h2norm(ss(test::scalar(0.5), test::scalar(1), test::scalar(1), test::scalar(2), 0.1)),
              std::sqrt(4 + 1 / 0.75), 1e-12);
  EXPECT_TRUE(std::isinf(h2norm(ss(test::scalar(-1), test::scalar(1), test::scalar(1), test::scalar(1)))));
  EXPECT_TRUE(std::isinf(h2norm(ss(test::scalar(1), test::scalar(1), test::scalar(1), test::scalar(0)))));
}

TEST(H2norm, MatchesTheImpulseResponseSumOnRandomDiscreteSystems) {
  // sum_k ||C A^k B||_F^2 + ||D||_F^2, truncated where A^k < 1e-20.
  std::mt19937 g(5);
  for (int trial = 0; trial < 20; ++trial) {
    const StateSpace s = random_stable(g, 1 + trial % 5, 1 + trial % 2, 1 + trial % 3, 0.1);
    double sum = s.D.squaredNorm();
    Matrix Ak = Matrix::Identity(s.order(), s.order());
    for (int k = 0; k < 5000 && Ak.norm() > 1e-20; ++k, Ak = s.A * Ak) sum += (s.C * Ak * s.B).squaredNorm();
    EXPECT_NEAR(h2norm(s), std::sqrt(sum), 1e-9 * std::sqrt(sum)) << "trial " << trial;
  }
}

}  // namespace
}  // namespace adrc::design
