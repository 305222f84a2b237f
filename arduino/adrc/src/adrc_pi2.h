// The IWP's wheel-speed loop, eq. (24) of Kang, Paek & Rim (2022), sampled:
// the ADRC's output u is the commanded wheel acceleration, integrated into a
// speed reference; a PI^2 controller turns the speed error into the motor
// current command
//
//   omega_ref += Ts u,   e = omega_ref - omega,
//   i* = k_p e + k_i z1 + k_ii z2,   z1 += Ts e,   z2 += Ts z1   (forward Euler)
//
// the discretization of the continuous loop simulated in
// include/adrc/sim/plants/iwp.hpp. i* is clamped to [-i_max, i_max]; while it
// is clamped the integrators hold (conditional integration, anti-windup).
// A non-finite u or omega leaves the state untouched and returns i* = 0.
// Header-only, C++11, float; no heap, no standard library.
#ifndef ADRC_ARDUINO_ADRC_PI2_H
#define ADRC_ARDUINO_ADRC_PI2_H

#include "adrc/core/scalar.hpp"

namespace adrc {
namespace iwp {

struct Pi2Gains {
  float Ts;     // [s]
  float k_p;    // [A s/rad]
  float k_i;    // [A/rad]
  float k_ii;   // [A/(rad s)]
  float i_max;  // [A], > 0
};

// Section 3.2.1's gains at 1 ms; i_max is the motor driver's limit.
inline Pi2Gains paper_pi2_gains(float Ts, float i_max) {
  Pi2Gains g = {Ts, 1.797f, 31.399f, 0.5f, i_max};
  return g;
}

class Pi2SpeedLoop {
 public:
  explicit Pi2SpeedLoop(const Pi2Gains& g) : g_(g) { reset(); }
  void reset() { omega_ref_ = z1_ = z2_ = 0.0f; }

  // u: commanded wheel acceleration [rad/s^2]; omega: measured wheel speed
  // relative to the body [rad/s]. Returns the current command [A].
  float step(float u, float omega) {
    if (!core::is_finite(u) || !core::is_finite(omega)) return 0.0f;
    const float ref = omega_ref_ + g_.Ts * u;
    const float e = ref - omega;
    const float raw = g_.k_p * e + g_.k_i * z1_ + g_.k_ii * z2_;
    const float i = core::clamp(raw, -g_.i_max, g_.i_max);
    omega_ref_ = ref;
    if (i == raw) {  // integrate only while unsaturated
      z2_ += g_.Ts * z1_;
      z1_ += g_.Ts * e;
    }
    return i;
  }

  float omega_ref() const { return omega_ref_; }

 private:
  Pi2Gains g_;
  float omega_ref_, z1_, z2_;
};

}  // namespace iwp
}  // namespace adrc

#endif
