// place_result for m > 1: the robust KNV method 0 (place_knv.cpp) against
// published examples, and the choice between it and SB01BD.
//
// Examples. KNV 1 and 2 are examples 1 and 2 of Kautsky, Nichols & Van
// Dooren (1985), "Robust pole assignment in linear state feedback", Int. J.
// Control 41(5): the chemical reactor (Munro 1979) with the poles of
// scipy's test_ltisys.py (TestPlacePoles.test_real), and the distillation
// column (Klein & Moore 1977) with the poles of Modelica_LinearSystems2's
// WorkInProgress/Tests/Design/data_Kautsky2.mo (B(2,1) = 0.0638 as there;
// harold's test_static_ctrl_design.py, byersnash_A_B_test_pairs, prints
// 0.638). The others are the Byers & Nash (1989) set as harold lists it
// (nuclear rocket engine, Atkinson's MIMO system, drum boiler, the aircraft
// examples of Kautsky & Nichols 1983, Byers & Nash's ill-conditioned one);
// that list gives no poles, so the poles here are ours.
//
// Reference conditioning: cond_2 of the unit-column eigenvectors of A - BK
// for scipy 1.10's place_poles(A, B, p, maxiter=100) (Tits-Yang), computed
// with numpy; adrc's measured value is in each comment.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <complex>
#include <string>

#include "matrix_util.hpp"
#include "place_poles.hpp"
#include "adrc/design/place.hpp"
#include "adrc/design/portable.hpp"

namespace {

using adrc::design::ComplexVector;
using adrc::design::Matrix;
using adrc::design::place;
using adrc::design::place_result;
using adrc::design::PlaceResult;
using adrc::design::test::mat;
using adrc::design::test::poles;
using ::testing::HasSubstr;
using cplx = std::complex<double>;

// The robust method's result: poles to 1e-12 relative (eigenvalue rounding
// ~ eps * cond(X) * ||A - BK|| / max |p|: below 1e-12 for every example
// here, cond <= 1.3e4), and cond(X) within `cond_factor` of scipy's.
void expect_robust(const Matrix& A, const Matrix& B, const ComplexVector& p, double scipy_cond,
                   double cond_factor = 1.01) {
  const PlaceResult r = place_result(A, B, p);
  EXPECT_EQ(r.method, "knv0");
  EXPECT_LE(r.pole_error, 1e-12);
  EXPECT_LE(r.cond, cond_factor * scipy_cond);
  EXPECT_GE(r.cond, 1.0);
  // The reported poles are eig(A - BK), paired with the request.
  EXPECT_LE((r.poles - p).cwiseAbs().maxCoeff(), 1e-12 * p.cwiseAbs().maxCoeff());
  EXPECT_EQ(place(A, B, p), r.K);
}

// KNV example 1. scipy: cond 4.513; adrc 4.437 (after 100 sweeps: |det X|
// still creeps up by > 1e-8 a sweep).
TEST(PlaceKnvPaper, Example1ChemicalReactor) {
  const Matrix A = mat(4, 4, {1.38, -0.2077, 6.715, -5.676, -0.5814, -4.29, 0, 0.675, 1.067, 4.273, -6.654, 5.893,
                              0.048, 4.273, 1.343, -2.104});
  const Matrix B = mat(4, 2, {0, 0, 5.679, 0, 1.136, -3.146, 1.136, 0});
  expect_robust(A, B, poles({-0.2, -0.5, -5.0566, -8.6659}), 4.513);
}

// KNV example 2, with a complex pair. scipy: cond 39.82; adrc 39.85.
TEST(PlaceKnvPaper, Example2DistillationColumn) {
  const Matrix A = mat(5, 5, {-0.1094, 0.0628, 0, 0, 0, 1.306, -2.132, 0.9807, 0, 0, 0, 1.595, -3.149, 1.547, 0,
                              0, 0.0355, 2.632, -4.257, 1.855, 0, 0.00227, 0, 0.1636, -0.1625});
  const Matrix B = mat(5, 2, {0, 0, 0.0638, 0, 0.0838, -0.1396, 0.1004, -0.206, 0.0063, -0.0128});
  expect_robust(A, B, poles({-0.2, -0.5, -1.0, {-1, 1}, {-1, -1}}), 39.82);
}

// Nuclear rocket engine (Davison & Chow 1974). scipy: cond 39.28 (poles to
// 8e-11 only); adrc 39.29, poles to 2e-15.
TEST(PlaceKnvByersNash, NuclearRocketEngine) {
  const Matrix A = mat(4, 4, {-65.0, 65, -19.5, 19.5, 0.1, -0.1, 0, 0, 1, 0, -0.5, -1, 0, 0, 0.4, 0});
  const Matrix B = mat(4, 2, {65, 0, 0, 0, 0, 0, 0, 0.4});
  expect_robust(A, B, poles({-1.0, -2.0, -3.0, -4.0}), 39.28);
}

// Atkinson (1985). scipy: cond 10.77; adrc 10.77.
TEST(PlaceKnvByersNash, Atkinson) {
  const Matrix A = mat(3, 3, {0, 1, 0, 0, 0, 1, -6, -11, -6});
  const Matrix B = mat(3, 2, {1, 1, 0, 1, 1, 1});
  expect_robust(A, B, poles({-1.0, -2.0, -3.0}), 10.77);
}

// Drum boiler (Bengtsson 1973). scipy: cond 69.84; adrc 69.82.
TEST(PlaceKnvByersNash, DrumBoiler) {
  const Matrix A = mat(5, 5, {-0.129, 0, 0.396, 0.25, 0.00191, 0.0329, 0, -0.00779, 0.0122, -0.621, 0.00718, 0,
                              -0.1, 0.000887, -0.0385, 0.00411, 0, 0, -0.0822, 0, 0.00351, 0, 0.0035, 0.00426,
                              -0.0743});
  const Matrix B = mat(5, 2, {0, 0.1390, 0, 0.0359, 0, -0.0989, 0.0249, 0, 0, -0.00534});
  expect_robust(A, B, poles({-0.1, -0.2, -0.3, {-0.1, 0.1}, {-0.1, -0.1}}), 69.84);
}

// Aircraft I (Kautsky & Nichols 1983), three inputs and a complex pair.
// scipy: cond 2.618; adrc 6.162: method 0 keeps a pair's two eigenvectors
// conjugate, which stalls here after one sweep (Tits-Yang's pairwise
// update does better); within the 10x of issue 14.
TEST(PlaceKnvByersNash, AircraftI) {
  const Matrix A = mat(4, 4, {0, 1, 0, 0, 1.40e-4, -2.04, -1.95, -1.33e-2, -2.51e-4, 1, -1.32, -2.38e-2, -5.61e-1, 0,
                              0.358, -2.79e-1});
  const Matrix B = mat(4, 3, {0, 0, 0, -5.33, 6.45e-3, -2.67e-1, -1.60e-1, -1.16e-2, -2.51e-1, 0, 1.06e-1, 8.62e-2});
  expect_robust(A, B, poles({-1.0, -2.0, {-1, 1}, {-1, -1}}), 2.618, 2.5);
}

// Aircraft II (Kautsky & Nichols 1983). scipy: cond 6.795; adrc 6.795.
TEST(PlaceKnvByersNash, AircraftII) {
  const Matrix A = mat(4, 4, {0, 1, 0, 0, 5.32e-7, -4.18e-1, -0.12, -2.32e-2, -4.62e-9, 1, -0.752, -2.39e-2,
                              -5.61e-1, 0, 0.3, -1.74e-2});
  const Matrix B = mat(4, 2, {0, 0, -1.72e-1, 7.45e-6, -2.82e-2, -7.78e-5, 0, 3.69e-3});
  expect_robust(A, B, poles({-1.0, -2.0, {-1, 1}, {-1, -1}}), 6.795);
}

// Byers & Nash's ill-conditioned example. scipy: cond 1.244e4, poles to
// 4.9e-13; adrc 1.244e4, 6.8e-13 (eps * cond * ||A - BK|| / 4 ~ 4e-9 bounds
// it; 1e-11 here).
TEST(PlaceKnvByersNash, IllConditioned) {
  const Matrix A = mat(4, 4, {0, 0, 0, 0, 1, 10, 100, 1000, 0, 1, 10, 100, 0, 0, 1, 10});
  const Matrix B = mat(4, 2, {1, 0, 0, 1, 0, 0, 0, 0});
  const ComplexVector p = poles({-1.0, -2.0, -3.0, -4.0});
  const PlaceResult r = place_result(A, B, p);
  EXPECT_EQ(r.method, "knv0");
  EXPECT_LE(r.pole_error, 1e-11);
  EXPECT_LE(r.cond, 1.01 * 1.244e4);
}

// B of full row rank: every vector is allowed, X = I and A - BK is the
// real block form of the poles (cond 1, as scipy's).
TEST(PlaceKnv, SquareInvertibleB) {
  const Matrix A = mat(3, 3, {1, 2, 0, 0, 1, 3, 1, 0, 2});
  const Matrix B = mat(3, 3, {2, 0, 1, 0, 1, 0, 1, 0, 3});
  const PlaceResult r = place_result(A, B, poles({{-1, 1}, {-1, -1}, -2.0}));
  EXPECT_EQ(r.method, "knv0");
  EXPECT_LE(r.cond, 1 + 1e-12);
  EXPECT_LE(r.pole_error, 1e-15 * 10);
}

// A pole repeated rank(B) = 2 times gets two independent eigenvectors
// (non-defective): it is placed to rounding, not to the square root of it
// as a defective double pole would be.
TEST(PlaceKnv, RepeatedUpToRankB) {
  const Matrix A = mat(4, 4, {0, 1, 0, 0, 2, 0, 1, 0, 0, 0, 0, 1, 0, 1, -3, 0});
  const Matrix B = mat(4, 2, {0, 0, 1, 0, 0, 0, 0, 1});
  const PlaceResult r = place_result(A, B, poles({-2.0, -2.0, -5.0, -5.0}));
  EXPECT_EQ(r.method, "knv0");
  EXPECT_LE(r.pole_error, 1e-13);
  EXPECT_LT(r.cond, 1e3);
}

// Three copies of -2 with rank(B) = 2: KNV cannot (a 3-fold eigenvalue
// needs a Jordan block with two inputs), SB01BD does, defective: the triple
// pole is verified to scale * kPlaceRtol^(1/3) (place.hpp).
TEST(PlaceKnv, RepeatedAboveRankBFallsBackToSb01bd) {
  const Matrix A = mat(4, 4, {0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 1, 2, 3, 4});
  const Matrix B = mat(4, 2, {0, 0, 1, 0, 0, 0, 0, 1});
  const PlaceResult r = place_result(A, B, poles({-2.0, -2.0, -2.0, -1.0}));
  // Without SLICOT the fallback is the single-input method on B v (portable.hpp).
  EXPECT_EQ(r.method, adrc::design::kWithSlicot ? "sb01bd" : "hessenberg_bv");
  EXPECT_EQ(r.iterations, 0);
  EXPECT_LE(r.pole_error, 1e-4);
}

// A single input: the gain is unique and SB01BD computes it, as before.
TEST(PlaceKnv, SingleInputIsSb01bd) {
  const Matrix A = mat(2, 2, {0, 1, 1.0 / 40, 1.0 / 40}), B = mat(2, 1, {0, 10});
  const PlaceResult r = place_result(A, B, poles({{-1, 2}, {-1, -2}}));
  if (adrc::design::kWithSlicot) {
    EXPECT_EQ(r.method, "sb01bd");  // else "hessenberg" or "knv0" (portable.hpp)
  }
  EXPECT_LE(r.pole_error, 1e-14);
}

}  // namespace
