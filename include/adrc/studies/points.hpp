// The study engine: a study is a set of points (a sweep's grid, a Monte
// Carlo's samples), each a pure function of its index, and run_points runs
// the points of a range ([StudyOptions::first, last): a shard) on the pool
// (pool.hpp), reading and writing the cache of finished points
// (point_cache.hpp), with progress and interruption (options.hpp). Per point
// and Gamma case and disturbance case: the design, the loop analysis and the
// simulation, one row each; the table is in point order, the same for any
// number of threads or shards. Its columns and statuses: sweep.hpp.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "adrc/design/design.hpp"
#include "adrc/scenario/scenario.hpp"
#include "adrc/scenario/sweep_spec.hpp"
#include "adrc/studies/options.hpp"
#include "adrc/studies/result_table.hpp"

namespace adrc::studies {

// The points of a study (a sweep's grid, a Monte Carlo's samples): run_sweep
// and run_robust (robust.hpp) are run_points over theirs.
struct PointSet {
  std::string index = "point";    // the first column's name
  std::string unit = "points";    // in messages: "interrupted after 3 of 8 points"
  std::vector<std::string> keys;  // the paths every point sets, in order: the next columns
  std::size_t count = 0;
  std::function<scenario::SweepPoint(std::size_t)> at;  // point i < count: a pure function of i
  nlohmann::ordered_json meta;    // added to the table's meta (after first and last)
  // Empty: each point's scenario is designed. Else the controller is fixed:
  // designs[c] is the design of the base scenario's case c (for every case),
  // and a point changes only the true plant and the run. The loop analysed is
  // then the controller on the point's true plant (scenario/true_model.hpp), and the
  // column stable_continuous (after stable) holds the verdict on the
  // continuous-time loop when the analysed loop is sampled.
  std::vector<design::Design> designs;
  // Not empty: why the loop analysis cannot run (the true plant has no linear
  // model of the design model's shape); the columns are left out, as with
  // StudyOptions::analysis = false, and the meta's "analysis" says why.
  std::string no_analysis;
};

// The rows of every point in [options.first, options.last) of the set. The
// base scenario is parsed first and the options checked against it (errors
// are ScenarioErrors; nothing runs).
ResultTable run_points(std::string_view scenario_text, const std::string& source, const PointSet& points,
                       const StudyOptions& options = {});
// The same, with the base scenario parsed already (from scenario_text).
ResultTable run_points(std::string_view scenario_text, const std::string& source, const scenario::Scenario& base,
                       const PointSet& points, const StudyOptions& options = {});

// How many rows failed, by status, in the table's order of first appearance,
// with the first reason of each ("ok" is not listed).
struct FailureCount {
  std::string status;
  std::size_t rows = 0;
  std::string first_reason;
};
std::vector<FailureCount> failures(const ResultTable& t);

}  // namespace adrc::studies
