// The registry of study kinds: each joins a kernel (studies/kernel.hpp: its
// parameters, its points, its rows) to its report (the summary of its table,
// as text and as JSON). The command line offers each kind as `adrc <kind>`
// (apps/adrc/study_command.hpp), Python as adrc.study(kind, ...) and on an
// executor or a Dask cluster (python/adrc/_executor.py). The registry sits at
// the report layer, above both halves it joins. A new kind is its kernel
// (src/studies/<kind>.cpp), its report (src/report/<kind>_report.cpp), its
// entry in src/report/study_kinds.cpp and its test (docs/architecture.md).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "adrc/studies/kernel.hpp"
#include "adrc/studies/result_table.hpp"

namespace adrc::report {

struct StudyReport {
  std::string text;             // the CLI's stdout after the table
  nlohmann::ordered_json json;  // the same, as data (Python's to_dict, the CLI's --json where a kind has it)
};

struct StudyKind {
  const studies::StudyKernel& kernel;
  // The report of a table of this kind (any shard or merge of shards), with
  // the parameters it was run with (the report_only ones are the report's).
  StudyReport (*report)(const studies::ResultTable& t, const studies::StudyArgs& args);
  std::string_view name() const { return kernel.name; }
};

const std::vector<StudyKind>& study_kinds();

// The kind called name; a std::invalid_argument listing the kinds for another.
const StudyKind& study_kind(std::string_view name);

}  // namespace adrc::report
