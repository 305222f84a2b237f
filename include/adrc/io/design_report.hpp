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
#include "adrc/io/scenario.hpp"

namespace adrc::io {

// %.6g, with -0 printed as 0.
std::string format_number(double v);
// [a, b; c, d]; a 1 x k row [a, b], a k x 1 column [a; b]; an empty matrix [].
std::string format_matrix(const design::Matrix& M);
// [p1, p2, ...] with complex entries as re+imj.
std::string format_poles(const design::ComplexVector& poles);

// Sorted copies (see above).
design::ComplexVector sorted_continuous_poles(const design::ComplexVector& poles);
design::ComplexVector sorted_sampled_poles(const design::ComplexVector& poles);

// designs[i] is the design of s.cases[i]; throws std::invalid_argument if the
// counts differ.
std::string render_text(const Scenario& s, const std::vector<design::Design>& designs);
nlohmann::ordered_json report_json(const Scenario& s, const std::vector<design::Design>& designs);
// report_json(...).dump(2)
std::string render_json(const Scenario& s, const std::vector<design::Design>& designs);

}  // namespace adrc::io
