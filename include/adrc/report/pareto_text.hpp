// The text and the figure of `adrc pareto` (docs/pareto.md); its JSON is
// pareto_report.hpp's. r is studies::pareto_front(t, ...); source names the
// table (the CLI: its RESULTS path).
#pragma once

#include <string>

#include "adrc/report/pareto_figure.hpp"
#include "adrc/studies/pareto.hpp"
#include "adrc/studies/result_table.hpp"

namespace adrc::report {

// The front as a table (point, the parameters, case, disturbance, the
// objectives; the knee marked *), with the candidates and the rejections
// counted by reason and by comparison; "figure written to" when figure is set.
std::string pareto_text(const studies::ResultTable& t, const studies::ParetoResult& r, const std::string& source,
                        const std::string& figure = "");

// The figure's data: the front labelled by the columns of label_option
// (comma-separated; empty: the swept parameters, with case and disturbance
// when they vary along the front), the dominated and the infeasible rows.
// A TableError names an unknown label column.
ParetoPlot pareto_plot(const studies::ResultTable& t, const studies::ParetoResult& r, const std::string& source,
                       const std::string& label_option = "");

}  // namespace adrc::report
