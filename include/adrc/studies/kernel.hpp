// A study kind's kernel: how a scenario's text and the kind's own parameters
// become the rows of its points, which the engine runs (run_points of
// points.hpp: the pool, shards, the cache, progress, interruption, with the
// options every study shares, options.hpp). The kernel says what it takes,
// so the command line and Python offer it without code of their own: each
// parameter is a CLI option (--name, '_' spelled '-') and a Python keyword.
// The registry that joins a kernel to its report is report/study_kinds.hpp.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "adrc/studies/options.hpp"
#include "adrc/studies/result_table.hpp"

namespace adrc::studies {

struct StudyParameter {
  enum class Type {
    count,    // an integer >= 1
    integer,  // an integer >= 0 (64 bits: a seed)
    text,
    texts,    // a list of text (a CLI option given again and again)
  };
  std::string_view name;  // "samples": --samples, keyword samples
  Type type;
  std::string_view help;
  std::string_view default_text = {};  // shown in --help; the kernel applies the default
  bool report_only = false;            // read by the report only: the table does not depend on it
};

// The parameters given to a study, by name: a JSON object of numbers, text
// and arrays of text (what the CLI parsed, or Python's keywords). The
// getters assume check_args has passed.
class StudyArgs {
 public:
  StudyArgs() = default;
  explicit StudyArgs(nlohmann::json values) : values_(std::move(values)) {}
  bool given(std::string_view name) const;
  std::optional<std::uint64_t> number(std::string_view name) const;  // count and integer
  std::string text(std::string_view name, std::string_view absent = {}) const;
  std::vector<std::string> texts(std::string_view name) const;
  const nlohmann::json& values() const { return values_; }

 private:
  nlohmann::json values_ = nlohmann::json::object();
};

struct StudyKernel {
  std::string_view name;   // "sweep": the CLI command, the Python kind
  std::string_view index;  // the table's first column: "point", "sample"
  std::string_view unit;   // progress and messages: "points", "samples"
  std::string_view table;  // the scenario table that specifies the study: "[sweep]", "[uncertainty]"
  std::string_view what;   // the study in messages: "sweep", "Monte Carlo"
  std::string_view description;  // the command's help
  std::vector<StudyParameter> parameters;
  // The statuses of rows nothing could be computed for: when every row has
  // one, the study failed (the CLI's exit code 3). Empty: every status but "ok".
  std::vector<std::string_view> failing;
  // The points the scenario and the parameters specify.
  std::size_t (*points)(std::string_view text, const std::string& source, const StudyArgs& args);
  // The rows of the points [o.first, o.last).
  ResultTable (*run)(std::string_view text, const std::string& source, const StudyArgs& args, const StudyOptions& o);
};

// A scenario::ScenarioError naming the kind, the parameter, its value and
// what was expected, unless every value given is one of k's parameters of
// its type.
void check_args(const StudyKernel& k, const StudyArgs& args);

// Unless every row failed: "". Else why, as the CLI's exit-3 message
// ("every row of the sweep failed (reasons above)", "no sample of the Monte
// Carlo could be evaluated; invalid: 4 rows, e.g. ...").
std::string study_failed(const StudyKernel& k, const ResultTable& t);

}  // namespace adrc::studies
