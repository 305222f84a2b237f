// The runtime error-based ADRC of the paper (eqs. 4-7), one step per sample.
// Header-only; no heap, no exceptions, no standard library. The same code runs
// in simulation and on the microcontroller.
//
// step() validates the measurement, updates the ESO, computes
// u = sat(-F e_c - G x) and feeds the applied, saturated u back into the ESO.
// A non-finite or out-of-range measurement, or an update that would turn the
// state or u non-finite, leaves the state untouched, holds the last good
// output (zero after reset) and raises a fault bit in the returned status.
#pragma once

#include "adrc/core/control_law.hpp"
#include "adrc/core/gains.hpp"
#include "adrc/core/scalar.hpp"
#include "adrc/core/status.hpp"

namespace adrc {
namespace core {

template <typename T, unsigned NX, unsigned NQ, unsigned NU, unsigned NY>
class Controller {
 public:
  using GainsType = Gains<T, NX, NQ, NU, NY>;
  static constexpr unsigned NE = NX + NQ;

  explicit Controller(const GainsType& gains) : g_(&gains) { reset(); }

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

  // Output-feedback step: y is the measured output error y - C r.
  Status step(const T (&y)[NY], T (&u)[NU]) { return update(y, nullptr, u); }

  // Step with a measured state error x - r for the G term (eq. 23).
  Status step(const T (&y)[NY], const T (&x)[NX], T (&u)[NU]) { return update(y, x, u); }

  const T (&state() const)[NE] { return xhat_; }
  const T (&held_output() const)[NU] { return u_hold_; }
  const GainsType& gains() const { return *g_; }

 private:
  static bool in_range(T v, T lo, T hi) { return is_finite(v) && !(v < lo) && !(v > hi); }

  Status hold(Status s, T (&u)[NU]) const {
    for (unsigned i = 0; i < NU; ++i) u[i] = u_hold_[i];
    return s;
  }

  Status update(const T (&y)[NY], const T* x, T (&u)[NU]) {
    const GainsType& g = *g_;
    for (unsigned i = 0; i < NY; ++i)
      if (!in_range(y[i], g.y_min[i], g.y_max[i])) return hold(kInputFault, u);
    const bool measured = g.use_measured_state && x != nullptr;
    if (measured)
      for (unsigned i = 0; i < NX; ++i)
        if (!in_range(x[i], g.x_min[i], g.x_max[i])) return hold(kInputFault, u);

    // The sums skip structural zeros and ones of the gains (Sum, scalar.hpp).
    T nu[NY];  // innovation y - Ct e
    for (unsigned i = 0; i < NY; ++i) {
      Sum<T> s(y[i]);
      for (unsigned j = 0; j < NE; ++j) s.sub(g.Ct[i][j], xhat_[j]);
      nu[i] = s.value();
    }
    const bool current = g.form == EsoForm::current;
    T ec_buf[NE];  // the estimate the control law uses: e + M nu (current form), else e
    if (current)
      for (unsigned i = 0; i < NE; ++i) {
        Sum<T> s(xhat_[i]);
        for (unsigned j = 0; j < NY; ++j) s.add(g.M[i][j], nu[j]);
        ec_buf[i] = s.value();
      }
    const T (&ec)[NE] = current ? ec_buf : xhat_;
    T un[NU] = {};  // initialized for avr-gcc 5.4, which cannot see control_law fill it
    const Status status = control_law<T, NX, NE, NU>(g.F, g.G, g.u_min, g.u_max, ec, measured ? x : nullptr, un);
    if (status & kStateFault) return hold(kStateFault, u);
    T next[NE];  // e+ = Phi e_c + Gam u + Lp nu, fed with the applied u
    for (unsigned i = 0; i < NE; ++i) {
      Sum<T> s;
      for (unsigned j = 0; j < NE; ++j) s.add(g.Phi[i][j], ec[j]);
      for (unsigned j = 0; j < NU; ++j) s.add(g.Gam[i][j], un[j]);
      if (!current)
        for (unsigned j = 0; j < NY; ++j) s.add(g.Lp[i][j], nu[j]);
      const T v = s.value();
      if (!is_finite(v)) return hold(kStateFault, u);
      next[i] = v;
    }
    for (unsigned i = 0; i < NE; ++i) xhat_[i] = next[i];
    for (unsigned i = 0; i < NU; ++i) u[i] = u_hold_[i] = un[i];
    return status;
  }

  const GainsType* g_;
  T xhat_[NE];
  T u_hold_[NU];
};

}  // namespace core
}  // namespace adrc
