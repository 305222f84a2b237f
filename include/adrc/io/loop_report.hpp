// `adrc analyze`: the loop analysis (design/loop_analysis.hpp) of each Gamma
// case of a scenario, continuous and, when the scenario has [sampling] Ts,
// sampled (with [simulation] one_sample_delay if set). Text uses %.6g, JSON
// full precision; an infinite value is "inf" in text and null in JSON, as is
// an undefined frequency.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "adrc/design/loop_analysis.hpp"
#include "adrc/io/scenario.hpp"

namespace adrc::io {

struct CaseAnalysis {
  std::string name;                          // the Gamma case
  design::LoopAnalysis continuous;
  std::optional<design::LoopAnalysis> sampled;  // when the design has Ts
};

// The options of the loop from the scenario: the sample delay, and the state
// reference of a measured design (sim/state_reference.hpp).
design::LoopOptions loop_options(const Scenario& s, const design::Design& d, bool sampled);

// Every case, or the one named (find_case's error for an unknown name).
std::vector<CaseAnalysis> analyze_scenario(const Scenario& s, const std::string& case_name = "");

std::string analysis_text(const Scenario& s, const std::vector<CaseAnalysis>& cases);
nlohmann::ordered_json analysis_json(const Scenario& s, const std::vector<CaseAnalysis>& cases);

}  // namespace adrc::io
