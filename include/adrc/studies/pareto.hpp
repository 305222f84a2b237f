// Pareto fronts over a result table (`adrc pareto`, docs/pareto.md).
//
// Objectives: 2 or 3 numeric columns, each minimized, or maximized when
// written "max:COLUMN" ("min:COLUMN" is the explicit default). A point
// dominates another if it is no worse in every objective and better in at
// least one; the front is the set of candidates no candidate dominates
// (exact duplicates do not dominate each other: all copies are on the front).
//
// Candidates: the rows with status "ok" (when the table has a status column)
// that pass the filter (--where), satisfy the constraints (--subject-to), and
// have every objective a number (not NaN); each other row is rejected for the
// first of these reasons it meets.
//
// The knee, in objectives normalized to [0, 1] over the front (an objective
// constant over the front normalizes to 0):
//   2 objectives: the front point farthest from the line through the two
//     extreme points, on the side of the utopia point (0, 0); the extremes are
//     (0, 1) and (1, 0), so this is the point of least sum of normalized
//     objectives. When no point lies on that side by more than 1e-9 (a front
//     of 1 or 2 points, or a straight one), the point nearest the utopia point.
//   3 objectives: the point nearest the utopia point (0, 0, 0) (Euclidean).
// Ties go to the first in front order.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "adrc/studies/constraints.hpp"
#include "adrc/studies/result_table.hpp"

namespace adrc::studies {

struct Objective {
  std::string column;  // as written, then (resolve_objectives) the table's name
  bool maximize = false;
};

// "iae,max:disk_margin": a comma-separated list (commas inside [ ] or "..."
// belong to the name), each a column with an optional "min:" or "max:".
// A TableError `<where> "<list>": ...` if it does not hold 2 or 3
// objectives or a name is empty.
std::vector<Objective> parse_objectives(std::string_view list, const std::string& where);

// A comma-separated list of column names split at the commas outside [ ]
// and "..." (so key paths such as Gamma[diag(1,10)] stay whole), each trimmed.
std::vector<std::string> split_column_list(std::string_view list);

// Each objective's column in t (constraints.hpp lookup_column: exact, then
// case-insensitive); a TableError naming an unknown or text column and
// listing the numeric ones.
void resolve_objectives(std::vector<Objective>& objectives, const ResultTable& t);

// Indices of the non-dominated points of n points of k = 2 or 3 minimized
// objectives, values row-major (point i's are values[i*k .. i*k+k), none
// NaN), sorted lexicographically by objective (first, then second, ...).
// O(n log n): the points in lexicographic order, each checked against a
// staircase of the (second, third) objectives of the front so far.
// std::invalid_argument unless k is 2 or 3.
std::vector<std::size_t> non_dominated(const std::vector<double>& values, std::size_t k);

// The knee (above) of a front of k minimized objectives, values as in
// non_dominated, in front order; its index in the front. std::invalid_argument
// for an empty front or k other than 2 or 3.
std::size_t knee_point(const std::vector<double>& front_values, std::size_t k);

enum class Rejection { status, where, subject_to, objective };
const char* rejection_text(Rejection r);  // "not ok", "--where", "--subject-to", "objective missing"

struct RejectedRow {
  std::size_t row = 0;
  Rejection reason = Rejection::status;
  std::size_t comparison = 0;  // where, subject_to: the first comparison that failed
};

struct ParetoOptions {
  std::vector<Objective> objectives;
  Constraints where, subject_to;  // empty: none
};

struct ParetoResult {
  std::vector<Objective> objectives;    // resolved
  Constraints where, subject_to;        // checked against the table
  std::size_t rows = 0;                 // in the table
  std::vector<std::size_t> candidates;  // rows, in table order
  std::vector<std::size_t> front;       // rows, sorted by the objectives (minimized sense, first objective first)
  std::size_t knee = 0;                 // an index into front (meaningless when front is empty)
  std::vector<std::size_t> dominated;   // candidate rows not on the front, in table order
  std::vector<RejectedRow> rejected;    // in table order

  std::size_t count(Rejection r) const;
  // How many rows each comparison of where or subject_to rejected (as the first failing one).
  std::vector<std::size_t> count_by_comparison(Rejection r) const;
  // "of 40 rows: 10 not ok, 30 removed by --where ..." (for the message of an empty front).
  std::string rejection_summary() const;
};

// Resolves the objectives and checks the constraints against t, then filters
// and computes the front and its knee. TableErrors as resolve_objectives and
// check_columns. An empty front is not an error here.
ParetoResult pareto_front(const ResultTable& t, ParetoOptions options);

// The parameter columns of a sweep table: those between "point" and "case"
// (the swept key paths; scenario/sweep_spec.hpp); none if either is missing.
std::vector<std::string> parameter_columns(const ResultTable& t);

}  // namespace adrc::studies
