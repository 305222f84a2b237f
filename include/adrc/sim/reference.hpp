// The reference v(t) of the outputs (the paper's r(t) of eqs. 1-4, v(t) of
// eq. 16), with its derivatives to any order, for tracking: the controller
// sees the output error y - C r and the state error x - r of eq. (2).
//
// One ReferenceSignal per output is a sum of terms:
//
//   constant   a
//   step       a H(t - t0)
//   ramp       a [R(t - t0) - R(t - t1)]        slope a from t0 to t1 (t1 = inf: on for ever)
//   sine       a sin(omega t + phase)
//   move       a p_K((t - t0) / D), 0 <= s <= 1  a smooth point-to-point move of length a in D
//                                                 seconds: p_K the polynomial of degree 2K + 1
//                                                 with K derivatives zero at both ends
//
// A Prefilter shapes the steps and ramps (the setpoint changes) through
// omega^k / (s + omega)^k, so that their first k - 1 derivatives are
// continuous: a unit step becomes S_k(tau) = 1 - exp(-omega tau) sum_{j<k}
// (omega tau)^j / j!, a unit ramp R_k(tau) = tau - (1/omega) sum_{j=1..k}
// S_j(tau). Setpoint weighting passes the share beta of each step and ramp
// unfiltered and 1 - beta through the filter: beta = 1 is the raw step,
// beta = 0 the filtered one. The filter has unit DC gain, so the steady state
// is the setpoint's for any beta (unlike PI-style weighting of only the
// proportional term, which an ESO-based loop would turn into an offset).
// Moves and sines are smooth already and pass as they are.
//
// Derivatives are closed forms (no numerical differentiation). As for
// sim::Signal, the step, ramp and move edges are breakpoints of the grid and
// inside a grid step the piecewise choices are taken at the step's midpoint.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace adrc::sim {

struct ReferenceTerm {
  enum class Kind { constant, step, ramp, sine, move };
  Kind kind = Kind::constant;
  double amp = 0;  // value, step height, ramp slope, sine amplitude, move length
  double t0 = 0;   // step, ramp, move start
  double t1 = std::numeric_limits<double>::infinity();  // ramp end; move: t0 + duration
  double omega = 0, phase = 0;                          // sine
  unsigned smoothness = 0;  // move: K derivatives vanish at both ends; 0 = the default for the output
};

struct Prefilter {
  unsigned order = 0;    // k; 0: no prefilter
  double bandwidth = 0;  // omega [rad/s]
  double weight = 0;     // setpoint weight beta in [0, 1]: the unfiltered share
};

// The largest move smoothness (degree 2K + 1 = 17); the power-basis
// coefficients of p_K stay exact in double up to here.
inline constexpr unsigned kMaxMoveSmoothness = 8;

class ReferenceSignal {
 public:
  ReferenceSignal() = default;  // v = 0

  static ReferenceSignal constant(double a);
  static ReferenceSignal step(double t0, double a);
  static ReferenceSignal ramp(double t0, double slope, double t1 = std::numeric_limits<double>::infinity());
  static ReferenceSignal sine(double a, double omega, double phase = 0);
  static ReferenceSignal move(double t0, double duration, double a, unsigned smoothness = 0);

  ReferenceSignal& operator+=(const ReferenceSignal& o);
  friend ReferenceSignal operator+(ReferenceSignal a, const ReferenceSignal& b) { return a += b; }
  ReferenceSignal& filtered(const Prefilter& f) {
    filter_ = f;
    return *this;
  }

  bool empty() const { return terms_.empty(); }
  const std::vector<ReferenceTerm>& terms() const { return terms_; }
  const Prefilter& prefilter() const { return filter_; }

  // v, v', ..., v^(K) at t into out[0..K]; the piecewise choices at t_mid.
  void eval(double t, double t_mid, unsigned K, double* out) const;
  // The right-continuous value and derivatives at t.
  void eval(double t, unsigned K, double* out) const { eval(t, t, K, out); }
  double operator()(double t) const {
    double v;
    eval(t, t, 0, &v);
    return v;
  }

  // Throws SimError (prefixed with `what`) on a non-finite parameter, a ramp
  // or move ending before it starts, a smoothness above kMaxMoveSmoothness, or
  // a prefilter with order 0 < k, bandwidth <= 0 or weight outside [0, 1].
  void validate(const std::string& what) const;
  // The smoothness of moves that did not set theirs.
  void default_smoothness(unsigned K);
  // Appends the breakpoints in (0, T): step times, ramp and move edges.
  void breakpoints(double T, std::vector<double>& out) const;

  // The step response's window: the start of the last setpoint change (the
  // largest t0 of a step, ramp or move), and whether v is constant from the
  // end of that change on (no sine, no endless ramp; then rise time,
  // overshoot and settling to the setpoint are defined).
  double last_change() const;
  bool settles() const;

 private:
  std::vector<ReferenceTerm> terms_;
  Prefilter filter_;
};

}  // namespace adrc::sim
