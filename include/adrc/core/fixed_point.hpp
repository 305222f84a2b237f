// Q-format integer arithmetic of the fixed-point runtime core
// (docs/fixed_point.md), for chips without an FPU (ATmega328P).
//
// A real v held in Q format f is the int32 round(v * 2^f); f is chosen per
// quantity at design time (adrc design --emit-header --fixed-point). A gain g
// is an int16 mantissa m with g ~= m 2^-k. The product of a Q-fv value x and
// the gain, in Q fd, is x m 2^-(16 + R) with R = k - 16 + fv - fd, computed by
// mul<R> as floor(x m / 2^16) from two 16x16->32 multiplies (no 64-bit
// product: avr-gcc's int64 is slow), then a rounded right shift by R (or a
// saturating left shift by -R).
//
// Every operation is free of signed-overflow UB: sums use
// __builtin_add_overflow and saturate at the int32 limits, raising an
// overflow flag the caller turns into kStateFault; left shifts check the
// range first. Right shifts of negative values are arithmetic (GCC defines
// them so; C++20 requires it). Rounding: rshift<R> rounds half up,
// floor(x / 2^R + 1/2), error <= 1/2 ulp of the result.
//
// Header-only, no standard library, C++14 (avr-gcc 5.4).
#pragma once

#include "adrc/core/status.hpp"

namespace adrc {
namespace core {
namespace fixed {

typedef __INT32_TYPE__ q32;
typedef __UINT32_TYPE__ u32;
typedef __INT16_TYPE__ q16;
typedef __UINT16_TYPE__ u16;

constexpr q32 kMax = __INT32_MAX__;
constexpr q32 kMin = -kMax - 1;

// a + b and a - b, saturated at the int32 limits; ovf set on saturation.
inline q32 add(q32 a, q32 b, bool& ovf) {
  q32 r;
  if (__builtin_add_overflow(a, b, &r)) {
    ovf = true;
    return b < 0 ? kMin : kMax;
  }
  return r;
}

inline q32 sub(q32 a, q32 b, bool& ovf) {
  q32 r;
  if (__builtin_sub_overflow(a, b, &r)) {
    ovf = true;
    return b > 0 ? kMin : kMax;
  }
  return r;
}

// -a, saturated (-kMin is kMax).
inline q32 neg(q32 a, bool& ovf) {
  if (a == kMin) {
    ovf = true;
    return kMax;
  }
  return -a;
}

namespace detail {

template <int S, bool Right = (S > 0), bool Zero = (S == 0)>
struct Shift;

template <int S>
struct Shift<S, false, true> {
  static q32 apply(q32 x, bool&) { return x; }
};

// Right by S, rounding half up: with t = floor(x / 2^(S-1)),
// floor(x / 2^S + 1/2) = floor((t + 1) / 2) = (t >> 1) + (t & 1) (one
// variable-length shift on AVR instead of two; no overflow at kMax).
template <int S>
struct Shift<S, true, false> {
  static_assert(S <= 31, "right shift of more than 31 bits");
  static q32 apply(q32 x, bool&) {
    const q32 t = x >> (S - 1);
    return (t >> 1) + (t & 1);
  }
};

// Left by -S, saturating: exact when |x| 2^-S fits in int32.
template <int S>
struct Shift<S, false, false> {
  static_assert(S >= -30, "left shift of more than 30 bits");
  static q32 apply(q32 x, bool& ovf) {
    constexpr q32 hi = kMax >> -S, lo = kMin >> -S;
    if (x > hi) {
      ovf = true;
      return kMax;
    }
    if (x < lo) {
      ovf = true;
      return kMin;
    }
    return x * (q32(1) << -S);
  }
};

}  // namespace detail

// x 2^-S: from Q f to Q (f - S). S > 0 rounds half up, S < 0 saturates.
template <int S>
inline q32 shift(q32 x, bool& ovf) {
  return detail::Shift<S>::apply(x, ovf);
}

// floor(x m / 2^16), exactly: with x = xh 2^16 + xl (xl in [0, 2^16)),
// x m = xh m 2^16 + xl m, and the floor of the second part alone carries.
// |xh m| <= 2^30 and |xl m| < 2^31: both fit int32, so does the sum.
inline q32 mul16(q32 x, q16 m) {
  const q16 xh = static_cast<q16>(x >> 16);
  const u16 xl = static_cast<u16>(static_cast<u32>(x) & 0xFFFFu);
  const q32 hi = static_cast<q32>(xh) * m;
  const q32 lo = static_cast<q32>(xl) * m;
  return hi + (lo >> 16);
}

// The product x m 2^-(16 + R): R > 0 rounds (total error < 1 ulp of the
// result), R = 0 floors (error < 1 ulp), R < 0 floors then shifts left
// (error < 2^-R ulp, saturating).
template <int R>
inline q32 mul(q32 x, q16 m, bool& ovf) {
  return shift<R>(mul16(x, m), ovf);
}

// x clamped to [lo, hi]; kSaturated in st if it clamped.
inline q32 clamp(q32 x, q32 lo, q32 hi, Status& st) {
  if (x < lo) {
    st = static_cast<Status>(st | kSaturated);
    return lo;
  }
  if (x > hi) {
    st = static_cast<Status>(st | kSaturated);
    return hi;
  }
  return x;
}

// 2^f as a floating value, |f| <= 62 (exact).
template <typename T>
inline T pow2(int f) {
  T p = T(1);
  for (int i = 0; i < f; ++i) p *= T(2);
  for (int i = 0; i > f; --i) p /= T(2);
  return p;
}

// Conversions for tests and float-side glue (not the hot path):
// v in Q f, rounded to nearest (halves away from zero) and saturated at the
// int32 limits; NaN gives the int32 minimum, which is outside every range a
// generated header admits (the Q formats keep a factor 2 of headroom), so a
// NaN measurement raises kInputFault.
template <typename T>
inline q32 from_real(T v, int f) {
  const T s = v * pow2<T>(f);
  if (!(s == s)) return kMin;
  const T r = s >= T(0) ? s + T(0.5) : s - T(0.5);  // truncation of r rounds s
  if (r >= T(2147483648.0)) return kMax;
  if (r <= T(-2147483648.0)) return kMin;
  return static_cast<q32>(r);
}

// The real value of x in Q f.
template <typename T>
inline T to_real(q32 x, int f) {
  return static_cast<T>(x) / pow2<T>(f);
}

}  // namespace fixed
}  // namespace core
}  // namespace adrc
