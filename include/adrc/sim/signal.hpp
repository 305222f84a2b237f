// Time signals for disturbances d(t) and measurement noise: a sum of terms,
// each a constant, a step, a pulse, a sine or a seeded noise source.
//
//   constant   a
//   step       a for t >= t0, else 0
//   pulse      a for t0 <= t < t1, else 0 (the paper's 0.1 < t < 0.5)
//   sine       a sin(omega t + phase)
//   noise      a * N(0,1), held over [k p, (k+1) p), k = floor(t/p + 1e-9)
//
// The noise is counter-based: the value of sample k is a hash of (seed, k)
// (splitmix64) turned into a standard normal by Box-Muller, so it is a pure
// function of (seed, t). RK stages, reruns and decimated recordings all see
// the same value; the same seed gives bit-identical runs.
//
// Discontinuities. Steps, pulse edges and noise sample boundaries are
// breakpoints: the simulator puts a grid point on each of them
// (sim/grid.hpp), and inside a step [t_a, t_b] it evaluates the piecewise-
// constant terms at the step's midpoint (value_in_step), so every RK stage of
// the step sees the value the signal has on the open interval (t_a, t_b), and
// smooth terms at the stage time. operator()(t) is the plain right-continuous
// value, used for samples and recordings.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "adrc/sim/error.hpp"

namespace adrc::sim {

// splitmix64 (Steele, Lea & Flood 2014; Vigna's reference constants).
inline std::uint64_t splitmix64(std::uint64_t x) {
  std::uint64_t z = x + 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// Standard normal for sample k of the stream `seed`: Box-Muller on two
// uniforms hashed from (seed, 2k) and (seed, 2k + 1).
inline double gaussian_sample(std::uint64_t seed, std::int64_t k) {
  const std::uint64_t key = splitmix64(seed);
  const std::uint64_t c = static_cast<std::uint64_t>(k) * 2u;
  const std::uint64_t h1 = splitmix64(key + c), h2 = splitmix64(key + c + 1u);
  const double u1 = (static_cast<double>(h1 >> 11) + 1.0) * 0x1.0p-53;  // (0, 1]
  const double u2 = static_cast<double>(h2 >> 11) * 0x1.0p-53;          // [0, 1)
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
}

struct Term {
  enum class Kind { constant, step, pulse, sine, noise };
  Kind kind = Kind::constant;
  double amp = 0;
  double t0 = 0, t1 = 0;         // step: t0; pulse: [t0, t1)
  double omega = 0, phase = 0;   // sine
  double period = 0;             // noise: sample period
  std::uint64_t seed = 0;        // noise
};

class Signal {
 public:
  Signal() = default;  // identically zero

  static Signal constant(double a) { return one({Term::Kind::constant, a}); }
  static Signal step(double t0, double a) {
    Term k{Term::Kind::step, a};
    k.t0 = t0;
    return one(k);
  }
  static Signal pulse(double t0, double t1, double a) {
    Term k{Term::Kind::pulse, a};
    k.t0 = t0;
    k.t1 = t1;
    return one(k);
  }
  static Signal sine(double a, double omega, double phase = 0) {
    Term k{Term::Kind::sine, a};
    k.omega = omega;
    k.phase = phase;
    return one(k);
  }
  // Gaussian noise of standard deviation sigma, a new sample every period.
  static Signal noise(double sigma, double period, std::uint64_t seed) {
    Term k{Term::Kind::noise, sigma};
    k.period = period;
    k.seed = seed;
    return one(k);
  }

  Signal& operator+=(const Signal& o) {
    terms_.insert(terms_.end(), o.terms_.begin(), o.terms_.end());
    return *this;
  }
  friend Signal operator+(Signal a, const Signal& b) { return a += b; }

  bool empty() const { return terms_.empty(); }
  // No piecewise-constant term (only constants and sines): value_in_step(t, t_mid)
  // then does not depend on t_mid.
  bool smooth() const {
    for (const Term& k : terms_)
      if (k.kind != Term::Kind::constant && k.kind != Term::Kind::sine) return false;
    return true;
  }
  const std::vector<Term>& terms() const { return terms_; }

  // The right-continuous value at t.
  double operator()(double t) const { return value_in_step(t, t); }

  // Inside a grid step: piecewise-constant terms at t_mid, smooth ones at t.
  double value_in_step(double t, double t_mid) const {
    double s = 0;
    for (const Term& k : terms_) s += term_value(k, t, t_mid);
    return s;
  }

  // Throws SimError (prefixed with `what`) if a term is ill-formed, or a
  // pulse or a noise period is shorter than the step h.
  void validate(double h, const std::string& what) const {
    for (const Term& k : terms_) {
      const auto bad = [&](const std::string& msg) { throw SimError(what + ": " + msg); };
      const double vals[] = {k.amp, k.t0, k.t1, k.omega, k.phase, k.period};
      for (double v : vals)
        if (!std::isfinite(v)) bad("signal parameters must be finite");
      if (k.kind == Term::Kind::pulse) {
        if (!(k.t1 > k.t0))
          bad("pulse must end after it starts, got [" + text::precise(k.t0) + ", " + text::precise(k.t1) + ")");
        if (k.t1 - k.t0 < h)
          bad("step larger than the pulse width: h = " + text::precise(h) + " > width " + text::precise(k.t1 - k.t0) +
              " of the pulse [" + text::precise(k.t0) + ", " + text::precise(k.t1) + ")");
      }
      if (k.kind == Term::Kind::noise) {
        if (!(k.period > 0)) bad("noise period must be > 0, got " + text::precise(k.period));
        if (k.period < h)
          bad("step larger than the noise period: h = " + text::precise(h) + " > period " + text::precise(k.period));
      }
    }
  }

  // Appends the isolated breakpoints (step times, pulse edges) in (0, T).
  void breakpoints(double T, std::vector<double>& out) const {
    for (const Term& k : terms_) {
      const auto add = [&](double t) {
        if (t > 0 && t < T) out.push_back(t);
      };
      if (k.kind == Term::Kind::step) add(k.t0);
      if (k.kind == Term::Kind::pulse) {
        add(k.t0);
        add(k.t1);
      }
    }
  }
  // Appends the periods of the periodic breakpoints (noise sample boundaries).
  void periodic_breakpoints(std::vector<double>& periods) const {
    for (const Term& k : terms_)
      if (k.kind == Term::Kind::noise) periods.push_back(k.period);
  }

 private:
  static Signal one(const Term& k) {
    Signal s;
    s.terms_.push_back(k);
    return s;
  }
  static double term_value(const Term& k, double t, double t_mid) {
    switch (k.kind) {
      case Term::Kind::constant: return k.amp;
      case Term::Kind::step: return t_mid >= k.t0 ? k.amp : 0.0;
      case Term::Kind::pulse: return t_mid >= k.t0 && t_mid < k.t1 ? k.amp : 0.0;
      case Term::Kind::sine: return k.amp * std::sin(k.omega * t + k.phase);
      case Term::Kind::noise:
        return k.amp * gaussian_sample(k.seed, static_cast<std::int64_t>(
                                                   std::floor(t_mid / k.period + 1e-9)));
    }
    return 0.0;
  }

  std::vector<Term> terms_;
};

}  // namespace adrc::sim
