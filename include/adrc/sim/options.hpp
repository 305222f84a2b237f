// What a simulation takes (SimOptions) and gives back (Result: Metrics and an
// optional, decimated Trace). Runtime-sized (std::vector) so the CLI and the
// non-template entry points (simulate.hpp) can pass them around; the
// simulation loop itself works on fixed-size arrays (simulator.hpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "adrc/sim/signal.hpp"

namespace adrc::sim {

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

  std::vector<double> x0;     // plant initial state, size Plant::N; empty = 0
  std::vector<double> xhat0;  // ESO initial state, size n + q; empty = 0

  // One signal per channel; an empty vector means all zero, otherwise the
  // size must match (disturbance: Plant::ND, output_noise: NY, state_noise: NM).
  std::vector<Signal> disturbance;
  std::vector<Signal> output_noise;  // added to y before the controller sees it
  std::vector<Signal> state_noise;   // added to the measured state (G term)

  std::size_t record_every = 0;  // 0: no trace; k: every k-th grid point, plus t = 0 and T
  SettleBand settle;
  // A plant or ESO state with |value| > divergence_bound, or non-finite, ends
  // the run with SimError naming the time.
  double divergence_bound = 1e6;
};

// Integrated quantities are integrated with the same RK stages as the plant
// (extra ODE states); peaks, settling and max |u| are taken at the grid
// points (every step, not decimated). The error is e = y - v = y (v = 0),
// the true, noise-free output.
struct Metrics {
  std::vector<double> iae;     // int |e| dt, eq. (19), per output
  std::vector<double> ise;     // int e^2 dt
  std::vector<double> itae;    // int t |e| dt
  std::vector<double> peak_abs_e;
  // Earliest grid time after which |e| stays within the settling band; if
  // |e(T)| is outside it, settled = false and settling_time = T.
  std::vector<double> settling_time;
  std::vector<unsigned char> settled;
  std::vector<double> settle_band;  // the band used
  std::vector<double> int_abs_u;  // int |u| dt, per input
  std::vector<double> int_u2;     // int u^2 dt
  std::vector<double> max_abs_u;
  double saturated_fraction = 0;  // (1/T) int [any input saturated] dt
  std::size_t steps = 0;          // grid steps taken
};

// Row k of a matrix field holds the values at t[k]; x, y, ehat, u, d are
// row-major with nx, ny, ne, nu, nd columns.
struct Trace {
  std::size_t nx = 0, ny = 0, ne = 0, nu = 0, nd = 0;
  std::vector<double> t;
  std::vector<double> x;     // plant state (the state error e of eq. 2 for the paper's plants)
  std::vector<double> y;     // true output = output error (v = 0)
  std::vector<double> ehat;  // ESO estimate, all n + q states
  std::vector<double> u;     // applied (saturated) input
  std::vector<double> d;     // disturbance
  std::vector<unsigned char> saturated;

  std::size_t size() const { return t.size(); }
  double x_at(std::size_t k, std::size_t i) const { return x[k * nx + i]; }
  double y_at(std::size_t k, std::size_t i) const { return y[k * ny + i]; }
  double ehat_at(std::size_t k, std::size_t i) const { return ehat[k * ne + i]; }
  double u_at(std::size_t k, std::size_t i) const { return u[k * nu + i]; }
  double d_at(std::size_t k, std::size_t i) const { return d[k * nd + i]; }
};

struct Result {
  Metrics metrics;
  Trace trace;  // empty unless record_every > 0
  bool sampled = false;
  double Ts = 0;  // sampled only
};

}  // namespace adrc::sim
