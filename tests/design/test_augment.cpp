#include <gtest/gtest.h>
#include <gmock/gmock.h>

#include "adrc/design/augment.hpp"
#include "adrc/design/error.hpp"
#include "adrc/design/paper_plants.hpp"

namespace {

using namespace adrc::design;
using ::testing::HasSubstr;

TEST(Augment, ReducedFormOfTheCaseStudyIsEq17) {
  // Eq. (17): A~ = [[0,1,0],[1/40,1/40,1],[0,0,0]], B~u = [0;10;0], C~ = [1,0,0].
  const AugmentedModel a = augment(case_study_model());
  Matrix A(3, 3);
  A << 0, 1, 0, 1.0 / 40, 1.0 / 40, 1, 0, 0, 0;
  EXPECT_EQ(a.A, A);
  EXPECT_EQ(a.Bu, (Matrix(3, 1) << 0, 10, 0).finished());
  EXPECT_EQ(a.C, (Matrix(1, 3) << 1, 0, 0).finished());
  EXPECT_EQ(a.Bh, (Matrix(3, 1) << 0, 0, 1).finished());
}

TEST(Augment, FullFormIsEq3) {
  // B_f = I_n: A~ = [A I; 0 0], 2n states.
  PlantModel p;
  p.A = (Matrix(2, 2) << 1, 2, 3, 4).finished();
  p.Bu = (Matrix(2, 2) << 1, 0, 0, 1).finished();
  p.Bf = Matrix::Identity(2, 2);
  p.C = (Matrix(1, 2) << 1, 1).finished();
  const AugmentedModel a = augment(p);
  Matrix A = Matrix::Zero(4, 4);
  A.topLeftCorner(2, 2) = p.A;
  A.topRightCorner(2, 2) = Matrix::Identity(2, 2);
  EXPECT_EQ(a.A, A);
  EXPECT_EQ(a.Bu.topRows(2), p.Bu);
  EXPECT_TRUE(a.Bu.bottomRows(2).isZero());
  EXPECT_EQ(a.C, (Matrix(1, 4) << 1, 1, 0, 0).finished());
  EXPECT_EQ(a.Bh.bottomRows(2), Matrix::Identity(2, 2));
}

TEST(Augment, IwpModelHasTheCorrectedFrictionSign) {
  // Independent arithmetic from Table 2: J = 1.89e-3 + 2.23e-4 + 0.04 * 0.081^2 = 2.37544e-3.
  const PlantModel p = iwp_model();
  const double J = 1.89e-3 + 2.23e-4 + 0.04 * 0.081 * 0.081;
  EXPECT_NEAR(J, 2.37544e-3, 1e-12);
  EXPECT_NEAR(p.A(1, 0), (0.19 * 0.080 + 0.04 * 0.081) * 9.81 / J, 1e-12);
  EXPECT_NEAR(p.A(1, 0), 76.15279696, 1e-7);
  EXPECT_NEAR(p.A(1, 1), -0.42939413, 1e-8);  // -C_b/J: the paper prints +C_b/J
  EXPECT_NEAR(p.Bu(1, 0), -0.09387734, 1e-8);
}

TEST(Augment, RejectsWrongDimensions) {
  PlantModel p = case_study_model();
  p.Bf = Matrix::Zero(3, 1);
  try {
    augment(p);
    FAIL() << "no throw";
  } catch (const DesignError& e) {
    EXPECT_THAT(e.what(), HasSubstr("B_f"));
    EXPECT_THAT(e.what(), HasSubstr("3x1"));
  }
  p = case_study_model();
  p.C = Matrix::Zero(1, 3);
  EXPECT_THROW(augment(p), DesignError);
  p = case_study_model();
  p.A = Matrix::Zero(2, 3);
  EXPECT_THROW(augment(p), DesignError);
}

TEST(Augment, RejectsNonFinite) {
  PlantModel p = case_study_model();
  p.A(1, 0) = std::numeric_limits<double>::quiet_NaN();
  try {
    augment(p);
    FAIL() << "no throw";
  } catch (const DesignError& e) {
    EXPECT_THAT(e.what(), HasSubstr("A(1,0)"));
    EXPECT_THAT(e.what(), HasSubstr("nan"));
  }
}

}  // namespace
