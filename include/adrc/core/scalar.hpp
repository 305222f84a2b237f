// Scalar helpers the core needs, without the standard library (avr-libc and
// newlib builds use no <cmath>/<limits>).
#pragma once

namespace adrc {
namespace core {

// Finite test that needs no libm: x - x is 0 for finite x, NaN for +-Inf and
// NaN. Valid under IEEE 754 arithmetic (the core must not be built with
// -ffinite-math-only / -ffast-math, which would fold it to true).
template <typename T>
inline bool is_finite(T x) {
  const T d = x - x;
  return d == d;
}

template <typename T>
inline T clamp(T v, T lo, T hi) {
  return v < lo ? lo : (v > hi ? hi : v);
}

}  // namespace core
}  // namespace adrc
