// The figures and data of `adrc analyze --out DIR`: for
// each loop kind of the analysis (continuous, and sampled when the scenario
// has [sampling] Ts), one CSV of the frequency responses per Gamma case and
// three PNGs with one curve per case, rendered by gnuplot (pngcairo):
//   bode_<kind>.png         |L| [dB] and phase [deg] of the loop broken at the
//                           plant input (loop-at-a-time l_i for several
//                           inputs, one panel pair each), gain and phase
//                           margins marked;
//   nyquist_<kind>.png      L in the complex plane around -1, the unit circle
//                           and the disk each case's disk margin keeps L out of;
//   sensitivity_<kind>.png  |S| and |T| [dB] at the plant input (singular
//                           values for several inputs), Ms and Mt marked.
// The CSVs hold magnitudes as plain ratios (not dB) so that they can be
// compared with the analysis' numbers; the figures convert.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "adrc/design/loop_analysis.hpp"
#include "adrc/report/loop_report.hpp"
#include "adrc/scenario/scenario.hpp"
#include "adrc/report/staged_dir.hpp"

namespace adrc::report {

// "continuous" or "sampled".
std::string loop_kind(const design::LoopAnalysis& a);

// The frequency range of a loop's figures [rad/s]: up to the end of the
// analysis' grid (the Nyquist frequency pi/Ts of a sampled loop), from two
// decades below its slowest mode, leaving out poles at the origin (the ESO's
// integrator, numerically at 1e-9 or so, stretches the analysis grid over ten
// more decades); at least three decades, and a decade below every gain crossover.
struct FrequencyRange {
  double lo = 0, hi = 0;
};
FrequencyRange figure_range(const design::LoopAnalysis& a);
// The smallest range holding both.
FrequencyRange merge(FrequencyRange a, FrequencyRange b);

// The frequencies of the CSVs and figures [rad/s], increasing: `points`
// log-spaced ones spanning the range, the analysis grid's dense clusters
// around lightly damped modes, and every frequency a figure marks (each
// input's gain and phase crossovers and disk-margin frequency, the Ms and Mt
// peaks), so that the curves pass exactly through the marked points.
std::vector<double> figure_grid(const design::LoopAnalysis& a, FrequencyRange range, std::size_t points = 600);

// The CSV of one loop on figure_grid(a, range), %.10g. The header names each
// column with its unit ([1]: a ratio; |noise->u| in units of u per unit of y,
// |d->y| of y per unit of d):
//   w [rad/s]
//   one input:  |L| [1], phase L [deg], Re L [1], Im L [1]
//   m inputs:   sigma_max L [1], sigma_min L [1], then for each input i
//               |l_i| [1], phase l_i [deg], Re l_i [1], Im l_i [1] with
//               l_i = 1/[S]_ii - 1 (the loop broken at input i, the others closed)
//   then S, T (at the plant input), S_o, T_o (at the measured z), noise->u,
//   d->y: "|S| [1]" for a 1 x 1 block, else "sigma_max S [1]", "sigma_min S [1]".
// The phase is unwrapped (no 360-degree jumps) and lies in (-360, 0] at the
// gain crossover of the summary phase margin, which is then measured from -180.
std::string loop_csv(const design::LoopAnalysis& a, FrequencyRange range);

// The same columns at full precision (the web tuner's Bode plot, src/web/);
// bode: only w, the magnitudes and the phases of the loop (L, and l_i for
// several inputs).
struct LoopColumn {
  std::string name;
  std::vector<double> v;
};
std::vector<LoopColumn> loop_columns(const design::LoopAnalysis& a, FrequencyRange range, bool bode = false);

// Where write_loop_figures puts a case's CSV: "<slug of the case>_<kind>.csv".
std::string loop_csv_path(const std::string& case_name, const design::LoopAnalysis& a);

// Writes into dir (staged; the caller commits) the CSVs of every case and
// loop kind (on the merged range of the kind's cases, so that every curve of
// a figure spans its axis), the three PNGs of each kind and loop_figures.gp, which
// re-renders them from the CSVs when run in the folder. Returns the files
// written. Throws OutputError if gnuplot is missing or fails.
std::vector<std::string> write_loop_figures(const StagedDir& dir, const scenario::Scenario& s,
                                            const std::vector<studies::CaseAnalysis>& cases);

}  // namespace adrc::report
