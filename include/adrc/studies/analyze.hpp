// The loop analysis of a scenario (`adrc analyze`): each Gamma case's design
// under design::analyze_loop, continuous and, when the design has Ts,
// sampled (with [simulation]'s delays; scenario/loop_options.hpp). The renderings
// are report/loop_report.hpp's.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "adrc/design/loop_analysis.hpp"
#include "adrc/scenario/scenario.hpp"

namespace adrc::studies {

struct CaseAnalysis {
  std::string name;                             // the Gamma case
  design::LoopAnalysis continuous;
  std::optional<design::LoopAnalysis> sampled;  // when the design has Ts
};

// Every case, or the one named (find_case's error for an unknown name).
std::vector<CaseAnalysis> analyze_scenario(const scenario::Scenario& s, const std::string& case_name = "");

}  // namespace adrc::studies
