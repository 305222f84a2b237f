// Scenario files (TOML): a plant, LQ weights, observer, one or several Gamma,
// input limits and the sample time. The schema is in docs/scenarios.md. Every
// key is checked: an unknown or missing key, a wrong type or shape, or a bad
// value throws ScenarioError naming the file, the key, the value and what was
// expected.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "adrc/design/design.hpp"

namespace adrc::io {

class ScenarioError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

struct GammaCase {
  std::string name;     // e.g. "conventional", "diag(1,10)" (Table 1 row names)
  design::Matrix Gamma; // n x n
};

struct Scenario {
  std::string name;
  std::string description;
  std::string source;         // file name, for messages
  std::string builtin;        // "case_study", "iwp", or "" for matrices
  design::DesignSpec spec;    // spec.Gamma is unset; see cases
  std::vector<GammaCase> cases;
};

Scenario parse_scenario(std::string_view toml_text, const std::string& source = "<string>");
Scenario load_scenario(const std::string& path);

// The design for one case: spec with Gamma = case.Gamma. Design errors are
// rethrown as ScenarioError prefixed with the source and the case's name.
design::Design design_case(const Scenario& s, const GammaCase& c);

}  // namespace adrc::io
