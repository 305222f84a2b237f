// What a simulation takes (SimOptions) and gives back (Result: Metrics, the
// metric table's values (metrics.hpp), and an optional, decimated Trace). Runtime-sized (std::vector) so the CLI and the
// non-template entry points (simulate.hpp) can pass them around; the
// simulation loop itself works on fixed-size arrays (simulator.hpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "adrc/sim/fault.hpp"
#include "adrc/sim/metrics.hpp"
#include "adrc/sim/reference.hpp"
#include "adrc/sim/signal.hpp"
#include "adrc/sim/trace.hpp"

namespace adrc::design {
struct Design;
}

namespace adrc::sim {

// The runtime core's transfers in a run (issue 27; sampled controller only):
// manual u until engage_at (the ESO tracking it, core track()), then ADRC
// engaged bumplessly (core engage()); from switch_at, the gain set of
// switch_to (core switch_gains()). A negative time: no such event.
struct Transfer {
  double engage_at = -1;          // [s]
  std::vector<double> manual_u;   // per input, applied before engage_at
  double switch_at = -1;          // [s]
  std::shared_ptr<const design::Design> switch_to;  // same dimensions, with Ts
};

enum class Integrator {
  rk4,     // boost::numeric::odeint::runge_kutta4, fixed step h (default)
  dopri5,  // runge_kutta_dopri5, error-controlled (rtol, atol) between grid points
};

enum class ControllerMode {
  automatic,   // sampled if the design has Ts, else continuous
  continuous,  // the ESO state integrated with the plant; u at every RK stage
  sampled,     // core::Controller::step() every Ts, zero-order hold
};

// The settling band of each output error: |e| <= absolute if absolute > 0,
// else |e| <= relative * (peak |e| over the run).
struct SettleBand {
  double relative = 0.02;
  double absolute = 0;
};

struct SimOptions {
  double T = 10;    // end time [s]
  double h = 1e-4;  // step [s]; the grid also lands on every breakpoint (grid.hpp)
  Integrator integrator = Integrator::rk4;
  double rtol = 1e-8, atol = 1e-10;  // dopri5 only

  ControllerMode mode = ControllerMode::automatic;
  bool one_sample_delay = false;  // sampled: u computed at t_k is applied from t_{k+1}
  // Sampled: a further input (actuator or transport) delay [s], any value >= 0:
  // u computed at t_k is applied from t_k + input_delay (+ Ts with
  // one_sample_delay) until the next one is due; the plant sees 0 before.
  double input_delay = 0;

  std::vector<double> x0;     // plant initial state, size Plant::N; empty = 0
  std::vector<double> xhat0;  // ESO initial state, size n + q; empty = 0

  // One signal per channel; an empty vector means all zero, otherwise the
  // size must match (disturbance: Plant::ND, output_noise: NY, state_noise: NM).
  std::vector<Signal> disturbance;
  std::vector<Signal> output_noise;  // added to y before the controller sees it
  std::vector<Signal> state_noise;   // added to the measured state (G term)
  // The reference v(t), one per output (NY); empty: regulation, v = 0 (the
  // paper's eq. 16). The controller then sees y - v and x - r (tracking.hpp).
  std::vector<ReferenceSignal> reference;

  std::size_t record_every = 0;  // 0: no trace; k: every k-th grid point, plus t = 0 and T
  SettleBand settle;
  // A plant or ESO state with |value| > divergence_bound, or non-finite, ends
  // the run with SimError naming the time.
  double divergence_bound = 1e6;
  // The most grid steps a run may take (T / h, plus the steps that periodic
  // signals add); more is refused up front, naming T, h and the count, rather
  // than run for hours (1e8 RK4 steps of the case study take about 5 s).
  double max_steps = 1e8;
  // Sensor and actuator faults in time windows (fault.hpp; sampled controller only).
  std::vector<Fault> faults;
  // The rate limit per input, max |du/dt| in u's units per s (the core's
  // limit is rate Ts per sample); empty: none. Sampled controller only.
  std::vector<double> rate_limit;
  Transfer transfer;
};

struct Result {
  Metrics metrics;
  Trace trace;  // empty unless record_every > 0
  bool sampled = false;
  double Ts = 0;  // sampled only
};

}  // namespace adrc::sim
