// Text and JSON renderings of the designs of a scenario (one per Gamma case),
// as printed by `adrc design`. Numbers in the text use 6 significant digits
// (%.6g); the JSON carries full double precision. Matrices: the text writes
// them MATLAB-style, rows separated by ';' ([a, b; c, d], a column is
// [a; b; c]); the JSON as arrays of rows. Poles are sorted: continuous by
// real part, slowest first; sampled by modulus, largest first.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "adrc/design/design.hpp"
#include "adrc/design/text.hpp"
#include "adrc/scenario/scenario.hpp"

namespace adrc::report {

// designs[i] is the design of s.cases[i]; throws std::invalid_argument if the
// counts differ.
std::string render_text(const scenario::Scenario& s, const std::vector<design::Design>& designs);
nlohmann::ordered_json report_json(const scenario::Scenario& s, const std::vector<design::Design>& designs);
// report_json(...).dump(2)
std::string render_json(const scenario::Scenario& s, const std::vector<design::Design>& designs);

}  // namespace adrc::report
