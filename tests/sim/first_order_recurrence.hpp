// The sampled loop of FirstOrder (test_support.hpp) written out by hand, the
// independent value the sampled simulator is compared against
// (test_sim_sampled.cpp: hold and delays; test_sim_faults.cpp: faults).
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "adrc/sim/plants/lti.hpp"
#include "adrc/sim/simulator.hpp"
#include "test_support.hpp"

namespace adrc::sim_test::sampled {

constexpr double kTs = 0.01, kH = 1e-3, kT = 1.0, kX0 = 0.5, kD = 1.0, kUlim = 0.6;
constexpr int kSamples = 100, kStepSample = 5;  // d = kD from t = 5 Ts = 0.05

using Plant = sim::plants::Lti<1, 1, 1, 1>;
inline Plant plant(const FirstOrder& p) { return sim::plants::make_lti<1, 1, 1, 1>(p.model()); }

// The run the recurrence describes: x(0) = kX0, d = kD from kStepSample, one trace row per sample.
inline sim::SimOptions options(bool delay, double input_delay = 0) {
  sim::SimOptions o;
  o.input_delay = input_delay;
  o.T = kT;
  o.h = kH;
  o.x0 = {kX0};
  o.one_sample_delay = delay;
  o.disturbance = {sim::Signal::step(kStepSample * kTs, kD)};
  o.record_every = static_cast<std::size_t>(std::lround(kTs / kH));  // one row per sample
  return o;
}

// Faults by hand: the reading the controller gets at sample k from the true
// x (default: x), and what the plant receives over [t_k, t_k+1) from the held
// u (default: u).
struct Hooks {
  std::function<double(int k, double x)> read;
  std::function<double(int k, double u)> act;
};

// x(t_k) and e(t_k+) by hand, from the closed forms of FirstOrder:
//   forward-Euler predictor GESO: nu = y_k - e1, u_k = sat(-F e),
//     e1+ = e1 + Ts (a e1 + e2 + b u_k) + Ts L1 nu,  e2+ = e2 + Ts L2 nu;
//   exact ZOH of the plant: x_{k+1} = E x_k + (E - 1)/a (b u_applied + d_k),
//     E = exp(a Ts), u_applied = u_k (no delay) or u_{k-1}, u_{-1} = 0;
//   a delay tau = (j + f) Ts, 0 <= f < 1: u_{k-j-1} on [t_k, t_k + f Ts),
//     u_{k-j} after, so x_{k+1} = E x_k + b (G0 u_{k-j} + G1 u_{k-j-1}) + G d_k
//     with G0 = (exp(a (1 - f) Ts) - 1)/a, G1 = exp(a (1 - f) Ts) (exp(a f Ts) - 1)/a;
//   a non-finite reading (the core's kInputFault): e is left as it was and
//     u_k = u_{k-1}, the last good output (0 before any).
struct Recurrence {
  std::vector<double> x, e1, e2, u_applied;
  int saturated = 0, faults = 0;
};

// ulim: the input limit (the design's, FirstOrder::spec(ulim, kTs)).
inline Recurrence recurrence(const FirstOrder& p, bool delay, double tau = 0, const Hooks& hooks = {},
                             double ulim = kUlim) {
  Recurrence r;
  const double E = std::exp(p.a * kTs), G = (E - 1) / p.a;
  if (delay) tau += kTs;
  const int j = static_cast<int>(std::floor(tau / kTs + 1e-9));
  const double f = std::max(0.0, tau / kTs - j);
  const double E0 = std::exp(p.a * (1 - f) * kTs);
  const double G0 = (E0 - 1) / p.a, G1 = E0 * (std::exp(p.a * f * kTs) - 1) / p.a;
  std::vector<double> us;  // u_0, u_1, ...
  const auto u_at = [&](int i) { return i >= 0 && i < static_cast<int>(us.size()) ? us[i] : 0.0; };
  const auto act = [&](int k, double u) { return hooks.act ? hooks.act(k, u) : u; };
  double x = kX0, e1 = 0, e2 = 0;
  for (int k = 0; k <= kSamples; ++k) {
    r.x.push_back(x);
    const double y = hooks.read ? hooks.read(k, x) : x;
    double u;
    if (std::isfinite(y)) {
      const double nu = y - e1;
      const double s = -(p.F1() * e1 + p.F2() * e2);
      u = std::clamp(s, -ulim, ulim);
      r.saturated += u != s ? 1 : 0;
      const double n1 = e1 + kTs * (p.a * e1 + e2 + p.b * u) + kTs * p.L1() * nu;
      const double n2 = e2 + kTs * p.L2() * nu;
      e1 = n1, e2 = n2;
    } else {
      u = u_at(k - 1);
      ++r.faults;
    }
    r.e1.push_back(e1);
    r.e2.push_back(e2);
    us.push_back(u);
    r.u_applied.push_back(f > 0 ? u_at(k - j - 1) : u_at(k - j));  // from t_k on
    x = E * x + p.b * (G0 * act(k, u_at(k - j)) + G1 * act(k, u_at(k - j - 1))) + G * (k >= kStepSample ? kD : 0.0);
  }
  return r;
}

}  // namespace adrc::sim_test::sampled
