// `adrc robust`: a Monte Carlo of one controller over plant uncertainty
// (docs/robustness.md). The controller of every Gamma case is designed once,
// from the scenario as written (the nominal plant); sample i of the
// [uncertainty] table (scenario/uncertainty_spec.hpp, studies/sampler.hpp) then
// sets the sampled numbers in the text, and the sample's scenario supplies
// the true plant, the disturbances, the noise and the run. Each sample is
// analysed (the fixed controller on the sample's true plant, linear:
// scenario/true_model.hpp) and simulated (on the true plant itself), as a sweep
// point is (studies/sweep.hpp): the table has the sweep's columns, with
// "sample" first, then each sampled path, and stable_continuous after
// stable. The table is in sample order, the same for any number of threads
// or shards (sample i is a pure function of the seed, N and i).
//
// What a sample may change: the plant ([plant] numbers reach the true plant
// unless [simulation.plant] overrides them, which is then an error naming the
// key to sample instead), [simulation] (the true plant, disturbances, noise,
// x0, ...). Not the controller: [lq], [observer], [compensator], [limits] and
// [sampling] are refused (vary them with `adrc sweep`).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "adrc/design/sense.hpp"
#include "adrc/scenario/uncertainty_spec.hpp"
#include "adrc/studies/result_table.hpp"
#include "adrc/studies/kernel.hpp"
#include "adrc/studies/points.hpp"

namespace adrc::studies {

// The scenario's [uncertainty] table with the command line's overrides (0 or
// empty: the file's). A ScenarioError when there is neither a table nor a
// parameter.
struct RobustOverrides {
  std::size_t samples = 0;
  std::string method;  // "random" | "lhs" | "sobol"
  bool seed_given = false;
  std::uint64_t seed = 0;
};
// The overrides among the robust kernel's parameters (samples, method, seed).
RobustOverrides robust_overrides(const StudyArgs& args);
scenario::UncertaintySpec robust_spec(std::string_view scenario_text, const std::string& source,
                                const RobustOverrides& overrides = {});

// The samples of the spec as run_points takes them: the checks below, the
// designs of every case, the table's meta (uncertainty, method, seed).
PointSet robust_points(std::string_view scenario_text, const std::string& source, const scenario::UncertaintySpec& spec);

// The meta a robust table carries of its spec: uncertainty, method, seed.
nlohmann::ordered_json robust_meta(const scenario::UncertaintySpec& spec);

// A TableError naming the field unless t (read from table_source) holds
// samples of this spec: the same uncertainty, method, seed and sample count.
void check_robust_table(const ResultTable& t, const scenario::UncertaintySpec& spec, const std::string& table_source);

// The samples [options.first, options.last) of the spec. Errors before
// anything runs: the scenario's, the spec's (a ScenarioError naming the
// parameter), a sampled key of the controller, a design that fails.
ResultTable run_robust(std::string_view scenario_text, const std::string& source, const scenario::UncertaintySpec& spec,
                       const StudyOptions& options = {});

// How a column's worst sample is chosen: its largest value (lower is
// better: IAE, Ms, ...), its smallest (higher is better: margins, stable),
// its largest magnitude (a signed error), or none (frequencies, counts).
// By its name before any "[i]": the descriptor tables' (design::kLoopOutputs,
// sim::kMetrics), higher for stable_continuous, none for steps, and lower
// for anything else (a sampled parameter).
using Sense = design::Sense;
struct ColumnTraits {
  Sense better = Sense::lower;
  bool summary = false;  // shown by default in the report and the figures
};
ColumnTraits column_traits(const std::string& column);
Sense sense_of(const std::string& column);  // column_traits(column).better

// The statistics of one numeric column over one group's rows where it is
// known (NaN rows left out; +-inf kept): the mean, the 5/50/95 percentiles
// (linear between order statistics, as numpy.percentile), the worst by
// sense_of and the sample that attains it (the first, on a tie).
struct ColumnStats {
  std::string column;
  std::size_t n = 0;
  double mean = 0, p5 = 0, p50 = 0, p95 = 0, worst = 0;
  double worst_sample = -1;  // -1: no worst (Sense::none or n = 0)
  // Spearman's rank correlation with each sampled parameter (average ranks
  // for ties; NaN when a side is constant), in the parameters' order.
  std::vector<double> rank_correlation;
};

// One Gamma case under one disturbance case: the probabilities of failure
// and every numeric column's statistics.
struct RobustGroup {
  std::string case_name, disturbance;
  std::size_t samples = 0;
  std::size_t invalid = 0;   // samples whose scenario was refused (status "invalid")
  std::size_t analysed = 0;  // with the loop columns
  bool sampled = false;      // the analysed loop is the sampled one (spectral_radius known)
  double p_unstable = 0;     // unstable analysed loop (sampled when the controller is) / analysed
  double p_unstable_continuous = 0;  // unstable continuous-time loop / analysed
  std::size_t simulated = 0;  // runs attempted
  double p_diverged = 0;      // runs that failed (diverged, a non-finite state) / simulated
  double p_saturated = 0;     // finished runs with saturated_fraction > 0 / simulated
  std::vector<ColumnStats> columns;  // the loop and metric columns, in the table's order
};

struct RobustSummary {
  std::vector<std::string> parameters;  // the sampled paths
  std::vector<RobustGroup> groups;      // in the table's order of (case, disturbance)
};

// From a robust table (run_robust's, or merged shards read back). A TableError
// if it is not one (no "sample" column, no status).
RobustSummary summarize(const ResultTable& table);

}  // namespace adrc::studies
