// The two ways the simulator advances its ODE over one grid interval [t0, t1]
// (Boost.Odeint): fixed-step classic RK4 (four right-hand-side calls in stage
// order, which the metric integrals rely on) and error-controlled
// Dormand-Prince 5(4) with the step size carried over between intervals.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <boost/numeric/odeint/stepper/controlled_runge_kutta.hpp>
#include <boost/numeric/odeint/stepper/generation.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta4_classic.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_dopri5.hpp>

#include "adrc/sim/error.hpp"

namespace adrc::sim {

namespace detail {

// Fixed-step classic RK4 over one grid interval: exactly four right-hand-side
// calls per interval, in stage order (the metric integrals rely on it).
template <class State>
struct Rk4Advance {
  using state_type = State;
  static constexpr bool kMetricsInState = false;
  boost::numeric::odeint::runge_kutta4_classic<State> stepper;
  template <class Sys>
  void operator()(Sys sys, State& s, double t0, double t1, bool /*rhs_changed*/) {
    stepper.do_step(sys, s, t0, t1 - t0);
  }
};

// Error-controlled Dormand-Prince 5(4) from t0 to exactly t1; the step size
// carries over between intervals. The FSAL derivative is dropped whenever the
// right-hand side changed at t0 (a breakpoint or a new sample). What is left
// of the interval is split into ceil(left / dt) equal steps, instead of full
// steps of the proposed dt and a short last one: on a grid a few dt wide that
// saves the short step (docs/performance.md has the figures), and each step
// is only shorter than the controller asked for.
template <class State>
struct Dopri5Advance {
  using state_type = State;
  static constexpr bool kMetricsInState = true;
  using Controlled =
      boost::numeric::odeint::controlled_runge_kutta<boost::numeric::odeint::runge_kutta_dopri5<State>>;
  Controlled stepper;
  double dt;
  Dopri5Advance(double atol, double rtol, double h)
      : stepper(typename Controlled::error_checker_type(atol, rtol)), dt(h) {}
  template <class Sys>
  void operator()(Sys sys, State& s, double t0, double t1, bool rhs_changed) {
    using boost::numeric::odeint::fail;
    if (rhs_changed) stepper.reset();
    const double span = t1 - t0;
    double t = t0;
    int rejects = 0;
    double piece = 0;     // the planned equal step
    double planned = 0;   // how many of them are left
    for (;;) {
      const double left = t1 - t;
      // (Re)planned only when dt falls below the piece (a rejection, or the
      // controller asking for less), so the divisions are not per step. 1 -
      // 1e-12: a span that is n dt up to rounding takes n steps, not n + 1.
      if (!(planned >= 1) || dt < piece) {
        planned = std::max(1.0, std::ceil(left / dt * (1 - 1e-12)));
        piece = left / planned;
      }
      const bool last = planned <= 1;
      double step = last ? left : piece;
      if (stepper.try_step(sys, s, t, step) == fail) {
        dt = step;
        if (++rejects > 10000 || !(dt > 1e-12 * span))
          throw SimError("dopri5: step size underflow at t = " + text::precise(t) + " (dt = " + text::precise(dt) + ")");
        continue;
      }
      planned -= 1;
      if (!last || step > dt) dt = step;  // a truncated last step must not shrink dt
      if (last) break;
    }
  }
};

}  // namespace detail

}  // namespace adrc::sim
