// The loop analysis's outputs (loop_analysis.hpp), each described once, as
// sim::kMetrics describes the simulation's: its name (the key of
// `adrc analyze --json`, the column of the sweep and robust tables, the
// attribute in Python, the page's column), unit, which way is better, and how
// to get it from a LoopAnalysis. Adding an output is one entry here (and its
// field in LoopAnalysis); the tables, the reports, robust's senses and
// defaults, Python and the web page follow.
#pragma once

#include <cstddef>
#include <limits>
#include <string_view>

#include "adrc/design/loop_analysis.hpp"
#include "adrc/design/sense.hpp"

namespace adrc::design {

enum class LoopOutputOf {
  loop,   // one value for the loop
  input,  // one per plant input: the loop-at-a-time margins (LoopAnalysis::input)
};

struct LoopOutputInfo {
  std::string_view name;
  std::string_view label;  // the text reports' head
  std::string_view unit;
  std::string_view description;
  LoopOutputOf of;
  Sense better;
  bool summary;  // shown by default in adrc robust's report and figures
  bool flag;          // a 0/1 verdict (true/false in JSON)
  bool sampled_only;  // only a sampled loop has it (NaN in the tables, no JSON key otherwise)
  // The value of channel i (an input for LoopOutputOf::input, else 0); NaN
  // where the loop has none (spectral_radius of a continuous loop).
  double (*value)(const LoopAnalysis&, std::size_t i);
  // For a peak gain: the frequency where it is reached [rad/s] (the JSON's
  // {"value", "frequency"} object); nullptr for a plain number.
  double (*frequency)(const LoopAnalysis&, std::size_t i);
};

namespace loop_output_fn {
using A = LoopAnalysis;
using I = std::size_t;
inline double nan() { return std::numeric_limits<double>::quiet_NaN(); }
inline double stable(const A& a, I) { return a.stable ? 1.0 : 0.0; }
inline double slowest_rate(const A& a, I) { return a.slowest_rate; }
inline double spectral_radius(const A& a, I) { return a.sampled ? a.spectral_radius : nan(); }
inline double gain_margin(const A& a, I i) { return a.input.at(i).gain_margin; }
inline double gm_frequency(const A& a, I i) { return a.input.at(i).gm_frequency; }
inline double phase_margin(const A& a, I i) { return a.input.at(i).phase_margin; }
inline double pm_frequency(const A& a, I i) { return a.input.at(i).pm_frequency; }
inline double delay_margin(const A& a, I i) { return a.input.at(i).delay_margin; }
inline double disk_margin(const A& a, I) { return a.disk_margin; }
inline double Ms(const A& a, I) { return a.Ms.value; }
inline double Ms_w(const A& a, I) { return a.Ms.frequency; }
inline double Mt(const A& a, I) { return a.Mt.value; }
inline double Mt_w(const A& a, I) { return a.Mt.frequency; }
inline double Ms_output(const A& a, I) { return a.Ms_output.value; }
inline double Ms_output_w(const A& a, I) { return a.Ms_output.frequency; }
inline double Mt_output(const A& a, I) { return a.Mt_output.value; }
inline double Mt_output_w(const A& a, I) { return a.Mt_output.frequency; }
inline double noise_to_u(const A& a, I) { return a.noise_to_u.value; }
inline double noise_to_u_w(const A& a, I) { return a.noise_to_u.frequency; }
inline double noise_to_u_h2(const A& a, I) { return a.noise_to_u_h2; }
inline double disturbance_dc(const A& a, I) { return a.disturbance_dc; }
inline double disturbance_peak(const A& a, I) { return a.disturbance_peak.value; }
inline double disturbance_peak_w(const A& a, I) { return a.disturbance_peak.frequency; }
inline double bandwidth(const A& a, I) { return a.bandwidth; }
}  // namespace loop_output_fn

// In the order of the tables' columns; the per-input entries are consecutive
// (the tables repeat that group once per input, loop_output_columns).
inline constexpr LoopOutputInfo kLoopOutputs[] = {
    {"stable", "stable", "", "1 if every closed-loop pole is inside the stability region", LoopOutputOf::loop,
     Sense::higher, false, true, false, &loop_output_fn::stable, nullptr},
    {"slowest_rate", "slowest", "1/s", "the slowest mode's rate: max Re(s), or ln(spectral radius)/Ts",
     LoopOutputOf::loop, Sense::lower, false, false, false, &loop_output_fn::slowest_rate, nullptr},
    {"spectral_radius", "rho", "", "the sampled loop's largest |z| (NaN for a continuous loop)", LoopOutputOf::loop,
     Sense::lower, false, false, true, &loop_output_fn::spectral_radius, nullptr},
    {"gain_margin", "GM", "", "loop-at-a-time gain margin at the plant input (a ratio)", LoopOutputOf::input,
     Sense::higher, true, false, false, &loop_output_fn::gain_margin, nullptr},
    {"gm_frequency", "GM w", "rad/s", "where the gain margin is taken", LoopOutputOf::input, Sense::none, false, false, false, &loop_output_fn::gm_frequency, nullptr},
    {"phase_margin", "PM", "deg", "loop-at-a-time phase margin at the plant input", LoopOutputOf::input,
     Sense::higher, true, false, false, &loop_output_fn::phase_margin, nullptr},
    {"pm_frequency", "PM w", "rad/s", "where the phase margin is taken", LoopOutputOf::input, Sense::none, false, false, false, &loop_output_fn::pm_frequency, nullptr},
    {"delay_margin", "DM", "s", "loop-at-a-time delay margin at the plant input", LoopOutputOf::input,
     Sense::higher, true, false, false, &loop_output_fn::delay_margin, nullptr},
    {"disk_margin", "disk", "", "multiloop symmetric disk margin at the plant input, 1/||S_i - I/2||_inf",
     LoopOutputOf::loop, Sense::higher, true, false, false, &loop_output_fn::disk_margin, nullptr},
    {"Ms", "Ms", "", "||S_i||_inf at the plant input", LoopOutputOf::loop, Sense::lower, true, false, false, &loop_output_fn::Ms, &loop_output_fn::Ms_w},
    {"Mt", "Mt", "", "||T_i||_inf at the plant input", LoopOutputOf::loop, Sense::lower, false, false, false, &loop_output_fn::Mt, &loop_output_fn::Mt_w},
    {"Ms_output", "Ms out", "", "||S_o||_inf at the output", LoopOutputOf::loop, Sense::lower, false, false, false, &loop_output_fn::Ms_output, &loop_output_fn::Ms_output_w},
    {"Mt_output", "Mt out", "", "||T_o||_inf at the output", LoopOutputOf::loop, Sense::lower, false, false, false, &loop_output_fn::Mt_output, &loop_output_fn::Mt_output_w},
    {"noise_to_u", "n->u", "[u]/[y]", "||y noise -> u||_inf", LoopOutputOf::loop, Sense::lower, false, false, false, &loop_output_fn::noise_to_u, &loop_output_fn::noise_to_u_w},
    {"noise_to_u_h2", "n->u H2", "[u]/[y]", "the H2 norm of y noise -> u (inf for a continuous K with feedthrough)",
     LoopOutputOf::loop, Sense::lower, false, false, false, &loop_output_fn::noise_to_u_h2, nullptr},
    {"disturbance_dc", "d->y DC", "[y]/[d]", "largest singular value of d -> y at w = 0", LoopOutputOf::loop,
     Sense::lower, false, false, false, &loop_output_fn::disturbance_dc, nullptr},
    {"disturbance_peak", "d->y", "[y]/[d]", "||d -> y||_inf", LoopOutputOf::loop, Sense::lower, false, false, false, &loop_output_fn::disturbance_peak, &loop_output_fn::disturbance_peak_w},
    {"bandwidth", "bw", "rad/s", "first frequency where v -> y drops below its DC gain / sqrt(2)",
     LoopOutputOf::loop, Sense::none, false, false, false, &loop_output_fn::bandwidth, nullptr},
};
inline constexpr std::size_t kLoopOutputCount = sizeof(kLoopOutputs) / sizeof(kLoopOutputs[0]);

// The entry of a name (nullptr if none).
constexpr const LoopOutputInfo* loop_output(std::string_view name) {
  for (const LoopOutputInfo& o : kLoopOutputs)
    if (o.name == name) return &o;
  return nullptr;
}

// The tables' loop columns for a loop with `inputs` plant inputs, in order:
// f(info, channel) for each, the per-input group repeated per input (the
// tables name those "gain_margin[1]", plain for one input).
template <class F>
void loop_output_columns(std::size_t inputs, F&& f) {
  for (std::size_t k = 0; k < kLoopOutputCount;) {
    if (kLoopOutputs[k].of == LoopOutputOf::loop) {
      f(kLoopOutputs[k], std::size_t{0});
      ++k;
      continue;
    }
    std::size_t end = k;
    while (end < kLoopOutputCount && kLoopOutputs[end].of == LoopOutputOf::input) ++end;
    for (std::size_t i = 0; i < inputs; ++i)
      for (std::size_t j = k; j < end; ++j) f(kLoopOutputs[j], i);
    k = end;
  }
}

}  // namespace adrc::design
