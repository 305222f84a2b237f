// The Eigen-only kernels of portable.hpp (care, dare, lyap, dlyap, place,
// hinfnorm, h2norm) against independent values: SLICOT (the public
// functions of a native build: SB02OD, SB01BD, AB13DD, SB03MD), closed forms,
// and Kronecker-product solves. Nothing is compared with this code's own
// earlier output. Without SLICOT (ADRC_WITH_SLICOT=OFF) the public functions
// are the portable ones, so the comparisons with SLICOT are skipped; the
// closed forms and the refusals still run.
//
// Tolerances: X is compared with SLICOT's in the relative Frobenius norm to
// kXRtol = 1e-10. Both solutions are refined to a residual at rounding level
// (<= 1e-13 here), so they differ by ~ cond eps: for the well-conditioned
// CAREX/DAREX cases by <= 3.4e-12, for the random systems below by <= 9.3e-11
// (the worst, a single-input draw with ||X|| = 1.4e5 and small X
// eigenvalues, is ill conditioned itself). Each test prints its measured
// maximum. An ill-conditioned example gets a looser tolerance stated with
// it, tied to its condition (the accuracy test_care_carex.cpp finds for SLICOT
// itself against a 60-digit reference).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "matrix_util.hpp"
#include "place_poles.hpp"
#include "riccati_examples.hpp"
#include "adrc/design/care.hpp"
#include "adrc/design/ctrb.hpp"
#include "adrc/design/error.hpp"
#include "adrc/design/norms.hpp"
#include "adrc/design/place.hpp"
#include "adrc/design/portable.hpp"
#include "adrc/design/state_space.hpp"

namespace {

namespace portable = adrc::design::portable;
using adrc::design::ComplexVector;
using adrc::design::kPlaceRtol;
using adrc::design::kRiccatiResidualTol;
using adrc::design::kWithSlicot;
using adrc::design::Matrix;
using adrc::design::PeakGain;
using adrc::design::PlaceResult;
using adrc::design::RiccatiSolution;
using adrc::design::StateSpace;
using adrc::design::test::darex_examples;
using adrc::design::test::carex_examples;
using adrc::design::test::error_of;
using adrc::design::test::mat;
using adrc::design::test::rel;
using adrc::design::test::RiccatiExample;
using adrc::design::test::scalar;
using ::testing::HasSubstr;

constexpr double kXRtol = 1e-10;
constexpr const char* kNoSlicot = "built without SLICOT (ADRC_WITH_SLICOT=OFF): the public solver is the portable one";

// Looser, stated tolerances for the ill-conditioned examples (else kXRtol):
// the accuracy test_care_carex.cpp documents for SLICOT's X against a 60-digit
// reference, which bounds how far two correct solvers can be apart.
double carex_tol(const std::string& name) {
  if (name == "CAREX 2.4 eps=0.000000") return 2e-9;  // cond(X) ~ 1/eps = 1e7: eps_mach/eps
  if (name == "CAREX 2.5 eps=0.000100") return 1e-9;  // eigenvalue gap 2 eps: eps_mach/eps
  if (name == "CAREX 2.8 eps=0.000001") return 1e-2;  // beyond double precision (SLICOT off by 1.5e-3)
  if (name == "CAREX 4.1") return 1e-8;               // X spans 0 .. 2.4e9 (SLICOT off by 1.4e-9)
  return kXRtol;
}

// Same checks on any returned solution: residual accepted, poles stable.
void expect_stabilizing(const RiccatiSolution& s, bool discrete) {
  EXPECT_LE(s.residual, kRiccatiResidualTol);
  for (Eigen::Index i = 0; i < s.poles.size(); ++i) {
    if (discrete)
      EXPECT_LT(std::abs(s.poles(i)), 1.0);
    else
      EXPECT_LT(s.poles(i).real(), 0.0);
  }
}

void compare_examples(const std::vector<RiccatiExample>& examples, bool discrete) {
  double worst = 0;
  std::string worst_name;
  for (const RiccatiExample& e : examples) {
    SCOPED_TRACE(e.name);
    const RiccatiSolution ref = discrete ? adrc::design::dare(e.A, e.B, e.Q, e.R) : adrc::design::care(e.A, e.B, e.Q, e.R);
    const RiccatiSolution s = discrete ? portable::dare(e.A, e.B, e.Q, e.R) : portable::care(e.A, e.B, e.Q, e.R);
    const double err = rel(s.X, ref.X);
    std::printf("  %-24s n = %3d  rel X error %.2e  residual %.1e (SLICOT %.1e)\n", e.name.c_str(),
                int(e.A.rows()), err, s.residual, ref.residual);
    EXPECT_LE(err, discrete ? kXRtol : carex_tol(e.name));
    expect_stabilizing(s, discrete);
    if (err > worst && (discrete || carex_tol(e.name) == kXRtol)) worst = err, worst_name = e.name;
  }
  std::printf("  max rel X error over the examples at kXRtol: %.2e (%s)\n", worst, worst_name.c_str());
}

TEST(PortableRiccati, CarexMatchesSlicot) {
  if (!kWithSlicot) GTEST_SKIP() << kNoSlicot;
  compare_examples(carex_examples(), false);
}

TEST(PortableRiccati, DarexMatchesSlicot) {
  if (!kWithSlicot) GTEST_SKIP() << kNoSlicot;
  compare_examples(darex_examples(), true);
}

// A seeded random system: n in 1..8, m in 1..n, A with entries N(0, 1)
// (typically unstable modes; for the DARE scaled to spectral radius 0.5 ..
// 1.5), B N(0, 1) (stabilizable almost surely; checked), Q = C'C + 0.01 I
// with C p x n, R = S'S + 0.1 I.
struct RandomProblem {
  Matrix A, B, Q, R;
};
RandomProblem random_problem(std::mt19937& gen, bool discrete) {
  std::normal_distribution<double> N(0, 1);
  std::uniform_int_distribution<int> dn(1, 8);
  const int n = dn(gen), m = std::uniform_int_distribution<int>(1, n)(gen),
            p = std::uniform_int_distribution<int>(1, n)(gen);
  const auto rnd = [&](int r, int c) {
    Matrix M(r, c);
    for (int i = 0; i < r; ++i)
      for (int j = 0; j < c; ++j) M(i, j) = N(gen);
    return M;
  };
  RandomProblem P;
  P.A = rnd(n, n);
  if (discrete) {
    const double rho = Eigen::EigenSolver<Matrix>(P.A, false).eigenvalues().cwiseAbs().maxCoeff();
    P.A *= std::uniform_real_distribution<double>(0.5, 1.5)(gen) / rho;
  }
  P.B = rnd(n, m);
  const Matrix C = rnd(p, n), S = rnd(m, m);
  P.Q = C.transpose() * C + 0.01 * Matrix::Identity(n, n);
  P.R = S.transpose() * S + 0.1 * Matrix::Identity(m, m);
  return P;
}

void compare_random(bool discrete) {
  std::mt19937 gen(discrete ? 2026 : 15);
  double worst = 0, worst_k = 0;
  int count = 0;
  for (int k = 0; k < 250; ++k) {
    const RandomProblem P = random_problem(gen, discrete);
    ASSERT_TRUE(adrc::design::is_stabilizable(P.A, P.B, discrete)) << k;
    const RiccatiSolution ref = discrete ? adrc::design::dare(P.A, P.B, P.Q, P.R) : adrc::design::care(P.A, P.B, P.Q, P.R);
    const RiccatiSolution s = discrete ? portable::dare(P.A, P.B, P.Q, P.R) : portable::care(P.A, P.B, P.Q, P.R);
    const double err = rel(s.X, ref.X), kerr = rel(s.K, ref.K);
    EXPECT_LE(err, kXRtol) << "system " << k << ", n = " << P.A.rows() << ", m = " << P.B.cols();
    expect_stabilizing(s, discrete);
    worst = std::max(worst, err);
    worst_k = std::max(worst_k, kerr);
    ++count;
  }
  std::printf("  %d random %s: max rel X error %.2e, max rel K error %.2e\n", count, discrete ? "DAREs" : "CAREs",
              worst, worst_k);
}

TEST(PortableRiccati, RandomCareMatchesSlicot) {
  if (!kWithSlicot) GTEST_SKIP() << kNoSlicot;
  compare_random(false);
}

TEST(PortableRiccati, RandomDareMatchesSlicot) {
  if (!kWithSlicot) GTEST_SKIP() << kNoSlicot;
  compare_random(true);
}

// Closed forms (as test_care.cpp derives them), in every build: the scalar
// CARE's stabilizing root x = r (a + sqrt(a^2 + b^2 q / r)) / b^2 and the
// scalar DARE's positive root, to 1e-13 relative (well conditioned).
TEST(PortableRiccati, ScalarClosedForms) {
  struct Case { double a, b, q, r; };
  for (const Case c : {Case{1, 1, 1, 1}, Case{-2, 0.5, 3, 0.1}, Case{0, 2, 5, 7}, Case{10, 1, 1e-3, 1}}) {
    const RiccatiSolution s = portable::care(scalar(c.a), scalar(c.b), scalar(c.q), scalar(c.r));
    const double x = c.r * (c.a + std::sqrt(c.a * c.a + c.b * c.b * c.q / c.r)) / (c.b * c.b);
    EXPECT_NEAR(s.X(0, 0), x, 1e-13 * x) << c.a << " " << c.b << " " << c.q << " " << c.r;
  }
  for (const Case c : {Case{1, 1, 1, 1}, Case{0.5, 2, 3, 0.1}, Case{1.5, 0.3, 0.2, 4}, Case{-3, 1, 1, 1e-2}}) {
    const RiccatiSolution s = portable::dare(scalar(c.a), scalar(c.b), scalar(c.q), scalar(c.r));
    const double p = c.r * (c.a * c.a - 1) + c.q * c.b * c.b;
    const double x = (p + std::sqrt(p * p + 4 * c.b * c.b * c.q * c.r)) / (2 * c.b * c.b);
    EXPECT_NEAR(s.X(0, 0), x, 1e-13 * x) << c.a << " " << c.b << " " << c.q << " " << c.r;
  }
  // Indefinite Q with a stabilizing solution: CAREX 2.5's X = [[2, 1], [1, 1]]
  // at eps = 1 (published), and the scalar DARE (0.5, 1, -10, 1), x = -9.72...
  // with r + b^2 x < 0 (test_care.cpp).
  const RiccatiSolution s = portable::care(mat(2, 2, {2, 1, 4, 1}), mat(2, 1, {1, 1}), mat(2, 2, {-7, -3, -3, 0}),
                                           scalar(1));
  EXPECT_LE(rel(s.X, mat(2, 2, {2, 1, 1, 1})), 1e-13);
  const double p = 0.25 - 1 - 10, x1 = (p - std::sqrt(p * p - 40)) / 2;
  EXPECT_NEAR(portable::dare(scalar(0.5), scalar(1), scalar(-10), scalar(1)).X(0, 0), x1, 1e-13 * std::abs(x1));
}

// Refusals: a DesignError naming the function and the cause, never a matrix.
TEST(PortableRiccati, RefusesNonStabilizable) {
  const Matrix A = mat(2, 2, {1, 0, 0, -1}), B = mat(2, 1, {0, 1}), I = Matrix::Identity(2, 2);
  EXPECT_THAT(error_of([&] { portable::care(A, B, I, scalar(1)); }),
              HasSubstr("care: (A, B) must be stabilizable, but the eigenvalue 1 of A"));
  EXPECT_THAT(error_of([&] { portable::dare(mat(2, 2, {2, 0, 0, 0.5}), B, I, scalar(1)); }),
              HasSubstr("dare: (A, B) must be stabilizable, but the eigenvalue 2 of A (|lambda| >= 1)"));
}

// Indefinite Q with Hamiltonian eigenvalues on the imaginary axis: the
// scalar CARE with a^2 + b^2 q / r = -1 (H has +-i), CAREX 2.5 at eps = 0
// (+-i double), A = Q = 0 (a marginal mode Q does not see), and the scalar
// DARE with the symplectic pencil's eigenvalues (1 +- i sqrt 3)/2 on the
// unit circle.
TEST(PortableRiccati, RefusesBoundaryEigenvalues) {
  std::string msg = error_of([] { portable::care(scalar(1), scalar(1), scalar(-2), scalar(1)); });
  EXPECT_THAT(msg, HasSubstr("care: no stabilizing solution exists"));
  EXPECT_THAT(msg, HasSubstr("Hamiltonian's eigenvalue closest to the imaginary axis is 0+1j (|Re| = "));
  msg = error_of([] {
    portable::care(mat(2, 2, {3, 1, 4, 2}), mat(2, 1, {1, 1}), mat(2, 2, {-11, -5, -5, -2}), scalar(1));
  });
  EXPECT_THAT(msg, HasSubstr("care: "));
  EXPECT_THAT(msg, HasSubstr("no stabilizing solution"));
  msg = error_of([] { portable::care(scalar(0), scalar(1), scalar(0), scalar(1)); });
  EXPECT_THAT(msg, HasSubstr("care: no stabilizing solution exists"));
  EXPECT_THAT(msg, HasSubstr("imaginary axis"));
  msg = error_of([] { portable::dare(scalar(1), scalar(1), scalar(-1), scalar(1)); });
  EXPECT_THAT(msg, HasSubstr("dare: "));
  EXPECT_THAT(msg, HasSubstr("no stabilizing solution"));
  EXPECT_THAT(msg, HasSubstr("symplectic pencil's eigenvalue closest to the unit circle is 0.5"));
}

TEST(PortableRiccati, RefusesRNotPositiveDefinite) {
  const Matrix A = mat(2, 2, {0, 1, 1.0 / 40, 1.0 / 40}), B = mat(2, 1, {0, 10}), Q = mat(2, 2, {20, 0, 0, 1});
  EXPECT_THAT(error_of([&] { portable::care(A, B, Q, scalar(-1)); }),
              HasSubstr("care: R must be symmetric positive definite, got smallest eigenvalue -1"));
  EXPECT_THAT(error_of([&] { portable::dare(A, B, Q, scalar(0)); }),
              HasSubstr("dare: R must be symmetric positive definite"));
}

// lyap / dlyap against the Kronecker form, (I (x) A + A (x) I) vec X =
// -vec Q and (A (x) A - I) vec X = -vec Q, solved by full-pivoting LU: an
// independent O(n^6) solve. 1e-12 relative (stable random A, well
// conditioned).
TEST(PortableLyapunov, MatchesKroneckerForm) {
  std::mt19937 gen(7);
  std::normal_distribution<double> N(0, 1);
  double worst = 0;
  for (int k = 0; k < 50; ++k) {
    const int n = 1 + k % 6;
    Matrix A(n, n), C(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) A(i, j) = N(gen), C(i, j) = N(gen);
    const Matrix Q = C * C.transpose();
    for (const bool discrete : {false, true}) {
      const Eigen::VectorXcd ev = Eigen::EigenSolver<Matrix>(A, false).eigenvalues();
      const Matrix As = discrete ? Matrix(A * (0.9 / ev.cwiseAbs().maxCoeff()))
                                 : Matrix(A - (ev.real().maxCoeff() + 0.5) * Matrix::Identity(n, n));
      const Matrix I = Matrix::Identity(n, n);
      Matrix K(n * n, n * n);
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
        {
          Matrix blk = discrete ? Matrix(As(i, j) * As) : Matrix(As(i, j) * I);
          if (!discrete && i == j) blk += As;
          K.block(i * n, j * n, n, n) = blk;
        }
      if (discrete) K -= Matrix::Identity(n * n, n * n);
      // vec(A X B) = (B' (x) A) vec X (column-major vec): A X + X A' has
      // (I (x) A + A (x) I); A X A' has (A (x) A).
      const Eigen::VectorXd x = K.fullPivLu().solve(-Eigen::Map<const Eigen::VectorXd>(Q.data(), n * n));
      const Matrix Xk = Eigen::Map<const Matrix>(x.data(), n, n);
      const Matrix X = discrete ? portable::dlyap(As, Q) : portable::lyap(As, Q);
      EXPECT_LE(rel(X, Xk), 1e-12) << k << (discrete ? " dlyap" : " lyap");
      worst = std::max(worst, rel(X, Xk));
    }
  }
  std::printf("  lyap/dlyap vs Kronecker: max rel error %.2e\n", worst);
  EXPECT_THAT(error_of([] { portable::lyap(mat(2, 2, {0, 1, -1, 0}), Matrix::Identity(2, 2)); }),
              HasSubstr("lyap: the Lyapunov equation is singular"));
}

// ---------------------------------------------------------------------------
// place
// ---------------------------------------------------------------------------

// n distinct stable poles: real ones and conjugate pairs (+imag first).
ComplexVector random_poles(std::mt19937& gen, int n) {
  std::uniform_real_distribution<double> re(-5, -0.2), im(0.1, 4);
  ComplexVector p(n);
  for (int i = 0; i < n;) {
    if (i + 1 < n && std::uniform_int_distribution<int>(0, 1)(gen)) {
      const std::complex<double> z(re(gen), im(gen));
      p(i++) = z;
      p(i++) = std::conj(z);
    } else {
      p(i++) = re(gen);
    }
  }
  return p;
}

// The pole accuracy to expect: kPlaceRtol, or the rounding of eig itself,
// eps cond(V) ||A - BK||_F relative to the poles' scale (Bauer-Fike; cond(V)
// of the unit-column eigenvectors, PlaceResult::cond), if larger: a random
// draw can have cond(V) ~ 1e7, where SB01BD's poles are off by ~1e-8 too.
double pole_rtol(const Matrix& A, const Matrix& B, const PlaceResult& r) {
  const double scale = std::max(r.poles.cwiseAbs().maxCoeff(), A.norm());
  return std::max(kPlaceRtol, 10 * std::numeric_limits<double>::epsilon() * r.cond * (A - B * r.K).norm() / scale);
}

// Single input: the gain is unique, so the controller-Hessenberg method and
// SB01BD must agree; the poles are within kPlaceRtol (relative) of the
// requested ones (pole_rtol). K itself is compared to 1e-8 relative: its sensitivity is
// the eigenvalues' (cond of the closed-loop eigenvectors, up to ~1e4 here).
TEST(PortablePlace, SingleInputMatchesSb01bd) {
  if (!kWithSlicot) GTEST_SKIP() << kNoSlicot;
  std::mt19937 gen(11);
  std::normal_distribution<double> N(0, 1);
  double worst_pole = 0, worst_k = 0;
  int refused = 0;
  for (int k = 0; k < 200; ++k) {
    const int n = 1 + k % 8;
    Matrix A(n, n), B(n, 1);
    for (int i = 0; i < n; ++i) {
      B(i, 0) = N(gen);
      for (int j = 0; j < n; ++j) A(i, j) = N(gen);
    }
    const ComplexVector p = random_poles(gen, n);
    PlaceResult ref;
    try {
      ref = adrc::design::place_result(A, B, p);
    } catch (const adrc::design::DesignError& e) {
      // SB01BD's gain failed its own verification: too ill conditioned for
      // a reference. The portable one must then be verified or refused.
      ++refused;
      try {
        const PlaceResult r = portable::place_result(A, B, p);
        EXPECT_LE(r.pole_error, pole_rtol(A, B, r));
      } catch (const adrc::design::DesignError& ep) {
        EXPECT_THAT(ep.what(), HasSubstr("place: "));
      }
      continue;
    }
    PlaceResult r;
    try {
      r = portable::place_result(A, B, p);
    } catch (const adrc::design::DesignError& e) {
      // Verified for SB01BD (which LAPACK it runs on decides, at the
      // margin) but refused here: only where eig's own rounding of the gain
      // (Bauer-Fike: pole_rtol of SB01BD's result) is at the tolerance, so
      // that no check can tell a good gain there.
      ++refused;
      const double scale = std::max(ref.poles.cwiseAbs().maxCoeff(), A.norm());
      const double rounding = std::numeric_limits<double>::epsilon() * ref.cond * (A - B * ref.K).norm() / scale;
      std::printf("  draw %d: SB01BD verified (eig rounding %.2e), the portable gain refused\n", k, rounding);
      EXPECT_GE(rounding, 0.1 * kPlaceRtol) << k << ": " << e.what();
      continue;
    }
    EXPECT_TRUE(r.method == "hessenberg" || r.method == "knv0") << r.method;
    EXPECT_LE(r.pole_error, pole_rtol(A, B, r)) << k << ", SB01BD: " << ref.pole_error << ", cond " << r.cond;
    EXPECT_LE(rel(r.K, ref.K), 1e-8) << k << ", cond " << r.cond;
    worst_pole = std::max(worst_pole, r.pole_error);
    worst_k = std::max(worst_k, rel(r.K, ref.K));
  }
  std::printf("  200 SISO placements: max pole error %.2e, max rel K difference to SB01BD %.2e (%d where one of them "
              "failed verification)\n", worst_pole, worst_k, refused);
  EXPECT_LE(refused, 10);
}

// Several inputs: both builds pick the better verified of KNV and a second
// method (SB01BD, or the Hessenberg method on B v); the poles are within
// pole_rtol.
TEST(PortablePlace, MultiInputMatchesPlace) {
  if (!kWithSlicot) GTEST_SKIP() << kNoSlicot;
  std::mt19937 gen(12);
  std::normal_distribution<double> N(0, 1);
  double worst = 0, worst_ref = 0;
  for (int k = 0; k < 200; ++k) {
    const int n = 2 + k % 7, m = 2 + k % (n - 1);
    Matrix A(n, n), B(n, m);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < m; ++j) B(i, j) = N(gen);
      for (int j = 0; j < n; ++j) A(i, j) = N(gen);
    }
    const ComplexVector p = random_poles(gen, n);
    const PlaceResult ref = adrc::design::place_result(A, B, p);
    const PlaceResult r = portable::place_result(A, B, p);
    EXPECT_LE(r.pole_error, pole_rtol(A, B, r)) << k << " " << r.method;
    worst = std::max(worst, r.pole_error);
    worst_ref = std::max(worst_ref, ref.pole_error);
  }
  std::printf("  200 MIMO placements: max pole error %.2e (SLICOT build's place: %.2e)\n", worst, worst_ref);
}

// A pole repeated more often than rank(B) (KNV refuses it): SB01BD places it
// natively; the portable place uses the single-input method on B v. Four
// poles at -1 with m = 2: a 4-fold defective eigenvalue, verified to
// kPlaceRtol^(1/4) (place.hpp).
TEST(PortablePlace, MultiplicityAboveRankB) {
  const Matrix A = mat(4, 4, {0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 1, 2, 3, 4});
  const Matrix B = mat(4, 2, {0, 0, 1, 0, 0, 0, 0, 1});
  const ComplexVector p = adrc::design::test::poles({-1, -1, -1, -1});
  const PlaceResult r = portable::place_result(A, B, p);
  EXPECT_EQ(r.method, "hessenberg_bv");
  EXPECT_LE(r.pole_error, std::pow(kPlaceRtol, 0.25));
}

// Closed form: the triple integrator x''' = u in controller form, poles
// -1, -2, -3: (s + 1)(s + 2)(s + 3) = s^3 + 6 s^2 + 11 s + 6, so K = [6, 11, 6].
TEST(PortablePlace, ClosedFormTripleIntegrator) {
  const Matrix A = mat(3, 3, {0, 1, 0, 0, 0, 1, 0, 0, 0}), B = mat(3, 1, {0, 0, 1});
  const Matrix K = portable::place(A, B, adrc::design::test::poles({-1, -2, -3}));
  EXPECT_LE(rel(K, mat(1, 3, {6, 11, 6})), 1e-14);
  EXPECT_THAT(error_of([] { portable::place(mat(2, 2, {1, 0, 0, 2}), mat(2, 1, {1, 0}),
                                            adrc::design::test::poles({-1, -2})); }),
              HasSubstr("place: (A, B) must be controllable"));
}

// ---------------------------------------------------------------------------
// Norms
// ---------------------------------------------------------------------------

StateSpace ss(const Matrix& A, const Matrix& B, const Matrix& C, const Matrix& D, double Ts = 0) {
  return StateSpace{A, B, C, D, Ts};
}

// Closed forms: 1/(s + a): ||G||_inf = 1/a at w = 0, ||G||_2 = 1/sqrt(2a);
// w0^2/(s^2 + 2 z w0 s + w0^2), z < 1/sqrt 2: peak 1/(2 z sqrt(1 - z^2)) at
// w0 sqrt(1 - 2 z^2); b/(z - a), Ts = 0.1: ||G||_inf = |b|/(1 - |a|) (at
// w = 0 for a > 0, at the Nyquist frequency for a < 0), ||G||_2 =
// |b|/sqrt(1 - a^2). 1e-12 relative.
TEST(PortableNorms, ClosedForms) {
  const PeakGain g1 = portable::hinfnorm(ss(scalar(-2), scalar(1), scalar(1), scalar(0)));
  EXPECT_NEAR(g1.value, 0.5, 1e-12);
  EXPECT_NEAR(portable::h2norm(ss(scalar(-2), scalar(1), scalar(1), scalar(0))), 0.5, 1e-12);
  for (const double z : {0.05, 0.2, 0.5}) {
    const double w0 = 3;
    const PeakGain g = portable::hinfnorm(ss(mat(2, 2, {0, 1, -w0 * w0, -2 * z * w0}), mat(2, 1, {0, 1}),
                                             mat(1, 2, {w0 * w0, 0}), scalar(0)));
    EXPECT_NEAR(g.value, 1 / (2 * z * std::sqrt(1 - z * z)), 1e-12 * g.value) << z;
    EXPECT_NEAR(g.frequency, w0 * std::sqrt(1 - 2 * z * z), 1e-6 * w0) << z;
  }
  for (const double a : {0.5, -0.8}) {
    const StateSpace d = ss(scalar(a), scalar(1), scalar(2), scalar(0), 0.1);
    EXPECT_NEAR(portable::hinfnorm(d).value, 2 / (1 - std::abs(a)), 1e-12 * 2 / (1 - std::abs(a))) << a;
    EXPECT_NEAR(portable::h2norm(d), 2 / std::sqrt(1 - a * a), 1e-12) << a;
  }
}

// Seeded random stable systems (n 1..8, m, p 1..3, D random; continuous
// ones shifted to max Re = -0.05 .. -1, discrete ones scaled to spectral
// radius 0.3 .. 0.97) against AB13DD and SB03MD: 1e-10 relative, AB13DD's
// own tolerance (TOL = 1e-10 in norms.cpp).
TEST(PortableNorms, RandomMatchSlicot) {
  if (!kWithSlicot) GTEST_SKIP() << kNoSlicot;
  std::mt19937 gen(13);
  std::normal_distribution<double> N(0, 1);
  std::uniform_real_distribution<double> U(0, 1);
  double worst_inf = 0, worst_2 = 0;
  for (int k = 0; k < 200; ++k) {
    const bool discrete = k % 2 == 1;
    const int n = 1 + k % 8, m = 1 + (k / 8) % 3, p = 1 + (k / 24) % 3;
    const auto rnd = [&](int r, int c) {
      Matrix M(r, c);
      for (int i = 0; i < r; ++i)
        for (int j = 0; j < c; ++j) M(i, j) = N(gen);
      return M;
    };
    Matrix A = rnd(n, n);
    const Eigen::VectorXcd ev = Eigen::EigenSolver<Matrix>(A, false).eigenvalues();
    if (discrete)
      A *= (0.3 + 0.67 * U(gen)) / ev.cwiseAbs().maxCoeff();
    else
      A -= (ev.real().maxCoeff() + 0.05 + 0.95 * U(gen)) * Matrix::Identity(n, n);
    const StateSpace sys = ss(A, rnd(n, m), rnd(p, n), discrete ? rnd(p, m) : Matrix(0.5 * rnd(p, m)),
                              discrete ? 0.01 : 0.0);
    const double ref = adrc::design::hinfnorm(sys).value, got = portable::hinfnorm(sys).value;
    EXPECT_NEAR(got, ref, 1e-10 * ref) << k << (discrete ? " discrete" : " continuous");
    worst_inf = std::max(worst_inf, std::abs(got - ref) / ref);
    StateSpace sys2 = sys;
    if (!discrete) sys2.D.setZero();  // the continuous H2 norm needs D = 0
    const double ref2 = adrc::design::h2norm(sys2), got2 = portable::h2norm(sys2);
    EXPECT_NEAR(got2, ref2, 1e-10 * ref2) << k;
    worst_2 = std::max(worst_2, std::abs(got2 - ref2) / ref2);
  }
  std::printf("  200 random systems: max rel H-inf difference %.2e, max rel H2 difference %.2e\n", worst_inf,
              worst_2);
}

}  // namespace
