// The reports of `adrc robust` (docs/robustness.md): the text on stdout and
// the JSON of --json, shared by the CLI (apps/adrc/robust_command.cpp) and
// the Python binding (adrc.robust's RobustResult.to_dict()).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "adrc/studies/robust.hpp"
#include "adrc/studies/worst_case.hpp"

namespace adrc::report {

// The columns the text report and the figures show by default: the table's
// columns (every channel, in its order) of the descriptor tables' summary
// entries (sim::kMetrics, design::kLoopOutputs): iae, peak_abs_e, int_u2,
// max_abs_u, saturated_fraction, gain_margin, phase_margin, delay_margin,
// disk_margin and Ms.
std::vector<std::string> default_robust_columns(const studies::ResultTable& t);

// The columns named in a list ("iae, Ms", constraints.hpp lookup_column: exact,
// then case-insensitive; a base name like "iae" names all its channels); a
// TableError naming an unknown or text column and listing the numeric ones.
std::vector<std::string> robust_columns(const studies::ResultTable& t, const std::string& list);

// {"scenario", "source", "samples", "first", "last", "method", "seed",
// "uncertainty" (the parameters as the table's meta has them), "cases": [{
// "case", "disturbance", "samples", "invalid", "analysed", "p_unstable",
// "p_unstable_continuous", "simulated", "p_diverged", "p_saturated",
// "columns": {name: {"n", "mean", "p5", "p50", "p95", "worst",
// "worst_sample", "rank_correlation": {key: rho}, "most_influential"}}}]}.
// NaN is null, +-inf "inf"/"-inf" (as the result table's JSON).
nlohmann::ordered_json robust_json(const studies::ResultTable& t, const studies::RobustSummary& s);

// The text: the run, then per (case, disturbance) the probabilities and a
// table of the given columns (mean, p5, p50, p95, worst, its sample, the most
// influential parameter and its rank correlation).
std::string robust_text(const studies::ResultTable& t, const studies::RobustSummary& s, const std::vector<std::string>& columns);

// The parameter with the largest |rank correlation| ("" if every one is NaN).
std::string most_influential(const studies::RobustSummary& s, const studies::ColumnStats& c, double* rho = nullptr);

// {"column", "case", "disturbance", "sense", "status", "reason", "value",
// "parameters": {key: value}, "unit": [u...], "monte_carlo": {"sample",
// "worst", "worse_by", "worse_by_relative"} (null without a table),
// "evaluations": {total, global, local, failed}, "stop": {global, local}}.
nlohmann::ordered_json worst_case_json(const studies::WorstCaseResult& w, const scenario::UncertaintySpec& spec);
std::string worst_case_text(const studies::WorstCaseResult& w, const scenario::UncertaintySpec& spec);

}  // namespace adrc::report
