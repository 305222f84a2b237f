#include <gtest/gtest.h>
#include <gmock/gmock.h>

#include "adrc/design/compensator.hpp"
#include "adrc/design/error.hpp"

namespace {

using namespace adrc::design;
using ::testing::HasSubstr;

TEST(Compensator, PiAndFForTheCaseStudyEq18) {
  // B_u = [0; 10]: Pi = [0, 0.1]. Gamma = diag(1, 10): Pi Gamma = [0, 1], so
  // F = [K1, K2 + 1, 0.1]: only Gamma's second row acts.
  const Matrix Bu = (Matrix(2, 1) << 0, 10).finished();
  const Matrix Pi = compensator_pi(Bu);
  EXPECT_NEAR(Pi(0, 0), 0.0, 1e-17);
  EXPECT_NEAR(Pi(0, 1), 0.1, 1e-16);
  const Matrix K = (Matrix(1, 2) << 0.449721, 0.318649).finished();
  const Matrix Bf = (Matrix(2, 1) << 0, 1).finished();
  const Matrix F = total_feedback(K, Pi, (Matrix(2, 2) << 1, 0, 0, 10).finished(), Bf);
  EXPECT_NEAR(F(0, 0), 0.449721, 1e-15);
  EXPECT_NEAR(F(0, 1), 1.318649, 1e-15);
  EXPECT_NEAR(F(0, 2), 0.1, 1e-16);
  // Changing Gamma's first row changes nothing.
  const Matrix F2 = total_feedback(K, Pi, (Matrix(2, 2) << 7, 3, 0, 10).finished(), Bf);
  EXPECT_NEAR((F - F2).cwiseAbs().maxCoeff(), 0.0, 1e-15);
}

TEST(Compensator, OnlyTheRangeOfBuActs) {
  // Non-square B_u (3x2): B_u Pi is the orthogonal projector onto range(B_u)
  // (idempotent, symmetric), and Gamma + N with B_u' N = 0 gives the same Pi Gamma.
  const Matrix Bu = (Matrix(3, 2) << 1, 0, 2, 1, 0, 3).finished();
  const Matrix Pi = compensator_pi(Bu);
  const Matrix P = Bu * Pi;
  EXPECT_LT((P * P - P).norm(), 1e-14);
  EXPECT_LT((P - P.transpose()).norm(), 1e-14);
  Eigen::JacobiSVD<Matrix> svd(Bu, Eigen::ComputeFullU);
  const Matrix nullLeft = svd.matrixU().col(2);  // B_u' n = 0
  const Matrix Gamma = Matrix::Identity(3, 3) * 2;
  const Matrix N = nullLeft * (Matrix(1, 3) << 1, -4, 5).finished();
  EXPECT_LT((Pi * Gamma - Pi * (Gamma + N)).norm(), 1e-13);
  // So eq. (13) B_u u_D + e = -Gamma e fails for a generic e: the residual is
  // the part of Gamma e outside range(B_u).
  const Eigen::Vector3d e(1, 1, 1);
  const Eigen::Vector3d lhs = Bu * (Pi * (-Gamma * e));
  EXPECT_GT((lhs + Gamma * e).norm(), 0.1);
}

TEST(Compensator, Eq13IsExactForSquareBu) {
  const Matrix Bu = (Matrix(2, 2) << 2, 1, 0, 3).finished();
  const Matrix Pi = compensator_pi(Bu);
  const Matrix Gamma = (Matrix(2, 2) << 4, 1, 1, 2).finished();
  const Eigen::Vector2d e(0.3, -0.7), ehat_ext(0.1, 0.2);
  const Eigen::Vector2d uD = Pi * (-Gamma * e - ehat_ext);
  EXPECT_LT((Bu * uD + ehat_ext + Gamma * e).norm(), 1e-14);  // eq. (13)
}

TEST(Compensator, RejectsSingularBtB) {
  const Matrix Bu = (Matrix(2, 2) << 1, 1, 2, 2).finished();
  try {
    compensator_pi(Bu);
    FAIL() << "no throw";
  } catch (const DesignError& e) {
    EXPECT_THAT(e.what(), HasSubstr("Assumption 2"));
    EXPECT_THAT(e.what(), HasSubstr("B_u = [[1, 1], [2, 2]]"));
  }
}

TEST(Compensator, GammaMustBePositiveSemidefinite) {
  validate_gamma(Matrix::Zero(2, 2), 2);
  validate_gamma((Matrix(2, 2) << 1, 0, 1, 20).finished(), 2);  // non-symmetric, x'Gx >= 0
  try {
    validate_gamma((Matrix(2, 2) << 0, 0, 1, 20).finished(), 2);  // sym part [[0,.5],[.5,20]]
    FAIL() << "no throw";
  } catch (const DesignError& e) {
    EXPECT_THAT(e.what(), HasSubstr("Gamma"));
    EXPECT_THAT(e.what(), HasSubstr("positive semidefinite"));
  }
  EXPECT_THROW(validate_gamma(-Matrix::Identity(2, 2), 2), DesignError);
  EXPECT_THROW(validate_gamma(Matrix::Identity(3, 3), 2), DesignError);
  Matrix bad = Matrix::Identity(2, 2);
  bad(0, 0) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(validate_gamma(bad, 2), DesignError);
}

}  // namespace
