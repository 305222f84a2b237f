// The text and JSON reports of `adrc design`.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>

#include "adrc/report/design_report.hpp"
#include "adrc/scenario/scenario.hpp"
#include "../scenario/scenario_test_util.hpp"

namespace adrc::report {
namespace {

using scenario::test::shipped;
using scenario::test::Toml;
using ::testing::AllOf;
using ::testing::ContainsRegex;
using ::testing::HasSubstr;
using ::testing::Not;

TEST(IoReport, NumberFormatting) {
  EXPECT_EQ(text::format_number(0.44972058315779706), "0.449721");
  EXPECT_EQ(text::format_number(480030.025625), "480030");
  EXPECT_EQ(text::format_number(6.4e7), "6.4e+07");
  EXPECT_EQ(text::format_number(-0.0), "0");
  EXPECT_EQ(text::format_number(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(text::format_matrix((design::Matrix(1, 2) << 1, 2).finished()), "[1, 2]");
  EXPECT_EQ(text::format_matrix((design::Matrix(3, 1) << 1, 2, 3).finished()), "[1; 2; 3]");
  EXPECT_EQ(text::format_matrix((design::Matrix(2, 2) << 1, 0, 0, 10).finished()), "[1, 0; 0, 10]");
  EXPECT_EQ(text::format_matrix(design::Matrix()), "[]");
  design::ComplexVector p(3);
  p << std::complex<double>(-1, -2), std::complex<double>(-0.5, 0), std::complex<double>(-1, 2);
  EXPECT_EQ(text::format_poles(p), "[-1-2j, -0.5, -1+2j]");
  EXPECT_EQ(text::format_poles(text::sorted_continuous_poles(p)), "[-0.5, -1+2j, -1-2j]");
  design::ComplexVector z(3);
  z << std::complex<double>(0.5, 0), std::complex<double>(0.9, 0.1), std::complex<double>(-0.99, 0);
  EXPECT_EQ(text::format_poles(text::sorted_sampled_poles(z)), "[-0.99, 0.9+0.1j, 0.5]");
}

TEST(IoReport, CaseStudyText) {
  const scenario::Scenario s = scenario::load_scenario(shipped("paper_case_study.toml"));
  const std::string text = render_text(s, scenario::design_all(s));
  EXPECT_THAT(text, AllOf(HasSubstr("paper_case_study"), ContainsRegex("K_LQ +=  ?\\[0\\.449721, 0\\.318649\\]"),
                          HasSubstr("[1200.03; 480030; 6.4e+07]"), HasSubstr("continuous"),
                          HasSubstr("Gamma case 1/4 \"conventional\""), HasSubstr("Gamma case 4/4 \"diag(1,100)\""),
                          HasSubstr("[0.449721, 1.31865, 0.1]"),  // F for diag(1,10)
                          HasSubstr("ok: (A, B_u) controllable"), HasSubstr("no warnings")));
  EXPECT_THAT(text, AllOf(Not(HasSubstr("WARNING")), Not(HasSubstr("spectral radius")), Not(ContainsRegex("  G += "))));
}

TEST(IoReport, IwpText) {
  const scenario::Scenario s = scenario::load_scenario(shipped("paper_iwp.toml"));
  const std::string text = render_text(s, scenario::design_all(s));
  EXPECT_THAT(text, AllOf(HasSubstr("[-1622.39, -181.396]"), HasSubstr("[60; 1100; 6000]"),
                          HasSubstr("sampled, Ts = 0.001 s, ESO euler discretization, predictor form"),
                          HasSubstr("G = Pi Gamma on the measured x (eq. 23)"), ContainsRegex("spectral radius += 0\\.99"),
                          ContainsRegex("G += \\[-10\\.6522, -213\\.044\\]")));
}

TEST(IoReport, WarningsArePrinted) {
  // The case study sampled at 1 ms with the zoh predictor ESO is unstable
  // for Gamma = 0 (eso_c2d.hpp: spectral radius 1.0011).
  Toml t;
  t.compensator = "[compensator]\n[[compensator.Gamma]]\nname = \"conventional\"\nvalue = [[0, 0], [0, 0]]\n";
  t.extra = "[sampling]\nTs = 0.001\ndiscretization = \"zoh\"\n";
  const scenario::Scenario s = scenario::parse_scenario(t.str(), "zoh.toml");
  const auto designs = scenario::design_all(s);
  ASSERT_FALSE(designs[0].warnings.empty());
  const std::string text = render_text(s, designs);
  EXPECT_THAT(text, AllOf(HasSubstr("  WARNING: " + designs[0].warnings[0]), HasSubstr("WARNING: 1 warning")));
  const auto j = report_json(s, designs);
  EXPECT_EQ(j["designs"][0]["warnings"].size(), designs[0].warnings.size());
}

TEST(IoReport, IwpJson) {
  const scenario::Scenario s = scenario::load_scenario(shipped("paper_iwp.toml"));
  const auto designs = scenario::design_all(s);
  const auto j = nlohmann::json::parse(render_json(s, designs));
  EXPECT_EQ(j["scenario"], "paper_iwp");
  EXPECT_EQ(j["source"], shipped("paper_iwp.toml"));
  EXPECT_EQ(j["sampled"], true);
  EXPECT_EQ(j["Ts"], 0.001);
  EXPECT_NEAR(j["K_lq"][0][0].get<double>(), -1622.389, 0.01);
  EXPECT_NEAR(j["K_lq"][0][1].get<double>(), -181.396, 0.01);
  EXPECT_EQ(j["L"], nlohmann::json::parse("[[60.0], [1100.0], [6000.0]]"));
  EXPECT_EQ(j["observer_poles"].size(), 3u);
  ASSERT_EQ(j["designs"].size(), 3u);
  const auto& d = j["designs"][1];
  EXPECT_EQ(d["name"], "[1,20]");
  EXPECT_EQ(d["Gamma"], nlohmann::json::parse("[[1.0, 0.0], [1.0, 20.0]]"));
  for (const char* key : {"Gamma_effective", "K_lq", "L", "F", "G", "observer_poles", "closed_loop_poles",
                          "slowest_rate", "sampled_closed_loop_poles", "spectral_radius", "sampled_slowest_rate",
                          "checks", "warnings"})
    EXPECT_TRUE(d.contains(key)) << key;
  EXPECT_FALSE(d["G"].is_null());
  EXPECT_EQ(d["closed_loop_poles"].size(), 5u);
  EXPECT_EQ(d["closed_loop_poles"][0].size(), 2u);  // [re, im]
  EXPECT_EQ(d["spectral_radius"].get<double>(), designs[1].sampled->spectral_radius);
  EXPECT_EQ(d["F"][0][2].get<double>(), designs[1].F(0, 2));  // full precision
}

TEST(IoReport, CaseStudyJsonIsContinuous) {
  const scenario::Scenario s = scenario::load_scenario(shipped("paper_case_study.toml"));
  const auto j = report_json(s, scenario::design_all(s));
  EXPECT_EQ(j["sampled"], false);
  EXPECT_TRUE(j["Ts"].is_null());
  ASSERT_EQ(j["designs"].size(), 4u);
  for (const auto& d : j["designs"]) {
    EXPECT_TRUE(d["G"].is_null());
    EXPECT_FALSE(d.contains("spectral_radius"));
    EXPECT_FALSE(d.contains("sampled_closed_loop_poles"));
    EXPECT_FALSE(d.contains("sampled_slowest_rate"));
  }
  EXPECT_EQ(j["designs"][2]["name"], "diag(1,10)");
  EXPECT_NEAR(j["L"][1][0].get<double>(), 480030.025625, 1e-3);
}

TEST(IoReport, CountMismatchIsAnError) {
  const scenario::Scenario s = scenario::load_scenario(shipped("paper_case_study.toml"));
  EXPECT_THROW(render_text(s, {}), std::invalid_argument);
}

}  // namespace
}  // namespace adrc::report
