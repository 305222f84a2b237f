// The numeric values of a scenario file, named by path, and a copy of the file
// with some of them replaced: the points of a parameter sweep (sweep_spec.hpp,
// docs/scenarios.md, "[sweep]").
//
// A path names one number (a TOML integer or float) by the keys that lead to it:
//
//   lq.Q[0][0]                                   tables joined by ".", array entries [i] (0-based)
//   compensator.Gamma[diag(1,10)].value[1][1]    an entry of an array of tables by its string `name`
//   simulation.disturbance[sin].terms[0].amp     (when no other entry has that name; else by [i])
//   compensator.Gamma["[1,20]"].value[1][1]      a name with [ ] " or \, or all digits, is quoted
//   reference.iae.sin."diag(1,10)"               a key other than A-Z a-z 0-9 _ - is quoted
//
// Grammar (numeric_paths prints the canonical form; any spelling below is read):
//
//   path     = key { "." key | "[" selector "]" }
//   key      = bare | quoted            bare = 1*( A-Z / a-z / 0-9 / "_" / "-" )
//   selector = index | quoted | name    index = 1*DIGIT, an array position
//   name     = 1*( any character but [ ] " \ ), not all digits
//   quoted   = '"' *( '\' any / any but " and \ ) '"'   (a backslash escapes the next character)
//
// Canonical: keys and names bare when they can be, else quoted (escaping " and
// \ with a backslash); indices without leading zeros. The top-level [sweep] table has no paths.
//
// set_numeric edits the text in place: only the number's characters change, so
// comments, layout and every other value are kept exactly. A float is written
// in the shortest form that reads back bit for bit (std::to_chars), with ".0"
// added when it would otherwise read as an integer; -0.0, subnormals and +-inf
// are kept. An integer leaf stays an integer when the value is integral (and
// within int64; -0.0 becomes 0), else it becomes a float; a key the schema
// requires to be an integer (record_every, seed, channel, order, smoothness, samples)
// then fails in parse_scenario with a message naming it.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace adrc::scenario {

// Every numeric leaf of the document, canonical, in document order. Invalid
// TOML is a ScenarioError naming source, line and column.
std::vector<std::string> numeric_paths(std::string_view toml_text, const std::string& source = "<string>");

// The value at a path. Errors as set_numeric's.
double numeric_value(std::string_view toml_text, const std::string& path, const std::string& source = "<string>");

// toml_text with each path's number replaced by its value. Throws ScenarioError
// naming source and the path for: a syntax error in the path; an unknown path
// (listing the paths that exist: all of them if fewer than 40, else those
// sharing the longest prefix with it, and how many others); a path naming a
// table, an array, a string, ... rather than a number; a leaf assigned twice.
std::string set_numeric(std::string_view toml_text, const std::vector<std::pair<std::string, double>>& assignments,
                        const std::string& source = "<string>");

// toml_text with the string at path replaced by value (a TOML basic string,
// escaped; everything else kept exactly): the web tuner's discretization and
// integrator. The errors are set_numeric's, for strings.
std::string set_string(std::string_view toml_text, const std::string& path, const std::string& value,
                       const std::string& source = "<string>");

}  // namespace adrc::scenario
