// `adrc analyze`: the loop analysis (design/loop_analysis.hpp) of each Gamma
// case of a scenario, continuous and, when the scenario has [sampling] Ts,
// sampled (with [simulation] one_sample_delay if set). Text uses %.6g, JSON
// full precision; an infinite value is "inf" in text and null in JSON, as is
// an undefined frequency.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "adrc/scenario/scenario.hpp"
#include "adrc/studies/analyze.hpp"

namespace adrc::report {

std::string analysis_text(const scenario::Scenario& s, const std::vector<studies::CaseAnalysis>& cases);
nlohmann::ordered_json analysis_json(const scenario::Scenario& s, const std::vector<studies::CaseAnalysis>& cases);

}  // namespace adrc::report
