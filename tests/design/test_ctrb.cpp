// ctrb / obsv, numerical rank with a relative tolerance, and the PBH tests.
// Expected values are worked out by hand in the comments.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

#include "matrix_util.hpp"
#include "adrc/design/ctrb.hpp"
#include "adrc/design/error.hpp"

namespace {

using adrc::design::test::mat;

using adrc::design::ctrb;
using adrc::design::DesignError;
using adrc::design::is_controllable;
using adrc::design::is_detectable;
using adrc::design::is_observable;
using adrc::design::is_stabilizable;
using adrc::design::Matrix;
using adrc::design::obsv;
using adrc::design::rank;
using ::testing::HasSubstr;


// A = [[0, 1, 0], [0, 0, 1], [1, 2, 3]], B = [e1, e3]:
//   AB = [A e1, A e3] = [(0, 0, 1), (0, 1, 3)],
//   A^2 B = [A (0, 0, 1), A (0, 1, 3)] = [(0, 1, 3), (1, 3, 11)].
// Integer arithmetic: exact.
const Matrix kA = mat(3, 3, {0, 1, 0, 0, 0, 1, 1, 2, 3});

TEST(CtrbObsv, CtrbShapeAndValues) {
  const Matrix B = mat(3, 2, {1, 0, 0, 0, 0, 1});
  const Matrix C = ctrb(kA, B);
  ASSERT_EQ(C.rows(), 3);
  ASSERT_EQ(C.cols(), 6);
  EXPECT_EQ(C, mat(3, 6, {1, 0, 0, 0, 0, 1,  //
                          0, 0, 0, 1, 1, 3,  //
                          0, 1, 1, 3, 3, 11}));
  EXPECT_EQ(rank(C), 3);
}

// C = [[1, 0, 0], [0, 0, 1]]: CA = [[0, 1, 0], [1, 2, 3]],
// CA^2 = [[0, 0, 1], [1 (0, 1, 0) + 2 (0, 0, 1) + 3 (1, 2, 3)]] = [[0, 0, 1], [3, 7, 11]].
TEST(CtrbObsv, ObsvShapeAndValues) {
  const Matrix C = mat(2, 3, {1, 0, 0, 0, 0, 1});
  const Matrix O = obsv(kA, C);
  ASSERT_EQ(O.rows(), 6);
  ASSERT_EQ(O.cols(), 3);
  EXPECT_EQ(O, mat(6, 3, {1, 0, 0, 0, 0, 1, 0, 1, 0, 1, 2, 3, 0, 0, 1, 3, 7, 11}));
  // Duality, exactly (the same products, transposed).
  EXPECT_EQ(O, ctrb(kA.transpose(), C.transpose()).transpose());
  // A single output x1 sees everything: obsv = I.
  EXPECT_EQ(obsv(kA, mat(1, 3, {1, 0, 0})), Matrix::Identity(3, 3));
}

TEST(CtrbObsv, Validation) {
  const auto error_of = [](const std::function<void()>& f) {
    try {
      f();
    } catch (const DesignError& e) {
      return std::string(e.what());
    }
    return std::string("<no DesignError thrown>");
  };
  EXPECT_THAT(error_of([] { ctrb(kA, Matrix::Zero(2, 2)); }), HasSubstr("ctrb: B must be 3x2, got 2x2"));
  EXPECT_THAT(error_of([] { obsv(kA, Matrix::Zero(1, 2)); }), HasSubstr("obsv: C must be 1x3, got 1x2"));
  EXPECT_THAT(error_of([] { ctrb(Matrix::Zero(2, 3), Matrix::Zero(2, 1)); }), HasSubstr("ctrb: A must be square"));
  EXPECT_THAT(error_of([] { is_controllable(kA, Matrix::Zero(4, 1)); }),
              HasSubstr("is_controllable: B must be 3x1, got 4x1"));
  EXPECT_THAT(error_of([] { is_detectable(kA, Matrix::Zero(1, 4)); }),
              HasSubstr("is_detectable: C must be 1x3, got 1x4"));
  Matrix M = Matrix::Identity(2, 2);
  M(1, 1) = std::nan("");
  EXPECT_THAT(error_of([&] { rank(M); }), HasSubstr("rank: M must be finite, got M(1,1) = nan"));
  EXPECT_THAT(error_of([] { rank(Matrix::Identity(2, 2), -1); }), HasSubstr("rank: rtol must be finite and >= 0"));
}

// ---------------------------------------------------------------------------
// rank: singular values below rtol * sigma_max count as zero (kRankRtol =
// 1e-10), so the rank is invariant under scaling of the whole matrix but not
// under scaling of one row.
// ---------------------------------------------------------------------------

const Matrix kFull = mat(3, 3, {2, -1, 0, -1, 2, -1, 0, -1, 2});  // eigenvalues 2 - sqrt2, 2, 2 + sqrt2

TEST(RankTolerance, ScaledRowIsRankDeficient) {
  EXPECT_EQ(rank(kFull), 3);
  Matrix M = kFull;
  M.row(2) *= 1e-14;  // sigma_min / sigma_max ~ 1e-14 < 1e-10
  EXPECT_EQ(rank(M), 2);
  EXPECT_EQ(rank(M, 1e-16), 3);  // a tighter tolerance sees it
  M = kFull;
  M.row(2) *= 1e-6;  // ~ 1e-6: well above the tolerance
  EXPECT_EQ(rank(M), 3);
}

TEST(RankTolerance, WholeMatrixScalingKeepsRank) {
  EXPECT_EQ(rank(1e-20 * kFull), 3);
  EXPECT_EQ(rank(1e20 * kFull), 3);
  Matrix M = kFull;
  M.row(2) *= 1e-14;
  EXPECT_EQ(rank(1e-20 * M), 2);
  EXPECT_EQ(rank(mat(2, 2, {1, 2, 2, 4})), 1);
  EXPECT_EQ(rank(1e-300 * mat(2, 3, {1, 0, 0, 0, 1, 0})), 2);
}

TEST(RankTolerance, ZeroAndEmpty) {
  EXPECT_EQ(rank(Matrix::Zero(3, 2)), 0);
  EXPECT_EQ(rank(Matrix::Zero(0, 0)), 0);
  EXPECT_EQ(rank(Matrix::Zero(3, 0)), 0);
}

// ---------------------------------------------------------------------------
// PBH tests
// ---------------------------------------------------------------------------

TEST(CtrbPbh, ControllableAndObservable) {
  const Matrix A = mat(2, 2, {0, 1, 1.0 / 40, 1.0 / 40});
  EXPECT_TRUE(is_controllable(A, mat(2, 1, {0, 10})));
  EXPECT_TRUE(is_observable(A, mat(1, 2, {1, 0})));
  EXPECT_FALSE(is_observable(A, mat(1, 2, {0, 0})));
  EXPECT_TRUE(is_stabilizable(A, mat(2, 1, {0, 10})));
  EXPECT_TRUE(is_detectable(A, mat(1, 2, {1, 0})));
}

// A = diag(-1, 1): with B = e2 only the stable mode -1 is unreachable
// (stabilizable, not controllable); with B = e1 the unstable mode 1 is.
TEST(CtrbPbh, StabilizableButNotControllable) {
  const Matrix A = mat(2, 2, {-1, 0, 0, 1});
  EXPECT_FALSE(is_controllable(A, mat(2, 1, {0, 1})));
  EXPECT_TRUE(is_stabilizable(A, mat(2, 1, {0, 1})));
  EXPECT_FALSE(is_stabilizable(A, mat(2, 1, {1, 0})));
  // Kalman's test agrees: rank ctrb = 1.
  EXPECT_EQ(rank(ctrb(A, mat(2, 1, {0, 1}))), 1);
}

// Duality: C = [0, 1] sees only the unstable mode (detectable, not
// observable); C = [1, 0] misses it (not detectable).
TEST(CtrbPbh, DetectableButNotObservable) {
  const Matrix A = mat(2, 2, {-1, 0, 0, 1});
  EXPECT_FALSE(is_observable(A, mat(1, 2, {0, 1})));
  EXPECT_TRUE(is_detectable(A, mat(1, 2, {0, 1})));
  EXPECT_FALSE(is_detectable(A, mat(1, 2, {1, 0})));
}

// Discrete time: A = diag(0.5, 2). The unreachable mode 0.5 is inside the
// unit circle (discrete-stabilizable) but has Re > 0 (not continuous-).
TEST(CtrbPbh, DiscreteRegion) {
  const Matrix A = mat(2, 2, {0.5, 0, 0, 2}), B = mat(2, 1, {0, 1});
  EXPECT_TRUE(is_stabilizable(A, B, true));
  EXPECT_FALSE(is_stabilizable(A, B, false));
  EXPECT_TRUE(is_detectable(A, B.transpose(), true));
  EXPECT_FALSE(is_detectable(A, mat(1, 2, {1, 0}), true));
  // |lambda| = 1 counts as unstable in discrete time, Re = 0 in continuous.
  EXPECT_FALSE(is_stabilizable(mat(1, 1, {1}), mat(1, 1, {0}), true));
  EXPECT_FALSE(is_stabilizable(mat(1, 1, {0}), mat(1, 1, {0}), false));
  EXPECT_TRUE(is_stabilizable(mat(1, 1, {0}), mat(1, 1, {0}), true));
}

// An uncontrollable Jordan block behind a similarity: J = [[l, 1], [0, l]],
// B = T e1 (e1 is J's only eigenvector, so ctrb(J, e1) = [e1, l e1] has rank
// 1), A = T J T^{-1} with T = rotation(0.3) times diag(1, 3). The computed
// eigenvalues of A split by ~ sqrt(eps) (here ~3e-9) around l, where
// rank [A - lambda I, B] looks full (sigma_min / sigma_max ~ 2e-9 > 1e-10);
// the PBH test must still find the defect (it also tries the cluster mean,
// which is accurate to O(eps)).
TEST(CtrbPbh, DefectiveEigenvalueBehindSimilarity) {
  const double c = std::cos(0.3), s = std::sin(0.3);
  const Matrix T = mat(2, 2, {c, -3 * s, s, 3 * c});
  for (const double lambda : {1.0, -1.0, 0.7}) {
    const Matrix A = T * mat(2, 2, {lambda, 1, 0, lambda}) * T.inverse();
    const Matrix B = T.col(0);
    EXPECT_EQ(rank(ctrb(A, B)), 1);
    EXPECT_FALSE(is_controllable(A, B)) << lambda;
    EXPECT_EQ(is_stabilizable(A, B), lambda < 0) << lambda;
    EXPECT_FALSE(is_observable(A.transpose(), B.transpose())) << lambda;
    // The same block reached through T e2 is controllable.
    EXPECT_TRUE(is_controllable(A, T.col(1))) << lambda;
  }
}

}  // namespace
