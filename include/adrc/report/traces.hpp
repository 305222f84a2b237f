// Traces as CSV: t, y, e, the ESO estimate, u, d and the saturation flag.
#pragma once

#include <string>

#include "adrc/studies/run.hpp"
#include "adrc/sim/options.hpp"

namespace adrc::report {

// One row per recorded point. Columns: t, y (per output), e = y - v (v = 0),
// ehat1..ehat(n+q), u (per input, as applied), d (per channel), saturated.
std::string trace_csv(const sim::Trace& tr);

// A file-name-safe form of a case name: "diag(1,10)" -> "diag_1_10",
// "[1,20]" -> "1_20".
std::string slug(const std::string& name);

// The CSV's path in a report folder: traces/<scenario>/<gamma>__<disturbance>.csv
std::string trace_path(const studies::ScenarioRun& run, const studies::Cell& c);

}  // namespace adrc::report
