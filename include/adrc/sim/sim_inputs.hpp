// What a run reads from SimOptions besides the loop's settings, validated and
// at fixed sizes: the initial states, the disturbance and noise signals, and
// the signals' breakpoints for the grid (grid.hpp). Every fault is a
// SimError naming the option, the channel and what was expected.
#pragma once

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "adrc/sim/advance.hpp"
#include "adrc/sim/error.hpp"
#include "adrc/sim/options.hpp"
#include "adrc/sim/signal.hpp"

namespace adrc::sim {

// h, T, divergence_bound and the dopri5 tolerances.
inline void check_options(const SimOptions& o) {
  const auto bad = [](const std::string& m) { throw SimError("simulation: " + m); };
  if (!(std::isfinite(o.h) && o.h > 0)) bad("h must be finite and > 0, got " + text::precise(o.h));
  if (!(std::isfinite(o.T) && o.T > 0)) bad("T must be finite and > 0, got " + text::precise(o.T));
  if (!(o.divergence_bound > 0)) bad("divergence_bound must be > 0");
  if (!(o.max_steps >= 1)) bad("max_steps must be >= 1, got " + text::precise(o.max_steps));
  if (!(std::isfinite(o.input_delay) && o.input_delay >= 0))
    bad("input_delay must be finite and >= 0 [s], got " + text::precise(o.input_delay));
  if (o.integrator == Integrator::dopri5 && !(o.rtol > 0 && o.atol > 0)) bad("dopri5 needs rtol > 0 and atol > 0");
}

template <unsigned N, unsigned NE, unsigned ND, unsigned NY, unsigned NM>
struct SimInputs {
  std::array<double, N> x0{};
  std::array<double, NE> xhat0{};
  std::array<Signal, ND> dist{};
  std::array<Signal, NY> ynoise{};
  std::array<Signal, NM> xnoise{};
  std::vector<double> breakpoints, periods;
  bool has_ynoise = false, has_xnoise = false;
  bool smooth_signals = true;  // every disturbance and noise signal is Signal::smooth()

  SimInputs() = default;
  // sampled: the noise is read only at the sample instants (no breakpoints).
  SimInputs(const SimOptions& o, bool sampled) {
    fill(x0, o.x0, "x0");
    fill(xhat0, o.xhat0, "xhat0");
    signals(dist, o.disturbance, "disturbance", true, o);
    has_ynoise = signals(ynoise, o.output_noise, "output_noise", !sampled, o);
    has_xnoise = signals(xnoise, o.state_noise, "state_noise", !sampled, o);
  }

 private:
  template <std::size_t K>
  static void fill(std::array<double, K>& out, const std::vector<double>& in, const char* name) {
    out.fill(0.0);
    if (in.empty()) return;
    if (in.size() != K)
      throw SimError(std::string("simulation: ") + name + " has " + std::to_string(in.size()) +
                     " entries, expected " + std::to_string(K));
    for (std::size_t i = 0; i < K; ++i) {
      if (!std::isfinite(in[i]))
        throw SimError(std::string("simulation: ") + name + "[" + std::to_string(i) + "] is not finite");
      out[i] = in[i];
    }
  }

  // Copies, validates and collects the breakpoints; returns whether any is non-empty.
  template <std::size_t K>
  bool signals(std::array<Signal, K>& out, const std::vector<Signal>& in, const char* name, bool breaks,
               const SimOptions& o) {
    if (!in.empty() && in.size() != K)
      throw SimError(std::string("simulation: ") + name + " has " + std::to_string(in.size()) +
                     " channels, expected " + std::to_string(K));
    bool any = false;
    for (std::size_t i = 0; i < in.size(); ++i) {
      out[i] = in[i];
      const std::string what = std::string(name) + "[" + std::to_string(i) + "]";
      if (breaks) {
        in[i].validate(o.h, what);
        in[i].breakpoints(o.T, breakpoints);
        in[i].periodic_breakpoints(periods);
      } else {
        in[i].validate(0.0, what);  // only sampled at the sample instants
      }
      any = any || !in[i].empty();
      smooth_signals = smooth_signals && in[i].smooth();
    }
    return any;
  }
};

}  // namespace adrc::sim
