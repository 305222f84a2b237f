// Parsing: the two shipped scenarios give the paper's matrices, and the
// optional parts of the schema (defaults, alternative forms) work.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "adrc/design/paper_plants.hpp"
#include "adrc/scenario/scenario.hpp"
#include "scenario_test_util.hpp"

namespace adrc::scenario {
namespace {

using design::Matrix;
using test::shipped;
using test::Toml;
using ::testing::ElementsAre;

Matrix M(std::initializer_list<std::initializer_list<double>> rows) {
  Matrix m(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(rows.begin()->size()));
  Eigen::Index i = 0;
  for (const auto& r : rows) {
    Eigen::Index j = 0;
    for (double v : r) m(i, j++) = v;
    ++i;
  }
  return m;
}

std::vector<std::string> names(const Scenario& s) {
  std::vector<std::string> out;
  for (const auto& c : s.cases) out.push_back(c.name);
  return out;
}

TEST(ScenarioParse, CaseStudyHasThePapersMatrices) {
  const Scenario s = load_scenario(shipped("paper_case_study.toml"));
  EXPECT_EQ(s.name, "paper_case_study");
  EXPECT_FALSE(s.description.empty());
  EXPECT_EQ(s.builtin, "case_study");
  EXPECT_EQ(s.source, shipped("paper_case_study.toml"));
  // Eq. (17): A~ = [[0, 1, 0], [1/40, 1/40, 1], [0, 0, 0]], B~u = [0; 10; 0], C~ = [1, 0, 0].
  const auto& p = s.spec.plant;
  EXPECT_EQ(p.A, M({{0, 1}, {1.0 / 40, 1.0 / 40}}));
  EXPECT_EQ(p.Bu, M({{0}, {10}}));
  EXPECT_EQ(p.Bf, M({{0}, {1}}));
  EXPECT_EQ(p.C, M({{1, 0}}));
  EXPECT_EQ(s.spec.Q, M({{20, 0}, {0, 1}}));
  EXPECT_EQ(s.spec.R, M({{100}}));
  ASSERT_TRUE(s.spec.observer.poles.has_value());
  EXPECT_FALSE(s.spec.observer.bandwidth.has_value());
  EXPECT_FALSE(s.spec.observer.gain.has_value());
  ASSERT_EQ(s.spec.observer.poles->size(), 3);
  for (Eigen::Index i = 0; i < 3; ++i) EXPECT_EQ((*s.spec.observer.poles)(i), std::complex<double>(-400, 0));
  EXPECT_EQ(s.spec.gamma_acts_on, design::ActsOn::estimate);
  EXPECT_EQ(s.spec.Gamma.size(), 0);  // the cases carry Gamma
  EXPECT_THAT(names(s), ElementsAre("conventional", "diag(1,1)", "diag(1,10)", "diag(1,100)"));
  EXPECT_EQ(s.cases[0].Gamma, M({{0, 0}, {0, 0}}));
  EXPECT_EQ(s.cases[1].Gamma, M({{1, 0}, {0, 1}}));
  EXPECT_EQ(s.cases[2].Gamma, M({{1, 0}, {0, 10}}));
  EXPECT_EQ(s.cases[3].Gamma, M({{1, 0}, {0, 100}}));
  EXPECT_EQ(s.spec.u_min, design::Vector::Constant(1, -10));
  EXPECT_EQ(s.spec.u_max, design::Vector::Constant(1, 10));
  EXPECT_FALSE(s.spec.Ts.has_value());  // continuous controller
}

TEST(ScenarioParse, IwpHasThePapersMatrices) {
  const Scenario s = load_scenario(shipped("paper_iwp.toml"));
  EXPECT_EQ(s.name, "paper_iwp");
  EXPECT_EQ(s.builtin, "iwp");
  // Table 2 by hand: J = I_b + I_w + m_w l^2.
  const double J = 1.89e-3 + 2.23e-4 + 0.04 * 0.081 * 0.081;
  const auto& p = s.spec.plant;
  ASSERT_EQ(p.A.rows(), 2);
  EXPECT_DOUBLE_EQ(p.A(1, 0), (0.19 * 0.080 + 0.04 * 0.081) * 9.81 / J);
  EXPECT_DOUBLE_EQ(p.A(1, 1), -1.02e-3 / J);
  EXPECT_DOUBLE_EQ(p.Bu(1, 0), -2.23e-4 / J);
  EXPECT_EQ(p.Bf, M({{0}, {1}}));
  EXPECT_EQ(p.C, M({{1, 0}}));
  const design::PlantModel ref = design::iwp_model();
  EXPECT_EQ(p.A, ref.A);
  EXPECT_EQ(p.Bu, ref.Bu);
  EXPECT_EQ(s.spec.Q, M({{1, 0}, {0, 1}}));
  EXPECT_EQ(s.spec.R, M({{30}}));
  ASSERT_TRUE(s.spec.observer.gain.has_value());
  EXPECT_EQ(*s.spec.observer.gain, M({{60}, {1100}, {6000}}));
  EXPECT_EQ(s.spec.gamma_acts_on, design::ActsOn::measured);
  EXPECT_THAT(names(s), ElementsAre("conventional", "[1,20]", "[1,50]"));
  EXPECT_EQ(s.cases[1].Gamma, M({{1, 0}, {1, 20}}));
  EXPECT_EQ(s.cases[2].Gamma, M({{1, 0}, {1, 50}}));
  ASSERT_TRUE(s.spec.Ts.has_value());
  EXPECT_EQ(*s.spec.Ts, 0.001);
  EXPECT_EQ(s.spec.discretization, design::EsoDiscretization::euler);
  EXPECT_EQ(s.spec.form, core::EsoForm::predictor);
  EXPECT_EQ(s.spec.u_min.size(), 0);
}

TEST(ScenarioParse, IwpParametersOverrideTheDefaults) {
  Toml t;
  t.plant = "[plant]\nbuiltin = \"iwp\"\n[plant.parameters]\nm_b = 0.25\ng = 9.8\n";
  t.observer = "[observer]\nL = [60, 1100, 6000]\n";
  const Scenario s = parse_scenario(t.str());
  design::IwpParameters q;
  q.m_b = 0.25;
  q.g = 9.8;
  EXPECT_EQ(s.spec.plant.A, design::iwp_model(q).A);
  EXPECT_NE(s.spec.plant.A, design::iwp_model().A);
}

TEST(ScenarioParse, IwpWithoutParametersUsesTheDefaults) {
  Toml t;
  t.plant = "[plant]\nbuiltin = \"iwp\"\n";
  const Scenario s = parse_scenario(t.str());
  EXPECT_EQ(s.spec.plant.A, design::iwp_model().A);
}

TEST(ScenarioParse, MatrixPlantWithIntegersAndDefaults) {
  Toml t;
  t.head = "name = \"ints\"\n";  // no description
  t.plant = "[plant]\nA = [[0, 1], [0, 0]]\nB_u = [[0], [1]]\nC = [[1, 0]]\n";  // no B_f
  t.observer = "[observer]\nbandwidth = 50\n";
  const Scenario s = parse_scenario(t.str(), "ints.toml");
  EXPECT_EQ(s.source, "ints.toml");
  EXPECT_EQ(s.description, "");
  EXPECT_EQ(s.builtin, "");
  EXPECT_EQ(s.spec.plant.A, M({{0, 1}, {0, 0}}));
  EXPECT_EQ(s.spec.plant.Bf, Matrix::Identity(2, 2));  // eq. (3) full form: q = n
  ASSERT_TRUE(s.spec.observer.bandwidth.has_value());
  EXPECT_EQ(*s.spec.observer.bandwidth, 50.0);
  EXPECT_EQ(s.spec.gamma_acts_on, design::ActsOn::estimate);
}

TEST(ScenarioParse, ComplexPolesAsPairs) {
  Toml t;
  t.observer = "[observer]\npoles = [[-10, 5], [-10, -5], -20]\n";
  const Scenario s = parse_scenario(t.str());
  ASSERT_TRUE(s.spec.observer.poles.has_value());
  const auto& p = *s.spec.observer.poles;
  ASSERT_EQ(p.size(), 3);
  EXPECT_EQ(p(0), std::complex<double>(-10, 5));
  EXPECT_EQ(p(1), std::complex<double>(-10, -5));
  EXPECT_EQ(p(2), std::complex<double>(-20, 0));
}

TEST(ScenarioParse, ObserverGainAsColumnOrRows) {
  Toml t;
  t.observer = "[observer]\nL = [1, 2, 3]\n";
  EXPECT_EQ(*parse_scenario(t.str()).spec.observer.gain, M({{1}, {2}, {3}}));
  t.observer = "[observer]\nL = [[1], [2], [3]]\n";
  EXPECT_EQ(*parse_scenario(t.str()).spec.observer.gain, M({{1}, {2}, {3}}));
}

TEST(ScenarioParse, InfiniteLimitsMeanNoBound) {
  Toml t;
  t.extra = "[limits]\nu_min = [-inf]\nu_max = [5]\n";
  const Scenario s = parse_scenario(t.str());
  ASSERT_EQ(s.spec.u_min.size(), 1);
  EXPECT_EQ(s.spec.u_min(0), -std::numeric_limits<double>::infinity());
  EXPECT_EQ(s.spec.u_max(0), 5.0);
}

TEST(ScenarioParse, EmptyLimitsTableMeansUnbounded) {
  Toml t;
  t.extra = "[limits]\n";
  EXPECT_EQ(parse_scenario(t.str()).spec.u_min.size(), 0);
}

TEST(ScenarioParse, SamplingDefaultsAndChoices) {
  Toml t;
  t.extra = "[sampling]\nTs = 0.002\n";
  Scenario s = parse_scenario(t.str());
  EXPECT_EQ(*s.spec.Ts, 0.002);
  EXPECT_EQ(s.spec.discretization, design::EsoDiscretization::euler);
  EXPECT_EQ(s.spec.form, core::EsoForm::predictor);
  t.extra = "[sampling]\nTs = 1e-3\ndiscretization = \"matched\"\nform = \"current\"\n";
  s = parse_scenario(t.str());
  EXPECT_EQ(s.spec.discretization, design::EsoDiscretization::matched);
  EXPECT_EQ(s.spec.form, core::EsoForm::current);
  t.extra = "[sampling]\nTs = 1e-3\ndiscretization = \"zoh\"\n";
  EXPECT_EQ(parse_scenario(t.str()).spec.discretization, design::EsoDiscretization::zoh);
}

TEST(ScenarioParse, ActsOnMeasured) {
  Toml t;
  t.compensator = "[compensator]\nacts_on = \"measured\"\n[[compensator.Gamma]]\nname = \"a\"\nvalue = [[0, 0], [0, 0]]\n";
  EXPECT_EQ(parse_scenario(t.str()).spec.gamma_acts_on, design::ActsOn::measured);
}

TEST(ScenarioParse, GammaNeedNotBeSymmetric) {
  Toml t;  // symmetric part [[1, 0.5], [0.5, 20]] >= 0
  t.compensator = "[compensator]\n[[compensator.Gamma]]\nname = \"a\"\nvalue = [[1, 0], [1, 20]]\n";
  EXPECT_EQ(parse_scenario(t.str()).cases[0].Gamma, M({{1, 0}, {1, 20}}));
}

}  // namespace
}  // namespace adrc::scenario
