#include "adrc/design/text.hpp"
#include "adrc/sim/reference.hpp"

#include <algorithm>
#include <cstdio>

#include "adrc/sim/error.hpp"

namespace adrc::sim {
namespace {

double binomial(unsigned n, unsigned k) {
  double b = 1;
  for (unsigned i = 1; i <= k; ++i) b = b * (n - k + i) / i;
  return std::round(b);
}

// The m-th derivative of the filtered unit step S_k at tau >= 0 (omega w):
// S_k = 1 - e^{-x} sum_{j<k} x^j / j!, x = w tau; for m >= 1 it is the
// (m-1)-th derivative of the Erlang density w^k tau^{k-1} e^{-x} / (k-1)!:
//   w^m e^{-x} sum_{i=0}^{min(m-1,k-1)} C(m-1, i) (-1)^{m-1-i} x^{k-1-i} / (k-1-i)!
double filtered_step(unsigned k, double w, double tau, unsigned m) {
  const double x = w * tau, ex = std::exp(-x);
  if (m == 0) {
    double s = 0, p = 1;  // p = x^j / j!
    for (unsigned j = 0; j < k; ++j) {
      s += p;
      p *= x / (j + 1);
    }
    return 1.0 - ex * s;
  }
  const unsigned p = m - 1;
  double s = 0;
  for (unsigned i = 0; i <= p && i + 1 <= k; ++i) {
    const unsigned e = k - 1 - i;
    double xe = 1;  // x^e / e!
    for (unsigned j = 1; j <= e; ++j) xe *= x / j;
    s += binomial(p, i) * (((p - i) & 1u) ? -1.0 : 1.0) * xe;
  }
  return std::pow(w, m) * ex * s;
}

// The m-th derivative of the filtered unit ramp R_k = tau - (1/w) sum_{j=1..k} S_j; R_k' = S_k.
double filtered_ramp(unsigned k, double w, double tau, unsigned m) {
  if (m >= 1) return filtered_step(k, w, tau, m - 1);
  double s = 0;
  for (unsigned j = 1; j <= k; ++j) s += filtered_step(j, w, tau, 0);
  return tau - s / w;
}

// The m-th derivative of p_K(s) = s^{K+1} sum_{j=0..K} C(K+j, j) C(2K+1, K-j) (-s)^j.
// The power basis is accurate near s = 0 (the terms are small there) and
// cancels near s = 1, so s > 1/2 uses the symmetry p_K(s) = 1 - p_K(1 - s),
// p_K^(m)(s) = (-1)^(m+1) p_K^(m)(1 - s).
double smoothstep(unsigned K, double s, unsigned m) {
  if (s > 0.5) {
    const double v = smoothstep(K, 1.0 - s, m);
    return m == 0 ? 1.0 - v : ((m & 1u) ? v : -v);
  }
  double v = 0;
  for (unsigned j = 0; j <= K; ++j) {
    const unsigned p = K + 1 + j;  // the power
    if (m > p) continue;
    double c = binomial(K + j, j) * binomial(2 * K + 1, K - j) * ((j & 1u) ? -1.0 : 1.0);
    for (unsigned i = 0; i < m; ++i) c *= p - i;
    v += c * std::pow(s, p - m);
  }
  return v;
}

}  // namespace

ReferenceSignal ReferenceSignal::constant(double a) {
  ReferenceSignal r;
  r.terms_.push_back({ReferenceTerm::Kind::constant, a});
  return r;
}
ReferenceSignal ReferenceSignal::step(double t0, double a) {
  ReferenceSignal r;
  r.terms_.push_back({ReferenceTerm::Kind::step, a, t0});
  return r;
}
ReferenceSignal ReferenceSignal::ramp(double t0, double slope, double t1) {
  ReferenceSignal r;
  r.terms_.push_back({ReferenceTerm::Kind::ramp, slope, t0, t1});
  return r;
}
ReferenceSignal ReferenceSignal::sine(double a, double omega, double phase) {
  ReferenceSignal r;
  ReferenceTerm k{ReferenceTerm::Kind::sine, a};
  k.omega = omega;
  k.phase = phase;
  r.terms_.push_back(k);
  return r;
}
ReferenceSignal ReferenceSignal::move(double t0, double duration, double a, unsigned smoothness) {
  ReferenceSignal r;
  ReferenceTerm k{ReferenceTerm::Kind::move, a, t0, t0 + duration};
  k.smoothness = smoothness;
  r.terms_.push_back(k);
  return r;
}

ReferenceSignal& ReferenceSignal::operator+=(const ReferenceSignal& o) {
  terms_.insert(terms_.end(), o.terms_.begin(), o.terms_.end());
  if (o.filter_.order > 0) filter_ = o.filter_;
  return *this;
}

void ReferenceSignal::eval(double t, double t_mid, unsigned K, double* out) const {
  for (unsigned m = 0; m <= K; ++m) out[m] = 0;
  const unsigned fk = filter_.order;
  const double w = filter_.bandwidth, beta = fk > 0 ? filter_.weight : 1.0;
  for (const ReferenceTerm& k : terms_) {
    switch (k.kind) {
      case ReferenceTerm::Kind::constant: out[0] += k.amp; break;
      case ReferenceTerm::Kind::step:
        if (t_mid >= k.t0) {
          out[0] += beta * k.amp;
          if (fk > 0)
            for (unsigned m = 0; m <= K; ++m) out[m] += (1 - beta) * k.amp * filtered_step(fk, w, t - k.t0, m);
        }
        break;
      case ReferenceTerm::Kind::ramp:
        for (const auto& [edge, sign] : {std::pair{k.t0, 1.0}, std::pair{k.t1, -1.0}}) {
          if (!(t_mid >= edge)) continue;
          const double tau = t - edge, a = sign * k.amp;
          out[0] += beta * a * tau;
          if (K >= 1) out[1] += beta * a;
          if (fk > 0)
            for (unsigned m = 0; m <= K; ++m) out[m] += (1 - beta) * a * filtered_ramp(fk, w, tau, m);
        }
        break;
      case ReferenceTerm::Kind::sine:
        for (unsigned m = 0; m <= K; ++m)
          out[m] += k.amp * std::pow(k.omega, m) * std::sin(k.omega * t + k.phase + 1.5707963267948966 * m);
        break;
      case ReferenceTerm::Kind::move:
        if (t_mid >= k.t1) {
          out[0] += k.amp;
        } else if (t_mid >= k.t0) {
          const double D = k.t1 - k.t0, s = (t - k.t0) / D;
          for (unsigned m = 0; m <= K; ++m) out[m] += k.amp * smoothstep(k.smoothness, s, m) / std::pow(D, m);
        }
        break;
    }
  }
}

void ReferenceSignal::validate(const std::string& what) const {
  const auto bad = [&](const std::string& msg) { throw SimError(what + ": " + msg); };
  for (const ReferenceTerm& k : terms_) {
    for (double v : {k.amp, k.t0, k.omega, k.phase})
      if (!std::isfinite(v)) bad("reference parameters must be finite");
    if (k.kind == ReferenceTerm::Kind::ramp && !(k.t1 > k.t0))
      bad("the ramp must end after it starts, got t0 = " + text::precise(k.t0) + ", t1 = " + text::precise(k.t1));
    if (k.kind == ReferenceTerm::Kind::move) {
      if (!(std::isfinite(k.t1) && k.t1 > k.t0))
        bad("the move's duration must be finite and > 0, got " + text::precise(k.t1 - k.t0));
      if (k.smoothness > kMaxMoveSmoothness)
        bad("the move's smoothness must be <= " + std::to_string(kMaxMoveSmoothness) + ", got " +
            std::to_string(k.smoothness));
    }
  }
  if (filter_.order == 0 && filter_.weight != 0)
    bad("a setpoint weight needs a prefilter (it is the share of each step passed unfiltered)");
  if (filter_.order > 0) {
    if (!(std::isfinite(filter_.bandwidth) && filter_.bandwidth > 0))
      bad("the prefilter's bandwidth must be finite and > 0, got " + text::precise(filter_.bandwidth));
    if (!(filter_.weight >= 0 && filter_.weight <= 1))
      bad("the setpoint weight must be in [0, 1], got " + text::precise(filter_.weight));
  }
}

void ReferenceSignal::default_smoothness(unsigned K) {
  for (ReferenceTerm& k : terms_)
    if (k.kind == ReferenceTerm::Kind::move && k.smoothness == 0) k.smoothness = std::max(1u, K);
}

void ReferenceSignal::breakpoints(double T, std::vector<double>& out) const {
  const auto add = [&](double t) {
    if (t > 0 && t < T) out.push_back(t);
  };
  for (const ReferenceTerm& k : terms_)
    if (k.kind == ReferenceTerm::Kind::step || k.kind == ReferenceTerm::Kind::ramp ||
        k.kind == ReferenceTerm::Kind::move) {
      add(k.t0);
      if (k.kind != ReferenceTerm::Kind::step) add(k.t1);
    }
}

double ReferenceSignal::last_change() const {
  double t = 0;
  for (const ReferenceTerm& k : terms_)
    if (k.kind != ReferenceTerm::Kind::constant && k.kind != ReferenceTerm::Kind::sine) t = std::max(t, k.t0);
  return t;
}

bool ReferenceSignal::settles() const {
  for (const ReferenceTerm& k : terms_) {
    if (k.kind == ReferenceTerm::Kind::sine && k.amp != 0) return false;
    if (k.kind == ReferenceTerm::Kind::ramp && !std::isfinite(k.t1)) return false;
  }
  return true;
}

}  // namespace adrc::sim
