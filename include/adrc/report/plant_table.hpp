// The plant registry as text: the Markdown table of docs/scenarios.md (a test
// checks that the document holds exactly this text) and JSON, printed by
// `adrc plants [--json]`.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace adrc::report {

// One section per builtin plant: its description, source, channels and a
// table of its parameters (name, unit, default, range, meaning).
std::string plants_markdown();

nlohmann::json plants_json();

}  // namespace adrc::report
