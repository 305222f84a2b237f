// The metric table: every metric a simulation reports is one entry here, with
// its name, unit, how it is computed and what it is taken of. The simulator
// integrates and accumulates the entries (metric_block.hpp); the report's
// tables, the JSON, the scenario's [reference] keys and Python read the same
// table. Adding a metric is one entry (and, for a new method, its case in
// metric_block.hpp).
//
// The error is e = y - v, the true, noise-free output against the reference
// (v = 0: the paper's regulation). The step metrics describe the last
// setpoint change of each output (ReferenceSignal::last_change, at t_c):
// from y(t_c) to the final setpoint v(T), in the manner of MATLAB's stepinfo
// (10-90% rise, overshoot in % of the change, a 2% settling band of the
// change); they are NaN when v does not settle (a sine, an endless ramp) or
// the change is zero. Under regulation the change is from y(0) to 0. Integrals use the integrator's own stages (RK4's weights,
// or extra ODE states under dopri5); maxima and settling are taken at the grid
// points (every step, not decimated).
#pragma once

#include <cmath>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "adrc/design/sense.hpp"

namespace adrc::sim {

enum class MetricOf {
  output,  // one value per output error e_i
  input,   // one value per applied input u_j
  run,     // one value for the run
};

enum class MetricMethod {
  integral,       // int_0^T integrand(t, v) dt, v = e_i or u_j
  time_fraction,  // (1/T) int_0^T [any input saturated] dt
  grid_max,       // max over the grid points of |v|
  settling_time,  // earliest grid time after which |e| stays within the band; T if |e(T)| is outside it
  settled,        // 1 if |e(T)| is within the band, else 0
  settle_band,    // the band used: SettleBand::absolute, or relative * peak |e|
  rise_time,      // 10% to 90% of the last setpoint change, crossings interpolated linearly
  overshoot,      // max over t >= t_c of (y - v(T)) / change, >= 0
  setpoint_settling,  // time after t_c when |y - v(T)| last entered the band of the change (T - t_c if outside at T)
  final_error,    // e(T) = y(T) - v(T)
  input_fault_time,  // time the sampled controller's last status had kInputFault (faults injected only)
  state_fault_time,  // the same for kStateFault
  recovery_time,  // after the last fault window ends: when |e| last entered the settling band
};

enum class MetricFormat { sci, seconds, percent, flag };

struct MetricInfo {
  std::string_view name;         // the key in JSON, [reference], Python
  std::string_view label;        // the column head of the text tables
  std::string_view unit;         // [e], [u]: the output's and the input's units
  std::string_view description;
  MetricOf of;
  MetricMethod method;
  double (*integrand)(double t, double v);  // integral only
  MetricFormat format;
  design::Sense better = design::Sense::lower;  // which way is better (robust's worst sample)
  bool summary = false;                         // shown by default in adrc robust's report
};

namespace metric_fn {
inline double abs(double, double v) { return std::abs(v); }
inline double square(double, double v) { return v * v; }
inline double time_abs(double t, double v) { return t * std::abs(v); }
}  // namespace metric_fn

inline constexpr MetricInfo kMetrics[] = {
    {"iae", "IAE", "[e] s", "integral of |e| dt, eq. (19)", MetricOf::output, MetricMethod::integral,
     &metric_fn::abs, MetricFormat::sci, design::Sense::lower, true},
    {"ise", "ISE", "[e]^2 s", "integral of e^2 dt", MetricOf::output, MetricMethod::integral, &metric_fn::square,
     MetricFormat::sci},
    {"itae", "ITAE", "[e] s^2", "integral of t |e| dt", MetricOf::output, MetricMethod::integral,
     &metric_fn::time_abs, MetricFormat::sci},
    {"peak_abs_e", "peak|e|", "[e]", "max |e| over the grid", MetricOf::output, MetricMethod::grid_max, nullptr,
     MetricFormat::sci, design::Sense::lower, true},
    {"settling_time", "settle [s]", "s", "when |e| last entered the settling band (T if outside at T)",
     MetricOf::output, MetricMethod::settling_time, nullptr, MetricFormat::seconds},
    {"settled", "settled", "", "1 if |e(T)| is within the settling band", MetricOf::output, MetricMethod::settled,
     nullptr, MetricFormat::flag, design::Sense::higher},
    {"settle_band", "band", "[e]", "the settling band used", MetricOf::output, MetricMethod::settle_band, nullptr,
     MetricFormat::flag, design::Sense::none},
    {"rise_time", "rise [s]", "s", "10-90% rise time of the last setpoint change", MetricOf::output,
     MetricMethod::rise_time, nullptr, MetricFormat::seconds},
    {"overshoot", "overshoot [%]", "", "overshoot past the final setpoint, in % of the change", MetricOf::output,
     MetricMethod::overshoot, nullptr, MetricFormat::percent},
    {"setpoint_settling_time", "settle v [s]", "s",
     "time from the last setpoint change until |y - v(T)| stays within the band of the change", MetricOf::output,
     MetricMethod::setpoint_settling, nullptr, MetricFormat::seconds},
    {"steady_state_error", "e(T)", "[e]", "the tracking error y - v at T", MetricOf::output,
     MetricMethod::final_error, nullptr, MetricFormat::sci, design::Sense::magnitude},
    {"int_abs_u", "int|u|", "[u] s", "integral of |u| dt", MetricOf::input, MetricMethod::integral, &metric_fn::abs,
     MetricFormat::sci},
    {"int_u2", "int u^2", "[u]^2 s", "integral of u^2 dt", MetricOf::input, MetricMethod::integral,
     &metric_fn::square, MetricFormat::sci, design::Sense::lower, true},
    {"max_abs_u", "max|u|", "[u]", "max |u| over the grid", MetricOf::input, MetricMethod::grid_max, nullptr,
     MetricFormat::sci, design::Sense::lower, true},
    {"saturated_fraction", "sat [%]", "", "fraction of the time with an input at its limit", MetricOf::run,
     MetricMethod::time_fraction, nullptr, MetricFormat::percent, design::Sense::lower, true},
    // Faults ([[simulation.fault]], fault.hpp); NaN for a run without faults.
    {"input_fault_time", "in-fault [s]", "s", "time the controller held u on a bad measurement (kInputFault)",
     MetricOf::run, MetricMethod::input_fault_time, nullptr, MetricFormat::seconds},
    {"state_fault_time", "st-fault [s]", "s", "time the controller held u on a non-finite update (kStateFault)",
     MetricOf::run, MetricMethod::state_fault_time, nullptr, MetricFormat::seconds},
    {"recovery_time", "recover [s]", "s",
     "time from the end of the last fault until |e| stays within the settling band (T - end if outside at T)",
     MetricOf::output, MetricMethod::recovery_time, nullptr, MetricFormat::seconds},
};
inline constexpr std::size_t kMetricCount = sizeof(kMetrics) / sizeof(kMetrics[0]);

// The index of a metric by name (kMetricCount if none).
constexpr std::size_t metric_index(std::string_view name) {
  for (std::size_t k = 0; k < kMetricCount; ++k)
    if (kMetrics[k].name == name) return k;
  return kMetricCount;
}

// Throws std::invalid_argument naming the metric and listing the table.
const MetricInfo& metric_info(std::string_view name);

// "iae, ise, ..." in table order.
std::string metric_name_list();

// The values of one run: value[k] belongs to kMetrics[k], one entry per
// output, per input, or one (MetricOf).
struct Metrics {
  std::vector<std::vector<double>> value = std::vector<std::vector<double>>(kMetricCount);
  std::size_t steps = 0;  // grid steps taken

  // By name; throws std::invalid_argument naming the metric and listing the table.
  const std::vector<double>& operator[](std::string_view name) const;
  std::vector<double>& operator[](std::string_view name);
};

}  // namespace adrc::sim
