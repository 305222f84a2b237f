#include <gtest/gtest.h>
#include <gmock/gmock.h>

#include "adrc/design/design.hpp"
#include "adrc/design/error.hpp"
#include "adrc/design/observer.hpp"
#include "adrc/design/paper_plants.hpp"

namespace {

using namespace adrc::design;
using ::testing::HasSubstr;

DesignSpec iwp(double g1, double g2) {
  DesignSpec s;
  s.plant = iwp_model();
  s.Q = Matrix::Identity(2, 2);
  s.R = Matrix::Constant(1, 1, 30);
  s.observer.gain = (Matrix(3, 1) << 60, 1100, 6000).finished();
  s.Gamma = (Matrix(2, 2) << 1, 0, g1, g2).finished();
  s.gamma_acts_on = ActsOn::measured;
  s.Ts = 1e-3;
  return s;
}

TEST(DesignPipeline, IwpGainsAndEq23) {
  // K_LQ from scipy.linalg.solve_continuous_are (Q = I, R = 30):
  // [-1622.38925818, -181.39637141]. The paper's "[-1 620, 181]" is garbled.
  const Design d = design(iwp(1, 20));
  EXPECT_NEAR(d.lq.K(0, 0), -1622.38925818, 1e-5);
  EXPECT_NEAR(d.lq.K(0, 1), -181.39637141, 1e-6);
  // Eq. (23): u_D = -(1/b)[Gamma x + x3^], b = -I_w/J = -0.09387734.
  const double b = -0.0938773364, tol = 1e-6;
  ASSERT_EQ(d.G.rows(), 1);
  EXPECT_NEAR(d.G(0, 0), 1 / b, tol * 11);
  EXPECT_NEAR(d.G(0, 1), 20 / b, tol * 213);
  EXPECT_NEAR(d.F(0, 2), 1 / b, tol * 11);
  EXPECT_NEAR(d.F(0, 0), d.lq.K(0, 0), 1e-9);  // K_LQ on the estimate, no Gamma there
  ASSERT_TRUE(d.sampled);
  EXPECT_LT(d.sampled->spectral_radius, 1.0);
}

TEST(DesignPipeline, ChecksAreReported) {
  const Design d = design(iwp(1, 50));
  const std::string all = [&] {
    std::string s;
    for (const auto& c : d.checks) s += c + "\n";
    return s;
  }();
  EXPECT_THAT(all, HasSubstr("controllable"));
  EXPECT_THAT(all, HasSubstr("observable"));
  EXPECT_THAT(all, HasSubstr("CARE solved"));
  EXPECT_THAT(all, HasSubstr("Hurwitz"));
  EXPECT_THAT(all, HasSubstr("spectral radius"));
}

TEST(DesignPipeline, PaperMisprintedObserverGainIsRejected) {
  DesignSpec s = iwp(1, 20);
  s.observer.gain = (Matrix(3, 1) << 60, 1100, 6e6).finished();
  try {
    design(s);
    FAIL() << "no throw";
  } catch (const DesignError& e) {
    EXPECT_THAT(e.what(), HasSubstr("Hurwitz"));
    EXPECT_THAT(e.what(), HasSubstr("6e+06"));
  }
}

TEST(DesignPipeline, BadInputNamesTheField) {
  DesignSpec s = iwp(1, 20);
  s.plant.A = (Matrix(2, 2) << 1, 0, 0, 2).finished();
  s.plant.Bu = (Matrix(2, 1) << 1, 0).finished();
  try {
    design(s);
    FAIL();
  } catch (const DesignError& e) {
    EXPECT_THAT(e.what(), HasSubstr("controllable"));
  }

  s = iwp(1, 20);
  s.Gamma = (Matrix(2, 2) << 0, 0, 1, 20).finished();  // the paper's row alone is not >= 0
  try {
    design(s);
    FAIL();
  } catch (const DesignError& e) {
    EXPECT_THAT(e.what(), HasSubstr("Gamma"));
  }

  s = iwp(1, 20);
  s.observer.bandwidth = 10.0;  // two observer specs
  EXPECT_THROW(design(s), DesignError);

  s = iwp(1, 20);
  s.u_min = Vector::Constant(1, 1.0);
  s.u_max = Vector::Constant(1, -1.0);
  try {
    design(s);
    FAIL();
  } catch (const DesignError& e) {
    EXPECT_THAT(e.what(), HasSubstr("u_min(0) < u_max(0)"));
  }

  s = iwp(1, 20);
  s.plant.Bu = (Matrix(2, 2) << 0, 0, 1, 1).finished();  // B_u'B_u singular
  s.R = Matrix::Identity(2, 2);
  EXPECT_THROW(design(s), DesignError);
}

}  // namespace
