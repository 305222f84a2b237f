// The runtime error-based ADRC of the paper (eqs. 4-7), one step per sample.
// Header-only; no heap, no exceptions, no standard library. The same code runs
// in simulation and on the microcontroller.
//
// step() is detail::eso_step (eso_step.hpp): it validates the measurement,
// updates the ESO, computes u = sat(-F e_c - G x) and feeds the applied,
// saturated u back into the ESO; on a fault it holds the last good output
// (zero after reset). The gains are read at run time through a pointer;
// StaticController (static_controller.hpp) takes them as a compile-time
// constant instead. engage/track/disengage, the rate limit (runtime_api.hpp)
// and switch_gains, the scheduled gain set switched bumplessly, are issue 27's.
#pragma once

#include "adrc/core/eso_step.hpp"
#include "adrc/core/runtime_api.hpp"
#include "adrc/core/gains.hpp"
#include "adrc/core/status.hpp"

namespace adrc {
namespace core {

template <typename T, unsigned NX, unsigned NQ, unsigned NU, unsigned NY>
class Controller : public detail::RuntimeApi<Controller<T, NX, NQ, NU, NY>, T, NX, NX + NQ, NU, NY> {
 public:
  using GainsType = Gains<T, NX, NQ, NU, NY>;
  static constexpr unsigned NE = NX + NQ;

  explicit Controller(const GainsType& gains) : g_(&gains) {}

  const GainsType& gains() const { return *g_; }

  // A scheduled gain set (same dimensions, e.g. one per operating point),
  // switched at this sample in place of step(): the new gains' engage with
  // the last applied u as target, so u is continuous across the switch
  // within engage's bound (bumpless.hpp). The ESO state keeps its meaning
  // (the coordinates of eq. 3 are the same). On a fault the old gains stay.
  Status switch_gains(const GainsType& gains, const T (&y)[NY], T (&u)[NU]) { return switch_impl(gains, y, nullptr, u); }
  Status switch_gains(const GainsType& gains, const T (&y)[NY], const T (&x)[NX], T (&u)[NU]) {
    return switch_impl(gains, y, x, u);
  }

 private:
  friend class detail::RuntimeApi<Controller, T, NX, NE, NU, NY>;
  Status run(const T (&y)[NY], const T* x, T (&u)[NU], const T* du, const T* target, const T* u_track) {
    return detail::eso_step<detail::SoftFloat<T>::value>(*g_, this->xhat_, this->u_hold_, y, x, u, du, target,
                                                         u_track);
  }
  Status switch_impl(const GainsType& gains, const T (&y)[NY], const T* x, T (&u)[NU]) {
    const GainsType* old = g_;
    T target[NU];
    for (unsigned i = 0; i < NU; ++i) target[i] = this->u_hold_[i];
    g_ = &gains;
    const Status s = this->engage_impl(y, x, target, u);
    if (is_fault(s)) g_ = old;
    return s;
  }

  const GainsType* g_;
};

}  // namespace core
}  // namespace adrc
