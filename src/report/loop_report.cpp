#include "adrc/report/loop_report.hpp"

#include <cmath>
#include <sstream>

#include "adrc/design/loop_outputs.hpp"
#include "adrc/design/text.hpp"
#include "adrc/report/design_report.hpp"
#include "adrc/sim/error.hpp"
#include "adrc/sim/state_reference.hpp"

namespace adrc::report {
namespace {

using json = nlohmann::ordered_json;
using design::LoopAnalysis;
using design::StabilityMargins;

json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
json numbers(const std::vector<double>& v) {
  json a = json::array();
  for (double x : v) a.push_back(number(x));
  return a;
}

json margins_json(const StabilityMargins& m) {
  return json{{"gain_margin", number(m.gain_margin)},
              {"gain_margin_dB", number(20 * std::log10(m.gain_margin))},
              {"gm_frequency", number(m.gm_frequency)},
              {"phase_margin", number(m.phase_margin)},
              {"pm_frequency", number(m.pm_frequency)},
              {"delay_margin", number(m.delay_margin)},
              {"dm_frequency", number(m.dm_frequency)},
              {"disk_margin", number(m.disk_margin)},
              {"disk_gain_margin", number(m.disk_gain_margin)},
              {"disk_phase_margin", number(m.disk_phase_margin)},
              {"disk_frequency", number(m.disk_frequency)},
              {"all", json{{"gain_margins", numbers(m.gain_margins)},
                           {"gm_frequencies", numbers(m.gm_frequencies)},
                           {"phase_margins", numbers(m.phase_margins)},
                           {"pm_frequencies", numbers(m.pm_frequencies)},
                           {"delay_margins", numbers(m.delay_margins)}}}};
}

json loop_json(const LoopAnalysis& a) {
  json j;
  j["sampled"] = a.sampled;
  if (a.sampled) {
    j["Ts"] = a.Ts;
    j["one_sample_delay"] = a.one_sample_delay;
    j["input_delay"] = a.input_delay;
  }
  // The loop's outputs by their descriptors (design/loop_outputs.hpp), the
  // per-input group as input_margins (with the output's) where it stands.
  bool margins = false;
  for (const design::LoopOutputInfo& o : design::kLoopOutputs) {
    if (o.sampled_only && !a.sampled) continue;
    if (o.of == design::LoopOutputOf::input) {
      if (margins) continue;
      margins = true;
      json in = json::array(), out = json::array();
      for (const auto& m : a.input) in.push_back(margins_json(m));
      for (const auto& m : a.output) out.push_back(margins_json(m));
      j["input_margins"] = in;
      j["output_margins"] = out;
      continue;
    }
    const std::string key(o.name);
    if (o.flag)
      j[key] = o.value(a, 0) != 0;
    else if (o.frequency)
      j[key] = json{{"value", number(o.value(a, 0))}, {"frequency", number(o.frequency(a, 0))}};
    else
      j[key] = number(o.value(a, 0));
  }
  json poles = json::array();
  const design::ComplexVector p = a.sampled ? text::sorted_sampled_poles(a.poles) : text::sorted_continuous_poles(a.poles);
  for (Eigen::Index i = 0; i < p.size(); ++i) poles.push_back(json::array({p[i].real(), p[i].imag()}));
  j["poles"] = poles;
  return j;
}

void margins_text(std::ostringstream& o, const char* where, std::size_t i, const StabilityMargins& m) {
  o << "    " << where << " " << i << ": GM " << text::or_dash(20 * std::log10(m.gain_margin)) << " dB at "
    << text::or_dash(m.gm_frequency) << " rad/s, PM " << text::or_dash(m.phase_margin) << " deg at " << text::or_dash(m.pm_frequency)
    << " rad/s, DM " << text::or_dash(m.delay_margin) << " s; disk margin " << text::or_dash(m.disk_margin) << " (gain x"
    << text::or_dash(m.disk_gain_margin) << ", phase +-" << text::or_dash(m.disk_phase_margin) << " deg)\n";
}

void loop_text(std::ostringstream& o, const LoopAnalysis& a) {
  o << "  " << (a.sampled ? "sampled, Ts = " + text::or_dash(a.Ts) + " s" + (a.one_sample_delay ? ", one sample of delay" : "") +
                              (a.input_delay > 0 ? ", input delay " + text::or_dash(a.input_delay) + " s" : "")
                          : std::string("continuous"))
    << ": " << (a.stable ? "stable" : "UNSTABLE") << ", slowest mode " << text::or_dash(a.slowest_rate) << " 1/s";
  if (a.sampled) o << ", spectral radius " << text::or_dash(a.spectral_radius);
  o << "\n";
  for (std::size_t i = 0; i < a.input.size(); ++i) margins_text(o, "input", i, a.input[i]);
  for (std::size_t i = 0; i < a.output.size(); ++i) margins_text(o, "output", i, a.output[i]);
  o << "    Ms " << text::or_dash(a.Ms.value) << " at " << text::or_dash(a.Ms.frequency) << " rad/s, Mt " << text::or_dash(a.Mt.value)
    << " at " << text::or_dash(a.Mt.frequency) << " rad/s (plant input); multiloop disk margin " << text::or_dash(a.disk_margin)
    << "\n";
  o << "    noise -> u: " << text::or_dash(a.noise_to_u.value) << " peak at " << text::or_dash(a.noise_to_u.frequency)
    << " rad/s, H2 " << text::or_dash(a.noise_to_u_h2) << "; d -> y: DC " << text::or_dash(a.disturbance_dc) << ", peak "
    << text::or_dash(a.disturbance_peak.value) << " at " << text::or_dash(a.disturbance_peak.frequency) << " rad/s; bandwidth "
    << text::or_dash(a.bandwidth) << " rad/s\n";
}

}  // namespace

std::string analysis_text(const scenario::Scenario& s, const std::vector<studies::CaseAnalysis>& cases) {
  std::ostringstream o;
  o << s.name << ": loop analysis of the design model (linear, no saturation); margins loop-at-a-time\n";
  for (const studies::CaseAnalysis& c : cases) {
    o << "Gamma case \"" << c.name << "\"\n";
    loop_text(o, c.continuous);
    if (c.sampled) loop_text(o, *c.sampled);
  }
  return o.str();
}

json analysis_json(const scenario::Scenario& s, const std::vector<studies::CaseAnalysis>& cases) {
  json j;
  j["adrc_version"] = ADRC_VERSION;
  j["scenario"] = s.name;
  json arr = json::array();
  for (const studies::CaseAnalysis& c : cases) {
    json e;
    e["name"] = c.name;
    e["continuous"] = loop_json(c.continuous);
    if (c.sampled) e["sampled"] = loop_json(*c.sampled);
    arr.push_back(e);
  }
  j["cases"] = arr;
  return j;
}

}  // namespace adrc::report
