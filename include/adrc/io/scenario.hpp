// Scenario files (TOML): a plant, LQ weights, observer, one or several Gamma,
// input limits and the sample time. The schema is in docs/scenarios.md. Every
// key is checked: an unknown or missing key, a wrong type or shape, or a bad
// value throws ScenarioError naming the file, the key, the value and what was
// expected.
//
// Two stages. parse_scenario checks the schema and everything local to one
// value: types, shapes against the plant's n, m, q, r, finiteness, enums,
// Ts > 0, u_min < u_max, Gamma >= 0 (with the line of the offending key).
// design_case runs the design layer, which checks the properties of the whole
// (Assumptions 1-2, Q >= 0, R > 0, a stable observer); its DesignError comes
// back as ScenarioError prefixed with the file and the Gamma case's name.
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
// source = path as given; a missing or unreadable file is a ScenarioError.
Scenario load_scenario(const std::string& path);

// The design for one case: spec with Gamma = case.Gamma. Design errors are
// rethrown as ScenarioError prefixed with the source and the case's name.
design::Design design_case(const Scenario& s, const GammaCase& c);

// design_case for every case, in the file's order (result i is s.cases[i]).
std::vector<design::Design> design_all(const Scenario& s);

}  // namespace adrc::io
