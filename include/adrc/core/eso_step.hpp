// One sample of the sampled error-based ADRC (eqs. 4-7 in the form of
// gains.hpp), shared by Controller (gains read through a pointer) and
// StaticController (gains a compile-time constant, so that the compiler drops
// every structural zero and one of Phi, Gam, Lp, M, Ct, F and G).
//
// Validates the measurement, updates the ESO, computes u = sat(-F e_c - G x)
// and feeds the applied, saturated u back into the ESO. A non-finite or
// out-of-range measurement, or an update that would turn the state or u
// non-finite, leaves the state untouched, holds the last good output and
// raises a fault bit in the returned status.
//
// Runtime features (issue 27, docs/embedded.md): an optional rate limit per
// input, |u(k) - u(k-1)| <= du (kRateLimited), applied before the input
// limits so that the applied u keeps both; and engage, the same step with the
// extended estimate first moved (bumpless.hpp) so that the law gives the
// target u (the last manual u) within the bound stated there.
#pragma once

#include "adrc/core/bumpless.hpp"
#include "adrc/core/control_law.hpp"
#include "adrc/core/gains.hpp"
#include "adrc/core/scalar.hpp"
#include "adrc/core/status.hpp"
#include "adrc/core/unroll.hpp"

namespace adrc {
namespace core {
namespace detail {

// The controller's state: the ESO estimate, the last applied output, whether
// ADRC is engaged (it is after construction and reset), the rate limit.
template <typename T, unsigned NE, unsigned NU>
class EsoState {
 public:
  // Zero estimate, zero held output, engaged. The rate limit is kept.
  void reset() {
    for (unsigned i = 0; i < NE; ++i) xhat_[i] = T(0);
    for (unsigned i = 0; i < NU; ++i) u_hold_[i] = T(0);
    engaged_ = true;
    last_ = kOk;
  }
  // Initial estimate e(0) and held output u(0), engaged.
  void reset(const T (&xhat0)[NE], const T (&u0)[NU]) {
    for (unsigned i = 0; i < NE; ++i) xhat_[i] = xhat0[i];
    for (unsigned i = 0; i < NU; ++i) u_hold_[i] = u0[i];
    engaged_ = true;
    last_ = kOk;
  }
  const T (&state() const)[NE] { return xhat_; }
  // The last applied u: what the manual side starts from after disengage().
  const T (&held_output() const)[NU] { return u_hold_; }
  // The status of the last step, engage or track.
  Status last_status() const { return last_; }
  bool is_engaged() const { return engaged_; }
  // Hand-back (ADRC -> manual): step() then holds u and returns kDisengaged;
  // track() keeps the ESO on the applied manual u until engage().
  void disengage() { engaged_ = false; }
  // The largest change of input i per sample, du[i] > 0 (+Inf: none). False,
  // and no change, if one is NaN or not positive.
  bool set_rate_limit(const T (&du)[NU]) {
    for (unsigned i = 0; i < NU; ++i)
      if (!(du[i] > T(0))) return false;
    for (unsigned i = 0; i < NU; ++i) du_[i] = du[i];
    rate_ = true;
    return true;
  }
  void clear_rate_limit() { rate_ = false; }
  const T* rate_limit() const { return rate_ ? du_ : nullptr; }

 protected:
  EsoState() : rate_(false) {
    for (unsigned i = 0; i < NU; ++i) du_[i] = T(0);
    reset();
  }
  Status done(Status s) { return last_ = s; }
  T xhat_[NE];
  T u_hold_[NU];
  T du_[NU];
  bool rate_;
  bool engaged_;
  Status last_;
};

template <typename T, unsigned NU>
ADRC_CORE_INLINE Status hold(Status s, const T (&u_hold)[NU], T (&u)[NU]) {
  for (unsigned i = 0; i < NU; ++i) u[i] = u_hold[i];
  return s;
}

// x is the measured state error (eq. 23) or null. Skip: whether the sums skip
// the gains' structural zeros and ones (Sum, scalar.hpp): always for gains the
// compiler knows, else only with software floating point.
// du: the rate limit per sample or null. target: null for a step; for
// engage, the u the law is to reproduce (also the rate limit's reference).
// u_track: null, or the applied manual u the ESO is fed in place of the law's
// (track(): the law is not evaluated).
template <bool Skip, typename T, unsigned NX, unsigned NQ, unsigned NU, unsigned NY>
ADRC_CORE_INLINE Status eso_step(const Gains<T, NX, NQ, NU, NY>& g, T (&xhat)[NX + NQ], T (&u_hold)[NU],
                                 const T (&y)[NY], const T* x, T (&u)[NU], const T* du = nullptr,
                                 const T* target = nullptr, const T* u_track = nullptr) {
  constexpr unsigned NE = NX + NQ;
  bool ok = true;
  for_each_index<NY>([&](unsigned i) ADRC_CORE_LAMBDA_INLINE { ok = ok && in_range(y[i], g.y_min[i], g.y_max[i]); });
  if (!ok) return hold(kInputFault, u_hold, u);
  const bool measured = g.use_measured_state && x != nullptr;
  if (measured) {
    for_each_index<NX>([&](unsigned i) ADRC_CORE_LAMBDA_INLINE { ok = ok && in_range(x[i], g.x_min[i], g.x_max[i]); });
    if (!ok) return hold(kInputFault, u_hold, u);
  }

  T nu[NY];  // innovation y - Ct e
  for_each_index<NY>([&](unsigned i) ADRC_CORE_LAMBDA_INLINE {
    Sum<T, Skip> s(y[i]);
    for_each_index<NE>([&](unsigned j) ADRC_CORE_LAMBDA_INLINE { s.sub(g.Ct[i][j], xhat[j]); });
    nu[i] = s.value();
  });
  const bool current = g.form == EsoForm::current;
  T ec_buf[NE];  // the estimate the control law uses: e + M nu (current form), else e
  if (current)
    for_each_index<NE>([&](unsigned i) ADRC_CORE_LAMBDA_INLINE {
      Sum<T, Skip> s(xhat[i]);
      for_each_index<NY>([&](unsigned j) ADRC_CORE_LAMBDA_INLINE { s.add(g.M[i][j], nu[j]); });
      ec_buf[i] = s.value();
    });
  if (target != nullptr) {
    if (!current)
      for (unsigned i = 0; i < NE; ++i) ec_buf[i] = xhat[i];
    if (!absorb<T, NX, NQ, NU>(g.F, g.G, ec_buf, measured ? x : nullptr, target))
      return hold(kStateFault, u_hold, u);
  }
  const T (&ec)[NE] = current || target != nullptr ? ec_buf : xhat;
  T un[NU] = {};  // initialized for avr-gcc 5.4, which cannot see control_law fill it
  Status status = kOk;
  if (u_track != nullptr) {
    for (unsigned i = 0; i < NU; ++i) {
      if (!is_finite(u_track[i])) return hold(kInputFault, u_hold, u);
      un[i] = u_track[i];
    }
  } else {
    status = control_law<T, NX, NE, NU, Skip>(g.F, g.G, g.u_min, g.u_max, ec, measured ? x : nullptr, un);
    if (status & kStateFault) return hold(kStateFault, u_hold, u);
    if (du != nullptr) {  // rate limit around the last applied u, then the input limits again
      const T* prev = target != nullptr ? target : u_hold;
      for (unsigned i = 0; i < NU; ++i) {
        const T lo = prev[i] - du[i], hi = prev[i] + du[i];
        T v = un[i];
        if (less(v, lo)) {
          v = lo;
          status |= kRateLimited;
        } else if (less(hi, v)) {
          v = hi;
          status |= kRateLimited;
        }
        if (less(v, g.u_min[i])) v = g.u_min[i];  // only if prev was outside the limits
        if (less(g.u_max[i], v)) v = g.u_max[i];
        un[i] = v;
      }
    }
  }
  T next[NE];  // e+ = Phi e_c + Gam u + Lp nu, fed with the applied u
  for_each_index<NE>([&](unsigned i) ADRC_CORE_LAMBDA_INLINE {
    Sum<T, Skip> s;
    for_each_index<NE>([&](unsigned j) ADRC_CORE_LAMBDA_INLINE { s.add(g.Phi[i][j], ec[j]); });
    for_each_index<NU>([&](unsigned j) ADRC_CORE_LAMBDA_INLINE { s.add(g.Gam[i][j], un[j]); });
    if (!current) for_each_index<NY>([&](unsigned j) ADRC_CORE_LAMBDA_INLINE { s.add(g.Lp[i][j], nu[j]); });
    next[i] = s.value();
    ok = ok && is_finite(next[i]);
  });
  if (!ok) return hold(kStateFault, u_hold, u);
  for (unsigned i = 0; i < NE; ++i) xhat[i] = next[i];
  for (unsigned i = 0; i < NU; ++i) u[i] = u_hold[i] = un[i];
  return status;
}

}  // namespace detail
}  // namespace core
}  // namespace adrc
