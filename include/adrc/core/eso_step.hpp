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
#pragma once

#include "adrc/core/control_law.hpp"
#include "adrc/core/gains.hpp"
#include "adrc/core/scalar.hpp"
#include "adrc/core/status.hpp"
#include "adrc/core/unroll.hpp"

namespace adrc {
namespace core {
namespace detail {

// The controller's state: the ESO estimate and the last applied output.
template <typename T, unsigned NE, unsigned NU>
class EsoState {
 public:
  // Zero estimate, zero held output.
  void reset() {
    for (unsigned i = 0; i < NE; ++i) xhat_[i] = T(0);
    for (unsigned i = 0; i < NU; ++i) u_hold_[i] = T(0);
  }
  // Initial estimate e(0) and held output u(0).
  void reset(const T (&xhat0)[NE], const T (&u0)[NU]) {
    for (unsigned i = 0; i < NE; ++i) xhat_[i] = xhat0[i];
    for (unsigned i = 0; i < NU; ++i) u_hold_[i] = u0[i];
  }
  const T (&state() const)[NE] { return xhat_; }
  const T (&held_output() const)[NU] { return u_hold_; }

 protected:
  EsoState() { reset(); }
  T xhat_[NE];
  T u_hold_[NU];
};

template <typename T, unsigned NU>
ADRC_CORE_INLINE Status hold(Status s, const T (&u_hold)[NU], T (&u)[NU]) {
  for (unsigned i = 0; i < NU; ++i) u[i] = u_hold[i];
  return s;
}

// x is the measured state error (eq. 23) or null. Skip: whether the sums skip
// the gains' structural zeros and ones (Sum, scalar.hpp): always for gains the
// compiler knows, else only with software floating point.
template <bool Skip, typename T, unsigned NX, unsigned NQ, unsigned NU, unsigned NY>
ADRC_CORE_INLINE Status eso_step(const Gains<T, NX, NQ, NU, NY>& g, T (&xhat)[NX + NQ], T (&u_hold)[NU],
                                 const T (&y)[NY], const T* x, T (&u)[NU]) {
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
  const T (&ec)[NE] = current ? ec_buf : xhat;
  T un[NU] = {};  // initialized for avr-gcc 5.4, which cannot see control_law fill it
  const Status status = control_law<T, NX, NE, NU, Skip>(g.F, g.G, g.u_min, g.u_max, ec, measured ? x : nullptr, un);
  if (status & kStateFault) return hold(kStateFault, u_hold, u);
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
