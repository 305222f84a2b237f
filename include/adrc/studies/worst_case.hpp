// `adrc robust --worst-case COLUMN`: the plant of the uncertainty box that
// makes one column of the robust table worst (studies/robust.hpp's sense_of:
// the largest IAE, the smallest disk margin, ...) for one Gamma case under one
// disturbance case, compared with the worst Monte Carlo sample.
//
// The search runs in the unit cube of the samples (sampler.hpp): a point u
// maps to the parameters through each distribution's inverse CDF, so the box
// is each distribution's support: [lo, hi] of uniform and log-uniform,
// nominal (1 +- r) of relative, the values' range of a discrete list (each u
// picks a value), and for a normal its truncation, but at most mean +- 3 std
// on an untruncated side. Two phases of NLopt (Debian libnlopt-dev), as
// `adrc tune`: NLOPT_GN_ORIG_DIRECT_L over the box, then NLOPT_LN_BOBYQA from
// the worse of its best point and the worst Monte Carlo sample. A point whose
// scenario is refused is undefined for DIRECT. A point whose loop is
// unstable, or whose run diverges, is the worst there is: the search stops
// there and reports it.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "adrc/scenario/uncertainty_spec.hpp"
#include "adrc/studies/result_table.hpp"
#include "adrc/studies/robust.hpp"

namespace adrc::studies {

struct WorstCaseOptions {
  std::string column;                  // a numeric column of the robust table (lookup_column)
  std::string case_name, disturbance;  // one each ("": the only one)
  bool analysis = true, simulation = true;
  std::size_t global_evaluations = 0;  // 0: 40 per parameter, at least 60
  std::size_t local_evaluations = 0;   // 0: 30 per parameter, at least 40
};

struct WorstCaseResult {
  std::string column, case_name, disturbance;
  Sense sense = Sense::lower;
  std::vector<double> unit, x;  // the worst point: in the unit cube, and the parameters
  double value = 0;             // the column there (NaN if the point failed)
  std::string status = "ok";    // "unstable" or "simulation" when the worst point breaks the loop
  std::string reason;
  ResultTable row;              // its row of the robust table
  std::size_t evaluations = 0, global_evaluations = 0, local_evaluations = 0, failed_evaluations = 0;
  std::string global_stop, local_stop;  // NLopt's result codes
  // The Monte Carlo's worst sample of the same column, case and disturbance
  // (mc_sample < 0: none given), and by how much the search's is worse:
  // value - mc_worst in the column's bad direction (>= 0 when the search
  // found a worse plant), and that relative to |mc_worst|.
  double mc_sample = -1, mc_worst = 0, worse_by = 0, worse_by_relative = 0;
};

// Errors before anything runs: the scenario's, the spec's, the column (a
// TableError naming it and listing the numeric columns), a column with no
// worst direction (frequencies, counts), several cases or disturbances
// without a choice. mc_table: the Monte Carlo's table (the same scenario and
// spec), or empty: its worst sample seeds the local phase and is compared.
WorstCaseResult worst_case(std::string_view scenario_text, const std::string& source, const scenario::UncertaintySpec& spec,
                           const WorstCaseOptions& options, const ResultTable* mc_table = nullptr);

// The same errors, from one run of the box's centre: `adrc robust` checks its
// --worst-case options before the Monte Carlo.
void check_worst_case(std::string_view scenario_text, const std::string& source, const scenario::UncertaintySpec& spec,
                      const WorstCaseOptions& options);

}  // namespace adrc::studies
