// `adrc sweep`: one scenario run at every point of a sweep (scenario/sweep_spec.hpp).
// Each point is a pure function of (scenario text, spec, point index): the
// text with the point's numbers set (scenario/scenario_paths.hpp), parsed, designed,
// analysed (design/loop_analysis.hpp) and simulated under each disturbance
// case. Points run on a pool of threads; the table is in point order, so it
// is the same whatever the number of threads.
//
// Rows: one per (point, Gamma case, disturbance case), point-major, cases and
// disturbances in the file's order (one row per case without [simulation]).
// Columns, in this order (docs/sweeps.md):
//   point                  the point's index
//   <key> ...              the value of each axis, named by its path
//   case, disturbance      the Gamma case and the disturbance case
//   status, reason         "ok", or why the row failed (below), and the message
//   loop columns           of the loop the simulation runs (sampled when the
//                          design has Ts, unless [simulation] says continuous):
//                          stable, slowest_rate, spectral_radius, gain_margin,
//                          gm_frequency, phase_margin, pm_frequency,
//                          delay_margin, disk_margin, Ms, Mt, Ms_output,
//                          Mt_output, noise_to_u, noise_to_u_h2,
//                          disturbance_dc, disturbance_peak, bandwidth
//                          (margins at the plant input; per input j as
//                          gain_margin[j] ... when there are several;
//                          disk_margin is the multiloop one)
//   metric columns         the simulator's metric table (sim/metrics.hpp):
//                          iae, ..., per output i as iae[i] when there are
//                          several (inputs likewise), and steps
//
// status: "ok"; "invalid" (the point's scenario is refused: a Gamma that is
// not PSD, a negative R ...); "design" (the design layer refused the case);
// "analysis" (the loop analysis failed); "unstable" (the analysed loop is
// unstable; it is still simulated); "simulation" (the run failed: diverged, a
// non-finite state). A failed stage leaves its columns and the later ones
// missing.
#pragma once

#include <string>
#include <string_view>

#include "adrc/scenario/sweep_spec.hpp"
#include "adrc/studies/options.hpp"
#include "adrc/studies/points.hpp"
#include "adrc/studies/result_table.hpp"

namespace adrc::studies {

// The sweep of a scenario's text. The base scenario is parsed first, and the
// spec's keys, case_name and disturbance are checked against it: any error
// there is an scenario::ScenarioError (nothing runs). The table's meta holds the
// scenario's name and source, the axes, the combination and the point range.
ResultTable run_sweep(std::string_view scenario_text, const std::string& source, const scenario::SweepSpec& spec,
                      const StudyOptions& options = {});

}  // namespace adrc::studies
