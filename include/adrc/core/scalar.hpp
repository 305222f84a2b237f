// Scalar helpers the core needs, without the standard library (avr-libc and
// newlib builds use no <cmath>/<limits>).
//
// For float and double the tests look at the IEEE 754 bits (an integer AND and
// compare: on a chip without an FPU, such as the ATmega328P, a float compare is
// a library call of some 40 cycles, a subtraction about 100). Any other T uses
// the arithmetic forms. Where the target has the FPU for the type
// (detail::SoftFloat is false), compares and sums use the hardware instead: a
// branch per coefficient costs more there than the multiplication it saves.
// float and double are assumed IEEE 754 binary32 / binary64 (avr-gcc's double
// is binary32) with the same byte order as the integers of their size, true of
// every target the project builds for.
#pragma once

#if defined(__GNUC__)
#define ADRC_CORE_INLINE inline __attribute__((always_inline))
#else
#define ADRC_CORE_INLINE inline
#endif

namespace adrc {
namespace core {

namespace detail {

template <unsigned Size>
struct Ieee;
template <>
struct Ieee<4> {
  typedef __UINT32_TYPE__ Bits;
  typedef __INT32_TYPE__ Key;
  static constexpr Bits kExp = 0x7F800000u, kAbs = 0x7FFFFFFFu, kOne = 0x3F800000u;
};
template <>
struct Ieee<8> {
  typedef __UINT64_TYPE__ Bits;
  typedef __INT64_TYPE__ Key;
  static constexpr Bits kExp = 0x7FF0000000000000ull, kAbs = 0x7FFFFFFFFFFFFFFFull,
                        kOne = 0x3FF0000000000000ull;
};

// Whether T's arithmetic is done in software on this target: float and double
// on AVR (avr-gcc's double is binary32), and on an ARM core without an FPU for
// that size (__ARM_FP bit 2: single precision, bit 3: double).
template <typename T>
struct SoftFloat {
  static const bool value = false;
};
#if defined(__AVR__)
template <>
struct SoftFloat<float> {
  static const bool value = true;
};
template <>
struct SoftFloat<double> {
  static const bool value = true;
};
#elif defined(__arm__)
#if !defined(__ARM_FP) || !(__ARM_FP & 4)
template <>
struct SoftFloat<float> {
  static const bool value = true;
};
#endif
#if !defined(__ARM_FP) || !(__ARM_FP & 8)
template <>
struct SoftFloat<double> {
  static const bool value = true;
};
#endif
#endif

template <typename F>
ADRC_CORE_INLINE typename Ieee<sizeof(F)>::Bits bits(F x) {
  typename Ieee<sizeof(F)>::Bits b;
  __builtin_memcpy(&b, &x, sizeof b);
  return b;
}

}  // namespace detail

// Finite test that needs no libm. Generic T: x - x is 0 for finite x, NaN for
// +-Inf and NaN (IEEE 754 arithmetic; the core must not be built with
// -ffinite-math-only / -ffast-math, which would fold it to true). float and
// double: the exponent is not all ones.
template <typename T>
ADRC_CORE_INLINE bool is_finite(T x) {
  const T d = x - x;
  return d == d;
}
ADRC_CORE_INLINE bool is_finite(float x) {
  typedef detail::Ieee<sizeof(float)> I;
  return (detail::bits(x) & I::kExp) != I::kExp;
}
ADRC_CORE_INLINE bool is_finite(double x) {
  typedef detail::Ieee<sizeof(double)> I;
  return (detail::bits(x) & I::kExp) != I::kExp;
}

// c == 0 (either sign) and c == 1, for the sparse products below.
template <typename T>
ADRC_CORE_INLINE bool is_zero(T c) {
  return c == T(0);
}
ADRC_CORE_INLINE bool is_zero(float c) { return (detail::bits(c) & detail::Ieee<sizeof(float)>::kAbs) == 0; }
ADRC_CORE_INLINE bool is_zero(double c) { return (detail::bits(c) & detail::Ieee<sizeof(double)>::kAbs) == 0; }
template <typename T>
ADRC_CORE_INLINE bool is_one(T c) {
  return c == T(1);
}
ADRC_CORE_INLINE bool is_one(float c) { return detail::bits(c) == detail::Ieee<sizeof(float)>::kOne; }
ADRC_CORE_INLINE bool is_one(double c) { return detail::bits(c) == detail::Ieee<sizeof(double)>::kOne; }

template <typename T>
ADRC_CORE_INLINE T clamp(T v, T lo, T hi) {
  return v < lo ? lo : (v > hi ? hi : v);
}

namespace detail {
// A signed integer that orders non-NaN IEEE values as < does: the bits for a
// positive sign, minus the magnitude bits for a negative one (so -0 and +0
// are equal). Integer compares replace float compares on chips without an FPU.
template <typename F>
ADRC_CORE_INLINE typename Ieee<sizeof(F)>::Key order_key(F x) {
  typedef Ieee<sizeof(F)> I;
  typedef typename I::Key Key;
  const typename I::Bits b = bits(x);
  const Key mag = static_cast<Key>(b & I::kAbs);
  return (b & ~I::kAbs) ? static_cast<Key>(-mag) : mag;
}
}  // namespace detail

// a < b for values that are not NaN (the callers test finiteness first).
template <typename T>
ADRC_CORE_INLINE bool less(T a, T b) {
  return a < b;
}
ADRC_CORE_INLINE bool less(float a, float b) {
  return detail::SoftFloat<float>::value ? detail::order_key(a) < detail::order_key(b) : a < b;
}
ADRC_CORE_INLINE bool less(double a, double b) {
  return detail::SoftFloat<double>::value ? detail::order_key(a) < detail::order_key(b) : a < b;
}

// v is finite and lo <= v <= hi (lo, hi not NaN).
template <typename T>
ADRC_CORE_INLINE bool in_range(T v, T lo, T hi) {
  return is_finite(v) && !less(v, lo) && !less(hi, v);
}

// A sum of products c_j x_j that skips the work a structural coefficient does
// not need: c = 0 adds nothing, c = 1 adds x_j without a multiplication, and
// the first term starts the sum instead of being added to 0. For finite x_j
// the value is that of the plain loop s = 0; s += c_j x_j (x + 0 * y = x and
// 1 * y = y exactly), except that a sum that is zero may have the other sign.
// The gains of a sampled ESO are mostly such coefficients (Phi = I + A~ Ts,
// B~u and C~ = [C 0] are sparse), which roughly halves the step on a chip
// without an FPU. Skip says whether to skip: where it is free or pays, that
// is for coefficients the compiler knows (StaticController's gains fold
// away) or with software floating point. The default, for gains read at run
// time, skips only with software floating point: with an FPU every term is
// then a multiply-add without a branch (the same value, up to the sign of a
// zero).
template <typename T, bool Skip = detail::SoftFloat<T>::value>
class Sum {
 public:
  Sum() : s_(T(0)), any_(false) {}
  explicit Sum(T start) : s_(start), any_(true) {}
  ADRC_CORE_INLINE void add(T c, T x) {
    if (Skip && is_zero(c)) return;
    term(Skip && is_one(c) ? x : c * x);
  }
  ADRC_CORE_INLINE void sub(T c, T x) {
    if (Skip && is_zero(c)) return;
    const T p = Skip && is_one(c) ? x : c * x;
    if (any_)
      s_ -= p;
    else
      s_ = -p;
    any_ = true;
  }
  ADRC_CORE_INLINE void term(T p) {
    if (any_)
      s_ += p;
    else
      s_ = p;
    any_ = true;
  }
  T value() const { return s_; }

 private:
  T s_;
  bool any_;
};

}  // namespace core
}  // namespace adrc
