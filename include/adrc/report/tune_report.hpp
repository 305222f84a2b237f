// The text and the JSON object of `adrc tune` (docs/tuning.md), shared by the CLI
// (apps/adrc/tune_command.cpp) and the Python binding (adrc.tune's
// TuneResult.to_dict()).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "adrc/studies/tune.hpp"

namespace adrc::report {

// "BOBYQA" without constraints, else "COBYLA": the local phase's method.
const char* tune_local_method(const studies::TuneOptions& o);

// {"scenario", "objective", "sense", "subject_to", "feasible", "variables"
// (key, lo, hi, log, value), "value", "row" (the best row; {} if none),
// "evaluations" (total, global, local, failed, infeasible), "stop" (global,
// local), "wrote" (only if wrote is not empty)}. Numbers that are NaN are
// null, +-inf the strings "inf" and "-inf". r is tune(..., o).
nlohmann::ordered_json tune_json(const studies::TuneOptions& o, const studies::TuneResult& r, const std::string& wrote = "");

// The text: the objective and the constraints, each variable's value and box,
// the objective's and each constrained column's value, the evaluations and
// the stops; "wrote" lines for the tuned scenario and the history when given.
// source names the scenario when the history's meta does not.
std::string tune_text(const studies::TuneOptions& o, const studies::TuneResult& r, const std::string& source,
                      const std::string& tuned = "", const std::string& history = "");

}  // namespace adrc::report
