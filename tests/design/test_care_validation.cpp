// care / dare input validation: failures are thrown, never returned, and
// name the function, the argument and the offending value.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "care_test_util.hpp"
#include "matrix_util.hpp"
#include "adrc/design/care.hpp"
#include "adrc/design/portable.hpp"

namespace adrc::design {
namespace {

using namespace test;
using ::testing::HasSubstr;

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
}  // namespace adrc::design
