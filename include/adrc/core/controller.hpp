// The runtime error-based ADRC of the paper (eqs. 4-7), one step per sample.
// Header-only; no heap, no exceptions, no standard library. The same code runs
// in simulation and on the microcontroller.
//
// step() is detail::eso_step (eso_step.hpp): it validates the measurement,
// updates the ESO, computes u = sat(-F e_c - G x) and feeds the applied,
// saturated u back into the ESO; on a fault it holds the last good output
// (zero after reset). The gains are read at run time through a pointer;
// StaticController (static_controller.hpp) takes them as a compile-time
// constant instead.
#pragma once

#include "adrc/core/eso_step.hpp"
#include "adrc/core/gains.hpp"
#include "adrc/core/status.hpp"

namespace adrc {
namespace core {

template <typename T, unsigned NX, unsigned NQ, unsigned NU, unsigned NY>
class Controller : public detail::EsoState<T, NX + NQ, NU> {
 public:
  using GainsType = Gains<T, NX, NQ, NU, NY>;
  static constexpr unsigned NE = NX + NQ;

  explicit Controller(const GainsType& gains) : g_(&gains) {}

  // Output-feedback step: y is the measured output error y - C r.
  Status step(const T (&y)[NY], T (&u)[NU]) { return update(y, nullptr, u); }

  // Step with a measured state error x - r for the G term (eq. 23).
  Status step(const T (&y)[NY], const T (&x)[NX], T (&u)[NU]) { return update(y, x, u); }

  const GainsType& gains() const { return *g_; }

 private:
  Status update(const T (&y)[NY], const T* x, T (&u)[NU]) {
    return detail::eso_step<detail::SoftFloat<T>::value>(*g_, this->xhat_, this->u_hold_, y, x, u);
  }

  const GainsType* g_;
};

}  // namespace core
}  // namespace adrc
