// The JSON object of `adrc pareto --json` (docs/pareto.md), shared by the CLI
// (apps/adrc/pareto_command.cpp) and the Python binding (adrc.pareto's
// ParetoResult.to_dict()).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "adrc/studies/pareto.hpp"
#include "adrc/studies/result_table.hpp"

namespace adrc::report {

// {"source", "scenario" (if the table's meta has one), "objectives", "where",
// "subject_to", "rows", "candidates", "dominated", "rejected" (counts by
// reason and by comparison), "knee", "front_rows", "front" (the front's rows,
// as to_json's), "figure" (only if figure is not empty)}. r is
// pareto_front(t, ...); source names the table (the CLI: its RESULTS path).
nlohmann::ordered_json pareto_json(const studies::ResultTable& t, const studies::ParetoResult& r, const std::string& source,
                                   const std::string& figure = "");

}  // namespace adrc::report
