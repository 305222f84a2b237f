// The simulator's side of the metric table (metrics.hpp) at fixed sizes: the
// integrands of every integrated metric, the grid-point accumulators, and the
// final values in table order. Unrolled over the table at compile time, so a
// run computes exactly the table's entries with no per-entry dispatch.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>

#include "adrc/sim/metrics.hpp"
#include "adrc/sim/options.hpp"

#if defined(__GNUC__)
#define ADRC_METRIC_HOT __attribute__((always_inline)) inline
#else
#define ADRC_METRIC_HOT inline
#endif

namespace adrc::sim {

// The last setpoint change of one output: its start t0 and final setpoint;
// defined = the reference settles (ReferenceSignal::settles).
struct StepWindow {
  double t0 = 0, final = 0;
  bool defined = true;
};

template <unsigned NY, unsigned NU>
struct MetricBlock {
  static constexpr unsigned channels(MetricOf of) {
    return of == MetricOf::output ? NY : (of == MetricOf::input ? NU : 1u);
  }
  static constexpr bool integrated(const MetricInfo& m) {
    return m.method == MetricMethod::integral || m.method == MetricMethod::time_fraction;
  }
  static constexpr bool grid_max(const MetricInfo& m) { return m.method == MetricMethod::grid_max; }
  // Offsets of metric K's channels in the integral block / the grid-max block.
  static constexpr unsigned integral_offset(std::size_t K) {
    unsigned o = 0;
    for (std::size_t k = 0; k < K; ++k)
      if (integrated(kMetrics[k])) o += channels(kMetrics[k].of);
    return o;
  }
  static constexpr unsigned max_offset(std::size_t K) {
    unsigned o = 0;
    for (std::size_t k = 0; k < K; ++k)
      if (grid_max(kMetrics[k])) o += channels(kMetrics[k].of);
    return o;
  }
  static constexpr unsigned NINT = integral_offset(kMetricCount);  // integrals (ODE states under dopri5)
  static constexpr unsigned NMAX = max_offset(kMetricCount);

  // The integrands at (t, e = y - v, u, saturated) into dm[0 .. NINT).
  static ADRC_METRIC_HOT void integrands(double t, const double (&e)[NY], const double (&u)[NU], bool sat,
                                         double* dm) {
    integrands_of(t, e, u, sat, dm, std::make_index_sequence<kMetricCount>{});
  }

  // Grid-point accumulators.
  struct Accum {
    double max[NMAX > 0 ? NMAX : 1] = {};
    double peak[NY] = {};  // max |e|, for the relative settling band
    double settle_t[NY] = {};
    bool pending[NY] = {};
    double e_last[NY] = {};
    // The step response of the last setpoint change: s = (y - y(t_c)) / change.
    bool started[NY] = {}, sp_pending[NY] = {};
    double y_start[NY] = {}, s_prev[NY] = {}, t_prev[NY] = {};
    double t10[NY] = {}, t90[NY] = {}, over[NY] = {}, sp_settle_t[NY] = {};
    bool has10[NY] = {}, has90[NY] = {};
    // Faults (fault.hpp): set by the simulator when a run injects any.
    bool faults = false;
    double t_clear = std::numeric_limits<double>::quiet_NaN();  // the last window's end (NaN: never within T)
    double fault_time[2] = {};  // kInputFault, kStateFault [s]
    bool rec_started[NY] = {}, rec_pending[NY] = {};
    double rec_t[NY] = {};
  };

  // Over a grid step of length dt: the sampled controller's last status.
  static ADRC_METRIC_HOT void status_step(Accum& a, double dt, bool input_fault, bool state_fault) {
    if (input_fault) a.fault_time[0] += dt;
    if (state_fault) a.fault_time[1] += dt;
  }

  // At a grid point: e = y - v(t), y the output; w the step windows.
  static ADRC_METRIC_HOT void observe(Accum& a, double t, const double (&e)[NY], const double (&y)[NY],
                                      const double (&u)[NU], const SettleBand& band, const StepWindow* w) {
    observe_of(a, e, u, std::make_index_sequence<kMetricCount>{});
    for (unsigned i = 0; i < NY; ++i) {
      const double v = std::abs(e[i]);
      a.e_last[i] = e[i];
      if (v > a.peak[i]) a.peak[i] = v;
      const double b = band.absolute > 0 ? band.absolute : band.relative * a.peak[i];
      if (v > b) {
        a.pending[i] = true;
      } else if (a.pending[i]) {
        a.pending[i] = false;
        a.settle_t[i] = t;
      }
      if (t >= a.t_clear) {  // false while t_clear is NaN
        if (!a.rec_started[i]) {
          a.rec_started[i] = true;
          a.rec_t[i] = t;
          a.rec_pending[i] = v > b;
        } else if (v > b) {
          a.rec_pending[i] = true;
        } else if (a.rec_pending[i]) {
          a.rec_pending[i] = false;
          a.rec_t[i] = t;
        }
      }
      if (w[i].defined && t >= w[i].t0) step_point(a, i, t, y[i], w[i], band);
    }
  }

  // The values in table order from the integrals m and the accumulators.
  static void finish(const Accum& a, const double* m, double T, const SettleBand& band, const StepWindow* w,
                     Metrics& out) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t k = 0; k < kMetricCount; ++k) {
      const MetricInfo& info = kMetrics[k];
      const unsigned c = channels(info.of);
      std::vector<double>& v = out.value[k];
      v.assign(c, 0.0);
      for (unsigned i = 0; i < c; ++i) {
        const bool step = info.of == MetricOf::output && w[i].defined && a.started[i] &&
                          w[i].final != a.y_start[i];
        switch (info.method) {
          case MetricMethod::integral: v[i] = m[integral_offset(k) + i]; break;
          case MetricMethod::time_fraction: v[i] = m[integral_offset(k) + i] / T; break;
          case MetricMethod::grid_max: v[i] = a.max[max_offset(k) + i]; break;
          case MetricMethod::settling_time: v[i] = a.pending[i] ? T : a.settle_t[i]; break;
          case MetricMethod::settled: v[i] = a.pending[i] ? 0.0 : 1.0; break;
          case MetricMethod::settle_band: v[i] = band.absolute > 0 ? band.absolute : band.relative * a.peak[i]; break;
          case MetricMethod::rise_time: v[i] = step && a.has90[i] ? a.t90[i] - a.t10[i] : nan; break;
          case MetricMethod::overshoot: v[i] = step ? a.over[i] : nan; break;
          case MetricMethod::setpoint_settling:
            v[i] = step ? (a.sp_pending[i] ? T : a.sp_settle_t[i]) - w[i].t0 : nan;
            break;
          case MetricMethod::final_error: v[i] = a.e_last[i]; break;
          case MetricMethod::input_fault_time: v[i] = a.faults ? a.fault_time[0] : nan; break;
          case MetricMethod::state_fault_time: v[i] = a.faults ? a.fault_time[1] : nan; break;
          case MetricMethod::recovery_time:
            v[i] = a.faults && a.rec_started[i] ? (a.rec_pending[i] ? T : a.rec_t[i]) - a.t_clear : nan;
            break;
        }
      }
    }
  }

 private:
  static void step_point(Accum& a, unsigned i, double t, double y, const StepWindow& w, const SettleBand& band) {
    if (!a.started[i]) {
      a.started[i] = true;
      a.y_start[i] = y;
      a.t_prev[i] = t;
      a.s_prev[i] = 0;
      a.sp_pending[i] = true;
      a.sp_settle_t[i] = t;
    }
    const double change = w.final - a.y_start[i];
    if (change == 0) return;
    const double s = (y - a.y_start[i]) / change;
    const auto cross = [&](double level, bool& has, double& at) {
      if (has || s < level) return;
      has = true;
      at = s == a.s_prev[i] ? t : a.t_prev[i] + (level - a.s_prev[i]) / (s - a.s_prev[i]) * (t - a.t_prev[i]);
    };
    cross(0.1, a.has10[i], a.t10[i]);
    cross(0.9, a.has90[i], a.t90[i]);
    if (s - 1 > a.over[i]) a.over[i] = s - 1;
    const double b = band.absolute > 0 ? band.absolute : band.relative * std::abs(change);
    if (std::abs(y - w.final) > b) {
      a.sp_pending[i] = true;
    } else if (a.sp_pending[i]) {
      a.sp_pending[i] = false;
      a.sp_settle_t[i] = t;
    }
    a.s_prev[i] = s;
    a.t_prev[i] = t;
  }

  template <std::size_t K>
  static ADRC_METRIC_HOT void integrand(double t, const double (&y)[NY], const double (&u)[NU], bool sat,
                                        double* dm) {
    constexpr MetricInfo m = kMetrics[K];
    if constexpr (integrated(m)) {
      constexpr unsigned o = integral_offset(K);
      if constexpr (m.method == MetricMethod::time_fraction) {
        dm[o] = sat ? 1.0 : 0.0;
      } else if constexpr (m.of == MetricOf::output) {
        for (unsigned i = 0; i < NY; ++i) dm[o + i] = m.integrand(t, y[i]);
      } else if constexpr (m.of == MetricOf::input) {
        for (unsigned j = 0; j < NU; ++j) dm[o + j] = m.integrand(t, u[j]);
      }
    }
  }
  template <std::size_t... K>
  static ADRC_METRIC_HOT void integrands_of(double t, const double (&y)[NY], const double (&u)[NU], bool sat,
                                            double* dm, std::index_sequence<K...>) {
    (integrand<K>(t, y, u, sat, dm), ...);
  }

  template <std::size_t K>
  static ADRC_METRIC_HOT void observe_max(Accum& a, const double (&y)[NY], const double (&u)[NU]) {
    constexpr MetricInfo m = kMetrics[K];
    if constexpr (grid_max(m)) {
      constexpr unsigned o = max_offset(K);
      if constexpr (m.of == MetricOf::output) {
        for (unsigned i = 0; i < NY; ++i) {
          const double v = std::abs(y[i]);
          if (v > a.max[o + i]) a.max[o + i] = v;
        }
      } else if constexpr (m.of == MetricOf::input) {
        for (unsigned j = 0; j < NU; ++j) {
          const double v = std::abs(u[j]);
          if (v > a.max[o + j]) a.max[o + j] = v;
        }
      }
    }
  }
  template <std::size_t... K>
  static ADRC_METRIC_HOT void observe_of(Accum& a, const double (&y)[NY], const double (&u)[NU],
                                         std::index_sequence<K...>) {
    (observe_max<K>(a, y, u), ...);
  }
};

}  // namespace adrc::sim

#undef ADRC_METRIC_HOT
