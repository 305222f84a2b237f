// The paper's scenarios (scenarios/paper_*.toml), compiled into the library
// so `adrc reproduce` needs no files at run time.
#pragma once

#include <string>
#include <vector>

namespace adrc::report {

struct EmbeddedScenario {
  std::string name;  // file stem, e.g. "paper_case_study"
  std::string text;  // the TOML
};

const std::vector<EmbeddedScenario>& paper_scenarios();

}  // namespace adrc::report
