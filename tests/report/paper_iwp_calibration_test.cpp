// The IWP's pulse calibration (scenarios/paper_iwp.toml, docs/reproduction.md,
// "The pulse and the horizon"): the pulse's width and amplitude were fitted to
// the conventional row's two published figures, Table 3's IAE 0.02755 and
// Fig. 5's peak tilt of about 0.055 rad, at the horizon T = 2 s chosen along
// that family (scripts/iwp_pulse_calibration.py). The reading of before, a
// 0.1 s pulse over T = 10 s fitted to the IAE only, is kept as
// scenarios/examples/paper_iwp_pulse_0p1s.toml.
#include <gtest/gtest.h>

#include <string>

#include "adrc/scenario/scenario.hpp"
#include "adrc/report/paper_scenarios.hpp"
#include "adrc/studies/run.hpp"
#include "report_test_util.hpp"

namespace {

using namespace adrc;

// Kang, Paek & Rim (2022): Table 3 and the text on Fig. 5 ("about 0.055 for
// conventional ADRC but 0.03 and 0.015 for the proposed method").
constexpr double kPaperIae[] = {0.02755, 0.01244, 0.007699};
constexpr double kPaperPeak[] = {0.055, 0.03, 0.015};

std::string shipped_text(const std::string& name) {
  return report_test::read(std::string(ADRC_SOURCE_DIR) + "/scenarios/" + name);
}

// The compiled-in copy that `adrc reproduce` runs.
std::string embedded(const std::string& name) {
  for (const report::EmbeddedScenario& e : report::paper_scenarios())
    if (e.name == name) return e.text;
  return {};
}

struct Row {
  double iae, peak;
};
// The pulse cell of each Gamma case, in the file's order.
std::vector<Row> rows(const studies::ScenarioRun& r) {
  std::vector<Row> out;
  for (std::size_t g = 0; g < r.scenario.cases.size(); ++g) {
    const sim::Metrics& m = r.cell(g, 0).result.metrics;
    out.push_back({scenario::metric_value(m, "iae"), scenario::metric_value(m, "peak_abs_e")});
  }
  return out;
}

TEST(PaperIwpCalibration, ReproducesTheTwoConventionalFiguresItWasFittedTo) {
  const std::string text = embedded("paper_iwp");
  ASSERT_FALSE(text.empty());
  // The build embeds scenarios/paper_iwp.toml as it is (regenerated on change).
  EXPECT_EQ(text, shipped_text("paper_iwp.toml"));
  const scenario::Scenario s = scenario::parse_scenario(text, "scenarios/paper_iwp.toml");
  ASSERT_TRUE(s.simulation.has_value());
  EXPECT_EQ(s.simulation->options.T, 2.0);
  const studies::ScenarioRun run = studies::run_scenario(s, false);
  ASSERT_EQ(run.scenario.cases.size(), 3u);
  ASSERT_EQ(run.scenario.cases[0].name, "conventional");
  const std::vector<Row> r = rows(run);
  // IAE to 0.1% (the amplitude is rounded to 5 digits), peak to 2% (the width
  // is rounded to 1 ms; Fig. 5's 0.055 is read off a plot).
  EXPECT_NEAR(r[0].iae / kPaperIae[0], 1.0, 1e-3) << "conventional IAE " << r[0].iae;
  EXPECT_NEAR(r[0].peak / kPaperPeak[0], 1.0, 0.02) << "conventional peak " << r[0].peak;
  // The Gamma rows were not fitted: their ratios to the conventional row are
  // within 15% of the paper's (measured: IAE 0.514, 0.299; peak 0.487, 0.264).
  for (std::size_t g = 1; g < 3; ++g) {
    SCOPED_TRACE(run.scenario.cases[g].name);
    EXPECT_NEAR((r[g].iae / r[0].iae) / (kPaperIae[g] / kPaperIae[0]), 1.0, 0.15);
    EXPECT_NEAR((r[g].peak / r[0].peak) / (kPaperPeak[g] / kPaperPeak[0]), 1.0, 0.15);
    EXPECT_LT(r[g].iae, r[g - 1].iae);
    EXPECT_LT(r[g].peak, r[g - 1].peak);
  }
}

TEST(PaperIwpCalibration, TheReadingOfBeforeStaysAvailable) {
  const scenario::Scenario s =
      scenario::load_scenario(std::string(ADRC_SOURCE_DIR) + "/scenarios/examples/paper_iwp_pulse_0p1s.toml");
  ASSERT_TRUE(s.simulation.has_value());
  EXPECT_EQ(s.simulation->options.T, 10.0);
  const std::vector<Row> r = rows(studies::run_scenario(s, false));
  ASSERT_EQ(r.size(), 3u);
  // Only the amplitude was fitted, to the IAE; the peak is half of Fig. 5's and
  // the IAE ratios 0.150 and 0.082 (docs/reproduction.md).
  EXPECT_NEAR(r[0].iae / kPaperIae[0], 1.0, 1e-3) << "conventional IAE " << r[0].iae;
  EXPECT_NEAR(r[0].peak, 0.0277, 0.0277 * 0.01);
  EXPECT_NEAR(r[1].iae / r[0].iae, 0.150, 0.002);
  EXPECT_NEAR(r[2].iae / r[0].iae, 0.082, 0.002);
}

}  // namespace
