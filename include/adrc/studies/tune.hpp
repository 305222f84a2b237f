// `adrc tune`: the scenario's numbers (named by path, scenario/scenario_paths.hpp)
// that minimize one column of the sweep table (studies/sweep.hpp) subject to
// constraints on the others (studies/constraints.hpp), within a box.
//
// Each evaluation is one sweep point: the scenario with x set, designed,
// analysed and simulated, giving one row (so the Gamma case and the
// disturbance case must be one each: --case and --disturbance when the file
// has several). Two phases, NLopt (Debian libnlopt-dev):
//   global  NLOPT_GN_ORIG_DIRECT_L, Gablonsky's locally biased DIRECT, which
//           takes the constraints as inequalities g(x) <= 0 and treats a
//           failed point (status not "ok", objective NaN) as undefined;
//   local   from the best feasible point of the global phase, NLOPT_LN_COBYLA
//           with the constraints, or NLOPT_LN_BOBYQA without them.
// Log-scaled variables are optimized in log10. g_i is the comparison's
// violation (constraints.hpp). Evaluations are cached, so a point is never
// run twice; the count reported is of distinct runs, and each phase's budget
// is a hard limit on them. The result is the best feasible point seen in
// either phase, deterministic (both methods are).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "adrc/studies/result_table.hpp"

namespace adrc::studies {

struct TuneVariable {
  std::string key;     // a numeric path of the scenario
  double lo = 0, hi = 0;
  bool log = false;    // search log10 x (lo, hi > 0)
};

// "KEY=LO..HI", "KEY=LO..HI:log" (or ",log"); LO < HI, finite, and > 0 for
// log. A ScenarioError naming the option and the token otherwise.
TuneVariable parse_tune_variable(std::string_view key_equals_range);

struct TuneOptions {
  std::vector<TuneVariable> variables;
  std::string objective;     // a numeric column of the sweep table (case-insensitive when unique)
  bool maximize = false;
  std::string constraints;   // the --subject-to list, or ""
  std::string case_name, disturbance;
  std::size_t global_evaluations = 0;  // 0: 40 per variable, at least 60
  std::size_t local_evaluations = 0;   // 0: 30 per variable, at least 40
  double xtol_rel = 1e-4;              // the local phase's stop, on the (log-)variables
};

struct TuneResult {
  bool feasible = false;        // some evaluated point is ok and satisfies the constraints
  // The best feasible point (values, not log10); when none is feasible, the
  // ok point closest to feasibility (least total violation); empty if no
  // point was ok. objective, row and tuned_toml are those of this point.
  std::vector<double> x;
  std::string objective_column; // the objective's column, as the table names it
  double objective = 0;         // its objective (as the column holds it)
  ResultTable row;              // its row of the sweep table
  std::string tuned_toml;       // the scenario with x set (scenario::set_numeric)
  std::size_t evaluations = 0, global_evaluations = 0, local_evaluations = 0;
  std::size_t failed_evaluations = 0, infeasible_evaluations = 0;
  std::string global_stop, local_stop;  // NLopt's result codes, e.g. "MAXEVAL_REACHED"
  ResultTable history;          // every evaluation's row, in evaluation order
};

// Errors before anything runs (a ScenarioError or TableError): no variable, an
// unknown path or objective or constraint column (naming it), a variable
// given twice, more than one row per point.
TuneResult tune(std::string_view scenario_text, const std::string& source, const TuneOptions& options);

}  // namespace adrc::studies
