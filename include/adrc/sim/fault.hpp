// Faults in the loop ([[simulation.fault]], docs/scenarios.md): what a sensor
// or an actuator does wrong in a time window start <= t < end, for the sampled
// controller.
//
// Sensor faults change the reading the controller is given at a sample t_k
// (the output y, or a measured state of a G-term design), after the noise and
// before the reference is subtracted:
//   nan, inf, -inf   the reading is NaN, +Inf, -Inf (the core flags kInputFault)
//   stuck            the reading is `value`
//   dropout          the reading is the last one delivered before the window
//   spike            `value` is added at the first sample of the window, and
//                    every `every` seconds after it (every = 0: once)
//   drift            a bias value * (t - start) is added (value: a rate, [y]/s)
// Actuator faults change what the plant receives from the held u over every
// grid step whose midpoint lies in the window (the window's edges are grid
// breakpoints):
//   stuck            the plant receives `value`, or, without one, the u held
//                    when the fault began
//   effectiveness    the plant receives value * u, 0 <= value <= 1
//   limit            the plant receives u clipped to [-value, value]
// The controller, its ESO and the metrics keep the controller's own u: the
// difference is a disturbance the ESO has to reject. Faults on one channel
// apply in the order given. FaultInjector keeps the run's state (held
// readings, the next spike) in storage sized when the run starts: nothing
// allocates per sample or per step.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "adrc/sim/error.hpp"

namespace adrc::sim {

enum class FaultKind { nan, inf, neg_inf, stuck, dropout, spike, drift, effectiveness, limit };
enum class FaultOn { output, state, input };  // y[channel], measured x[channel], u[channel]

struct Fault {
  FaultKind kind = FaultKind::nan;
  FaultOn on = FaultOn::output;
  unsigned channel = 0;
  double start = 0;
  double end = std::numeric_limits<double>::infinity();  // never clears
  double value = std::numeric_limits<double>::quiet_NaN();  // the kind's parameter (see above); NaN: none
  double every = 0;  // spike only: the period [s]; 0: one spike
};

inline Fault make_fault(FaultKind kind, FaultOn on, unsigned channel, double start,
                        double end = std::numeric_limits<double>::infinity(),
                        double value = std::numeric_limits<double>::quiet_NaN(), double every = 0) {
  Fault f;
  f.kind = kind;
  f.on = on;
  f.channel = channel;
  f.start = start;
  f.end = end;
  f.value = value;
  f.every = every;
  return f;
}

// "nan", "stuck", ... as the scenario spells them; "y", "x", "u".
inline const char* fault_kind_name(FaultKind k) {
  switch (k) {
    case FaultKind::nan: return "nan";
    case FaultKind::inf: return "inf";
    case FaultKind::neg_inf: return "-inf";
    case FaultKind::stuck: return "stuck";
    case FaultKind::dropout: return "dropout";
    case FaultKind::spike: return "spike";
    case FaultKind::drift: return "drift";
    case FaultKind::effectiveness: return "effectiveness";
    case FaultKind::limit: return "limit";
  }
  return "?";
}
inline const char* fault_on_name(FaultOn o) { return o == FaultOn::output ? "y" : (o == FaultOn::state ? "x" : "u"); }

// Which kinds act on which side.
inline bool sensor_kind(FaultKind k) {
  return k != FaultKind::effectiveness && k != FaultKind::limit;
}
inline bool actuator_kind(FaultKind k) {
  return k == FaultKind::stuck || k == FaultKind::effectiveness || k == FaultKind::limit;
}

// What is wrong with a fault, given the plant's channels (ny outputs, nm
// measured states, nu inputs) and whether the design feeds back a measured
// state: "" if nothing, else the field, its value and what was expected.
inline std::string fault_problem(const Fault& f, unsigned ny, unsigned nm, unsigned nu, bool measured) {
  const bool on_u = f.on == FaultOn::input;
  if (on_u && !actuator_kind(f.kind))
    return std::string("kind = \"") + fault_kind_name(f.kind) +
           "\" is a sensor fault and cannot act on u; actuator faults are stuck, effectiveness and limit";
  if (!on_u && !sensor_kind(f.kind))
    return std::string("kind = \"") + fault_kind_name(f.kind) + "\" is an actuator fault; it needs on = \"u\"";
  if (f.on == FaultOn::state && !measured)
    return "on = \"x\" needs a design that feeds back a measured state ([compensator] acts_on = \"measured\")";
  const unsigned n = f.on == FaultOn::output ? ny : (f.on == FaultOn::state ? nm : nu);
  if (f.channel >= n)
    return "channel = " + std::to_string(f.channel) + " is out of range; expected 0 <= channel < " + std::to_string(n) +
           " for " + fault_on_name(f.on);
  if (!(std::isfinite(f.start) && f.start >= 0)) return "start = " + text::precise(f.start) + " s; expected a finite time >= 0";
  if (!(f.end > f.start)) return "end = " + text::precise(f.end) + " s; expected end > start = " + text::precise(f.start);
  const bool has = !std::isnan(f.value);
  if (has && !std::isfinite(f.value)) return "value = " + text::precise(f.value) + "; expected a finite number";
  const std::string kind = std::string("kind = \"") + fault_kind_name(f.kind) + "\"";
  switch (f.kind) {
    case FaultKind::nan:
    case FaultKind::inf:
    case FaultKind::neg_inf:
    case FaultKind::dropout:
      if (has) return kind + " takes no value, got value = " + text::precise(f.value);
      break;
    case FaultKind::stuck:
      if (!has && !on_u) return kind + " on a sensor needs value, the stuck reading";
      break;
    case FaultKind::spike:
      if (!has) return kind + " needs value, the spike's height";
      break;
    case FaultKind::drift:
      if (!has) return kind + " needs value, the drift rate per s";
      break;
    case FaultKind::effectiveness:
      if (!(has && f.value >= 0 && f.value <= 1))
        return "value = " + text::precise(f.value) + "; " + kind + " expects the remaining effectiveness in [0, 1]";
      break;
    case FaultKind::limit:
      if (!(has && f.value > 0)) return "value = " + text::precise(f.value) + "; " + kind + " expects the new limit |u| <= value, > 0";
      break;
  }
  if (!(std::isfinite(f.every) && f.every >= 0)) return "every = " + text::precise(f.every) + " s; expected >= 0";
  if (f.every > 0 && f.kind != FaultKind::spike) return "every is for kind = \"spike\" only";
  return "";
}

// fault_problem as a SimError naming fault i.
inline void check_fault(const Fault& f, std::size_t i, unsigned ny, unsigned nm, unsigned nu, bool measured) {
  const std::string p = fault_problem(f, ny, nm, nu, measured);
  if (!p.empty())
    throw SimError("simulation: fault[" + std::to_string(i) + "] (" + fault_kind_name(f.kind) + " on " +
                   fault_on_name(f.on) + "[" + std::to_string(f.channel) + "]): " + p);
}

// The time after which no fault acts any more: the latest end, or NaN if a
// fault never ends within T (or there are none).
inline double fault_clear_time(const std::vector<Fault>& faults, double T) {
  double t = -std::numeric_limits<double>::infinity();
  for (const Fault& f : faults) t = std::max(t, f.end);
  return faults.empty() || !(t <= T) ? std::numeric_limits<double>::quiet_NaN() : t;
}

// The actuator faults' window edges within (0, T), for the grid.
inline void fault_breakpoints(const std::vector<Fault>& faults, double T, std::vector<double>& out) {
  for (const Fault& f : faults)
    if (f.on == FaultOn::input)
      for (double t : {f.start, f.end})
        if (t > 0 && t < T) out.push_back(t);
}

// One run's fault state. ny outputs, nx measured states, nu inputs.
class FaultInjector {
 public:
  FaultInjector() = default;
  FaultInjector(const std::vector<Fault>& faults, unsigned ny, unsigned nx, unsigned nu)
      : faults_(faults), run_(faults.size()), last_(ny + nx), ny_(ny), nu_(nu), any_input_(false) {
    for (const Fault& f : faults_) any_input_ = any_input_ || f.on == FaultOn::input;
  }

  bool empty() const { return faults_.empty(); }
  bool acts_on_input() const { return any_input_; }

  // At a sample t: the readings y[ny] and x[nx] (x may be null) in place.
  void sense(double t, double* y, double* x) {
    for (std::size_t i = 0; i < faults_.size(); ++i) {
      const Fault& f = faults_[i];
      if (f.on == FaultOn::input) continue;
      double* v = f.on == FaultOn::output ? y + f.channel : (x ? x + f.channel : nullptr);
      if (!v) continue;
      Run& r = run_[i];
      const bool on = within(f, t);
      if (on && !r.active) {  // the window opens
        r.held = seen_ ? last_[slot(f)] : *v;
        r.next = f.start;
      }
      r.active = on;
      if (!on) continue;
      switch (f.kind) {
        case FaultKind::nan: *v = std::numeric_limits<double>::quiet_NaN(); break;
        case FaultKind::inf: *v = std::numeric_limits<double>::infinity(); break;
        case FaultKind::neg_inf: *v = -std::numeric_limits<double>::infinity(); break;
        case FaultKind::stuck: *v = f.value; break;
        case FaultKind::dropout: *v = r.held; break;
        case FaultKind::spike:
          if (t >= r.next - snap(t)) {
            *v += f.value;
            if (f.every > 0)
              while (r.next <= t + snap(t)) r.next += f.every;
            else
              r.next = std::numeric_limits<double>::infinity();
          }
          break;
        case FaultKind::drift: *v += f.value * (t - f.start); break;
        case FaultKind::effectiveness:
        case FaultKind::limit: break;
      }
    }
    for (unsigned i = 0; i < ny_; ++i) last_[i] = y[i];
    if (x)
      for (std::size_t i = ny_; i < last_.size(); ++i) last_[i] = x[i - ny_];
    seen_ = true;
  }

  // Over a grid step with midpoint tm: what the plant receives, up[nu], from the held u[nu].
  void actuate(double tm, const double* u, double* up) {
    for (unsigned j = 0; j < nu_; ++j) up[j] = u[j];
    for (std::size_t i = 0; i < faults_.size(); ++i) {
      const Fault& f = faults_[i];
      if (f.on != FaultOn::input) continue;
      Run& r = run_[i];
      const bool on = tm >= f.start && tm < f.end;
      if (on && !r.active) r.held = std::isnan(f.value) ? up[f.channel] : f.value;
      r.active = on;
      if (!on) continue;
      double& v = up[f.channel];
      if (f.kind == FaultKind::stuck) v = r.held;
      if (f.kind == FaultKind::effectiveness) v *= f.value;
      if (f.kind == FaultKind::limit) v = std::clamp(v, -f.value, f.value);
    }
  }

 private:
  struct Run {
    bool active = false;
    double held = 0, next = 0;
  };
  // Sample times come from the grid (k * h): a window edge within rounding of
  // a sample counts that sample in.
  static double snap(double t) { return 1e-12 * std::max(1.0, std::abs(t)); }
  static bool within(const Fault& f, double t) { return t >= f.start - snap(t) && t < f.end - snap(t); }
  std::size_t slot(const Fault& f) const { return f.on == FaultOn::output ? f.channel : ny_ + f.channel; }

  std::vector<Fault> faults_;
  std::vector<Run> run_;
  std::vector<double> last_;  // the readings delivered at the previous sample: y, then x
  unsigned ny_ = 0, nu_ = 0;
  bool any_input_ = false;
  bool seen_ = false;  // a sample was taken before
};

}  // namespace adrc::sim
