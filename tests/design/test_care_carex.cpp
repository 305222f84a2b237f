// care on the CAREX benchmark collection.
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
// size, 3.x scalable, 4.x parameter-dependent scalable. The data below are
// built from the report's formulas; during development they were compared
// with the output of SLICOT 5.0's BB01AD and agree exactly (CAREX 2.6's A to
// 1 ulp, from the evaluation order of V diag(.) V).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "care_test_util.hpp"
#include "matrix_util.hpp"
#include "riccati_examples.hpp"
#include "adrc/design/care.hpp"

namespace adrc::design {
namespace {

using namespace test;
using ::testing::HasSubstr;

const double kPi = std::acos(-1.0);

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

}  // namespace
}  // namespace adrc::design
