// The loop outputs' descriptor table (design/loop_outputs.hpp) and its
// readers: the sweep table's columns, `adrc analyze --json`'s keys, robust's
// senses and defaults. The independent values: the LoopAnalysis fields named
// by hand (not through the table's getters), and the JSON against the table.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "adrc/design/loop_outputs.hpp"
#include "adrc/report/loop_report.hpp"
#include "adrc/scenario/scenario.hpp"
#include "adrc/sim/metrics.hpp"
#include "adrc/studies/robust.hpp"
#include "adrc/report/robust_report.hpp"
#include "adrc/studies/sweep.hpp"

namespace adrc::studies {
namespace {

using design::kLoopOutputs;
using design::LoopOutputOf;

// Two inputs, two outputs, a continuous loop (no [sampling]): the per-input
// columns repeat.
const char* kTwoInputs =
    "name = \"two\"\n"
    "[plant]\nA = [[0, 1], [-1, -0.5]]\nB_u = [[1, 0], [0.5, 2]]\nB_f = [[1, 0], [0, 1]]\nC = [[1, 0], [0, 1]]\n"
    "[lq]\nQ = [[4, 0], [0, 1]]\nR = [[1, 0], [0, 2]]\n"
    "[observer]\nbandwidth = 30.0\n"
    "[compensator]\n"
    "[[compensator.Gamma]]\nname = \"g\"\nvalue = [[1, 0], [0, 3]]\n";

// Equal, or both NaN (an undefined frequency: no crossing).
::testing::AssertionResult Same(double a, double b) {
  if (a == b || (std::isnan(a) && std::isnan(b))) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << a << " != " << b;
}

TEST(LoopOutputs, NamesAreUniqueAndApartFromTheMetrics) {
  std::set<std::string> names;
  for (const auto& o : kLoopOutputs) EXPECT_TRUE(names.insert(std::string(o.name)).second) << o.name;
  for (const auto& m : sim::kMetrics) EXPECT_EQ(names.count(std::string(m.name)), 0u) << m.name;
  for (const char* c : {"point", "sample", "case", "disturbance", "status", "reason", "steps", "stable_continuous"})
    EXPECT_EQ(names.count(c), 0u) << c;
}

TEST(LoopOutputs, PerInputEntriesAreOneGroup) {
  // loop_output_columns repeats one consecutive group per input.
  int groups = 0;
  for (std::size_t k = 0; k < design::kLoopOutputCount; ++k)
    if (kLoopOutputs[k].of == LoopOutputOf::input && (k == 0 || kLoopOutputs[k - 1].of != LoopOutputOf::input))
      ++groups;
  EXPECT_EQ(groups, 1);
  for (const auto& o : kLoopOutputs) {
    if (o.frequency) {
      EXPECT_EQ(o.of, LoopOutputOf::loop) << o.name;
    }
  }
}

TEST(LoopOutputs, SweepColumnsAndAnalyzeJsonCarryTheSameNamesAndValues) {
  const scenario::Scenario s = scenario::parse_scenario(kTwoInputs, "two.toml");
  const std::vector<studies::CaseAnalysis> cases = studies::analyze_scenario(s);
  ASSERT_EQ(cases.size(), 1u);
  const design::LoopAnalysis& a = cases[0].continuous;
  ASSERT_EQ(a.input.size(), 2u);
  ASSERT_TRUE(a.stable);

  scenario::SweepSpec spec;
  spec.axes.push_back(scenario::parse_vary("lq.Q[0][0]=4"));
  const ResultTable t = run_sweep(kTwoInputs, "two.toml", spec);
  ASSERT_EQ(t.rows(), 1u);
  // The fields by hand: the table's getters must pick these.
  const auto cell = [&](const char* name) { return t.at(name).numbers[0]; };
  EXPECT_EQ(cell("stable"), 1.0);
  EXPECT_TRUE(Same(cell("slowest_rate"), a.slowest_rate));
  EXPECT_TRUE(std::isnan(cell("spectral_radius")));  // a continuous loop has none
  for (std::size_t i = 0; i < 2; ++i) {
    const std::string j = "[" + std::to_string(i) + "]";
    EXPECT_TRUE(Same(cell(("gain_margin" + j).c_str()), a.input[i].gain_margin));
    EXPECT_TRUE(Same(cell(("gm_frequency" + j).c_str()), a.input[i].gm_frequency)) << i;
    EXPECT_TRUE(Same(cell(("phase_margin" + j).c_str()), a.input[i].phase_margin));
    EXPECT_TRUE(Same(cell(("pm_frequency" + j).c_str()), a.input[i].pm_frequency)) << i;
    EXPECT_TRUE(Same(cell(("delay_margin" + j).c_str()), a.input[i].delay_margin));
  }
  EXPECT_TRUE(Same(cell("disk_margin"), a.disk_margin));
  EXPECT_TRUE(Same(cell("Ms"), a.Ms.value));
  EXPECT_TRUE(Same(cell("Mt"), a.Mt.value));
  EXPECT_TRUE(Same(cell("Ms_output"), a.Ms_output.value));
  EXPECT_TRUE(Same(cell("Mt_output"), a.Mt_output.value));
  EXPECT_TRUE(Same(cell("noise_to_u"), a.noise_to_u.value));
  EXPECT_TRUE(Same(cell("noise_to_u_h2"), a.noise_to_u_h2));
  EXPECT_TRUE(Same(cell("disturbance_dc"), a.disturbance_dc));
  EXPECT_TRUE(Same(cell("disturbance_peak"), a.disturbance_peak.value));
  EXPECT_TRUE(Same(cell("bandwidth"), a.bandwidth));

  // analyze --json: one key per loop-level entry, the same value; the
  // per-input group inside input_margins under the same names.
  const nlohmann::ordered_json j = report::analysis_json(s, cases)["cases"][0]["continuous"];
  for (const auto& o : kLoopOutputs) {
    const std::string key(o.name);
    if (o.sampled_only) {
      EXPECT_FALSE(j.contains(key)) << key;
      continue;
    }
    if (o.of == LoopOutputOf::input) {
      for (std::size_t i = 0; i < 2; ++i) {
        const auto& v = j["input_margins"][i][key];
        const double want = o.value(a, i);
        if (std::isfinite(want)) {
          EXPECT_EQ(v.get<double>(), want) << key;
        } else {
          EXPECT_TRUE(v.is_null()) << key;
        }
      }
      continue;
    }
    ASSERT_TRUE(j.contains(key)) << key;
    const auto& v = o.frequency ? j[key]["value"] : j[key];
    if (o.flag) {
      EXPECT_EQ(v.get<bool>(), o.value(a, 0) != 0) << key;
    } else if (std::isfinite(o.value(a, 0))) {
      EXPECT_EQ(v.get<double>(), t.at(key).numbers[0]) << key;
    } else {
      EXPECT_TRUE(v.is_null()) << key;
    }
  }
  for (const char* old : {"disk_margin_multiloop", "noise_to_u_hinf", "disturbance_to_y_dc", "disturbance_to_y_peak"})
    EXPECT_FALSE(j.contains(old)) << old;
  EXPECT_TRUE(j["input_margins"][0].contains("phase_margin"));
}

TEST(LoopOutputs, RobustSensesComeFromTheTables) {
  EXPECT_EQ(sense_of("phase_margin[1]"), Sense::higher);
  EXPECT_EQ(sense_of("disk_margin"), Sense::higher);
  EXPECT_EQ(sense_of("stable"), Sense::higher);
  EXPECT_EQ(sense_of("stable_continuous"), Sense::higher);
  EXPECT_EQ(sense_of("Ms"), Sense::lower);
  EXPECT_EQ(sense_of("spectral_radius"), Sense::lower);
  EXPECT_EQ(sense_of("gm_frequency"), Sense::none);
  EXPECT_EQ(sense_of("bandwidth"), Sense::none);
  EXPECT_EQ(sense_of("iae[0]"), Sense::lower);
  EXPECT_EQ(sense_of("settled"), Sense::higher);
  EXPECT_EQ(sense_of("settle_band"), Sense::none);
  EXPECT_EQ(sense_of("steady_state_error"), Sense::magnitude);
  EXPECT_EQ(sense_of("steps"), Sense::none);
  EXPECT_EQ(sense_of("plant.b"), Sense::lower);  // a sampled parameter
  // Which way is worse: larger badness.
  EXPECT_GT(design::badness(Sense::higher, 1.0), design::badness(Sense::higher, 2.0));
  EXPECT_GT(design::badness(Sense::magnitude, -3.0), design::badness(Sense::magnitude, 2.0));
  EXPECT_GT(design::badness(Sense::lower, 3.0), design::badness(Sense::lower, 2.0));
}

TEST(LoopOutputs, RobustDefaultsAreTheSummaryEntries) {
  ResultTable t;
  for (const char* c : {"sample", "plant.b", "case", "stable", "gain_margin[0]", "gain_margin[1]", "gm_frequency[0]",
                        "phase_margin[0]", "delay_margin[0]", "disk_margin", "Ms", "Mt", "iae", "ise", "max_abs_u",
                        "int_u2", "saturated_fraction", "peak_abs_e", "steps"})
    t.add_column(c, std::string(c) == "case" ? Column::Kind::text : Column::Kind::number);
  const std::vector<std::string> want = {"gain_margin[0]", "gain_margin[1]", "phase_margin[0]", "delay_margin[0]",
                                         "disk_margin",    "Ms",             "iae",             "max_abs_u",
                                         "int_u2",         "saturated_fraction", "peak_abs_e"};
  EXPECT_EQ(report::default_robust_columns(t), want);
}

}  // namespace
}  // namespace adrc::studies
