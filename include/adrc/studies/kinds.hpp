// The registry of study kinds over points: each kind is a kernel (how a
// scenario's table becomes a PointSet, sweep.hpp) that the engine runs
// (run_points: the pool, shards, the cache, progress, interruption; the
// options of options.hpp). The CLI's study commands, the Python executor and
// the bindings read this table; a new kind is one entry here, its kernel, its
// report and its test.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "adrc/studies/options.hpp"
#include "adrc/studies/result_table.hpp"

namespace adrc::studies {

struct StudyKind {
  std::string_view name;   // "sweep": the CLI command and the Python executor's kind
  std::string_view index;  // the table's first column: "point", "sample"
  std::string_view unit;   // progress and messages: "points", "samples"
  std::string_view table;  // the scenario table that specifies the study: "[sweep]", "[uncertainty]"
  // The points the scenario's table specifies.
  std::size_t (*points)(std::string_view text, const std::string& source);
  // The rows of the points [o.first, o.last) of that study.
  ResultTable (*run)(std::string_view text, const std::string& source, const StudyOptions& o);
};

const std::vector<StudyKind>& study_kinds();

// The kind called name; a std::invalid_argument listing the kinds for another.
const StudyKind& study_kind(std::string_view name);

// The unit of a table's index column ("points" for "point"), "points" if none is known.
std::string_view study_unit(std::string_view index);

}  // namespace adrc::studies
