// Tables of a scenario run: the metrics of every cell (`adrc run`), and the
// comparison with the published values of [reference] (`adrc reproduce`:
// the paper's value, ours, the difference in %, and each row's ratio to the
// first Gamma case, the conventional ADRC).
#pragma once

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

#include "adrc/studies/run.hpp"

namespace adrc::report {

// One published value against ours.
struct Comparison {
  std::string metric;       // scenario::metric_names()
  std::string disturbance;  // disturbance case name (a table column)
  std::string gamma;        // Gamma case name (a table row)
  double paper = 0;
  double ours = 0;
  double diff_percent = 0;  // 100 (ours - paper) / paper
  // ratio to the first Gamma case's value in the same column (if it has one)
  std::optional<double> paper_ratio, ours_ratio;
  bool approximate = false;  // read off a figure
};

// Every [reference] value, in the order metric, disturbance, Gamma case (file order).
std::vector<Comparison> compare(const studies::ScenarioRun& run);

// `adrc run`: one row per (Gamma, disturbance) with every metric, and the
// slowest closed-loop mode of the design (continuous, or sampled if Ts is set).
std::string metrics_text(const studies::ScenarioRun& run);
nlohmann::json metrics_json(const studies::ScenarioRun& run);

// The comparison of one metric as a table: rows Gamma cases, a column group
// (paper, ours, diff %) per disturbance, then the ratios to the first row.
std::string comparison_text(const studies::ScenarioRun& run, const std::string& metric, const std::string& title);
std::string comparison_markdown(const studies::ScenarioRun& run, const std::string& metric, const std::string& title);

// {disturbance: {gamma: {"paper", "ours", "diff_percent", "paper_ratio", "ours_ratio"}}}
nlohmann::json comparison_json(const studies::ScenarioRun& run, const std::string& metric);

// Remark 2: per Gamma case the slowest mode, IAE and control effort, for
// every disturbance case.
std::string tradeoff_text(const studies::ScenarioRun& run);
std::string tradeoff_markdown(const studies::ScenarioRun& run);

}  // namespace adrc::report
