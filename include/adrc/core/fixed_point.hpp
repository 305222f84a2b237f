// Q-format integer arithmetic of the fixed-point runtime core
// (docs/fixed_point.md), for chips without an FPU (ATmega328P).
//
// A real v held in Q format f is the int32 round(v * 2^f); f is chosen per
// quantity at design time (adrc design --emit-header --fixed-point). A gain g
// is an int16 mantissa m with g ~= m 2^-k. The product of a Q-fv value x and
// the gain, in Q fd, is x m 2^-(16 + R) with R = k - 16 + fv - fd, computed by
// mul<R> as floor(x m / 2^16) (no 64-bit product: avr-gcc's int64 is slow;
// on AVR eight 8x8 MULs in assembly), then a floor right shift by R (or a
// saturating left shift by -R).
//
// Every operation is free of signed-overflow UB: sums use
// __builtin_add_overflow and saturate at the int32 limits, raising an
// overflow flag the caller turns into kStateFault; left shifts check the
// range first. Right shifts of negative values are arithmetic (GCC defines
// them so; C++20 requires it). Rounding: shift<S> rounds half up,
// floor(x / 2^S + 1/2), error <= 1/2 ulp of the result; so does mul<R>
// for R > 0, after the exact floor at 2^-16 (errors at mul below).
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

// x >> N (arithmetic). On AVR, avr-gcc emits a bit loop for a 32-bit shift
// that is not 8, 16 or 24; split into byte moves plus a short loop (the
// empty asm keeps the compiler from merging the parts again).
template <int N, bool Big = (N >= 16), bool Mid = (N >= 8)>
struct Sar {
  static q32 apply(q32 x) { return x >> N; }
};
template <int N, bool Mid>
struct Sar<N, true, Mid> {
  static q32 apply(q32 x) {
    q32 t = x >> 16;
#if defined(__AVR__)
    __asm__("" : "+r"(t));
#endif
    return Sar<N - 16>::apply(t);
  }
};
template <int N>
struct Sar<N, false, true> {
  static q32 apply(q32 x) {
    q32 t = x >> 8;
#if defined(__AVR__)
    __asm__("" : "+r"(t));
#endif
    return Sar<N - 8>::apply(t);
  }
};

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
    const q32 t = Sar<S - 1>::apply(x);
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
inline q32 mul16_portable(q32 x, q16 m) {
  const q16 xh = static_cast<q16>(x >> 16);
  const u16 xl = static_cast<u16>(static_cast<u32>(x) & 0xFFFFu);
  const q32 hi = static_cast<q32>(xh) * m;
  const q32 lo = static_cast<q32>(xl) * m;
  return hi + (lo >> 16);
}

#if defined(__AVR__) && defined(__AVR_HAVE_MUL__)
// The same on the AVR's 8x8 multiplier: the eight byte products of x m
// (signed top bytes with MULS/MULSU, their sign extension from the carry,
// which each MUL sets to bit 15 of its product) summed into bytes 1..5 of
// the 48-bit product; bytes 2..5 are floor(x m / 2^16). Byte 0 never
// carries. bench_fixed.cpp checks it against mul16_portable in simavr.
inline q32 mul16(q32 x, q16 m) {
  q32 r;
  unsigned char a1, t, z;
  __asm__(
      "clr %[z]\n\t"
      "mul %A[x], %A[m]\n\t"  // x0 m0 -> bytes 0, 1
      "mov %[a1], r1\n\t"
      "mul %C[x], %A[m]\n\t"  // x2 m0 -> bytes 2, 3
      "movw %A[r], r0\n\t"
      "muls %D[x], %B[m]\n\t"  // x3 m1 -> bytes 4, 5
      "movw %C[r], r0\n\t"
      "mul %B[x], %A[m]\n\t"  // x1 m0 -> bytes 1, 2
      "add %[a1], r0\n\t"
      "adc %A[r], r1\n\t"
      "adc %B[r], %[z]\n\t"
      "adc %C[r], %[z]\n\t"
      "adc %D[r], %[z]\n\t"
      "mulsu %D[x], %A[m]\n\t"  // x3 m0 -> bytes 3, 4 (+ sign)
      "sbc %[t], %[t]\n\t"
      "add %B[r], r0\n\t"
      "adc %C[r], r1\n\t"
      "adc %D[r], %[t]\n\t"
      "mulsu %B[m], %A[x]\n\t"  // m1 x0 -> bytes 1, 2 (+ sign)
      "sbc %[t], %[t]\n\t"
      "add %[a1], r0\n\t"
      "adc %A[r], r1\n\t"
      "adc %B[r], %[t]\n\t"
      "adc %C[r], %[t]\n\t"
      "adc %D[r], %[t]\n\t"
      "mulsu %B[m], %B[x]\n\t"  // m1 x1 -> bytes 2, 3 (+ sign)
      "sbc %[t], %[t]\n\t"
      "add %A[r], r0\n\t"
      "adc %B[r], r1\n\t"
      "adc %C[r], %[t]\n\t"
      "adc %D[r], %[t]\n\t"
      "mulsu %B[m], %C[x]\n\t"  // m1 x2 -> bytes 3, 4 (+ sign)
      "sbc %[t], %[t]\n\t"
      "add %B[r], r0\n\t"
      "adc %C[r], r1\n\t"
      "adc %D[r], %[t]\n\t"
      "clr __zero_reg__"
      : [r] "=&r"(r), [a1] "=&r"(a1), [t] "=&r"(t), [z] "=&r"(z)
      : [x] "a"(x), [m] "a"(m));
  return r;
}
#else
inline q32 mul16(q32 x, q16 m) { return mul16_portable(x, m); }
#endif

// The product x m 2^-(16 + R). R > 0: p = floor(x m / 2^16) rounded half up
// by R bits, floor((p + 2^(R-1)) / 2^R) (|p| <= 2^30, so p + 2^(R-1) cannot
// overflow): error < 1/2 + 2^-R ulp of the result. R = 0: p, error < 1 ulp.
// R < 0: p shifted left, error < 2^-R ulp, saturating.
namespace detail {
template <int R, bool Left = (R < 0), bool Zero = (R == 0)>
struct Mul {
  static q32 apply(q32 x, q16 m, bool&) { return Sar<R>::apply(mul16(x, m) + (q32(1) << (R - 1))); }
};
template <int R>
struct Mul<R, false, true> {
  static q32 apply(q32 x, q16 m, bool&) { return mul16(x, m); }
};
template <int R>
struct Mul<R, true, false> {
  static q32 apply(q32 x, q16 m, bool& ovf) { return shift<R>(mul16(x, m), ovf); }
};
}  // namespace detail

template <int R>
inline q32 mul(q32 x, q16 m, bool& ovf) {
  return detail::Mul<R>::apply(x, m, ovf);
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
