// The Q arithmetic of the fixed-point core (fixed_point.hpp) against closed
// forms computed in 64-bit integers: saturating sums at the int32 limits,
// rounded and saturating shifts, the exact floor of the split 16x32 product
// and the rounded mul<R>,
// and the float conversions. Exact equality throughout: every operation is
// specified bit for bit. The asan preset runs these with UBSan, which checks
// that no signed overflow or bad shift happens on the way.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "adrc/core/fixed_point.hpp"

namespace fx = adrc::core::fixed;

namespace {

constexpr std::int64_t kMax = 2147483647, kMin = -2147483648LL;

std::int64_t sat(std::int64_t v) { return v > kMax ? kMax : v < kMin ? kMin : v; }

// floor(v / 2^s) for any sign, by exact integer arithmetic.
std::int64_t floor_div(std::int64_t v, int s) {
  const std::int64_t d = std::int64_t(1) << s;
  std::int64_t q = v / d;
  if (v % d != 0 && v < 0) --q;
  return q;
}

// Values at and near the limits, powers of two and random ones.
std::vector<std::int32_t> samples() {
  std::vector<std::int32_t> v{0, 1, -1, 2, -2, 3, -3, 32767, -32768, 65535, 65536, -65536, -65537,
                              static_cast<std::int32_t>(kMax), static_cast<std::int32_t>(kMin),
                              static_cast<std::int32_t>(kMax - 1), static_cast<std::int32_t>(kMin + 1)};
  for (int s = 0; s < 31; ++s) {
    v.push_back(std::int32_t(1) << s);
    v.push_back(-(std::int32_t(1) << s));
    v.push_back((std::int32_t(1) << s) + 1);
    v.push_back(-(std::int32_t(1) << s) - 1);
  }
  std::mt19937 rng(7);
  std::uniform_int_distribution<std::int32_t> d(std::numeric_limits<std::int32_t>::min(),
                                                std::numeric_limits<std::int32_t>::max());
  for (int i = 0; i < 2000; ++i) v.push_back(d(rng));
  return v;
}

TEST(FixedPoint, SaturatingAddSubNegMatchTheClampedExactSum) {
  const auto v = samples();
  for (std::size_t i = 0; i < v.size(); i += 7)
    for (std::size_t j = 0; j < v.size(); j += 5) {
      const std::int64_t a = v[i], b = v[j];
      bool o1 = false, o2 = false;
      EXPECT_EQ(fx::add(v[i], v[j], o1), sat(a + b)) << a << " + " << b;
      EXPECT_EQ(o1, sat(a + b) != a + b);
      EXPECT_EQ(fx::sub(v[i], v[j], o2), sat(a - b)) << a << " - " << b;
      EXPECT_EQ(o2, sat(a - b) != a - b);
    }
  bool ovf = false;
  EXPECT_EQ(fx::neg(fx::kMin, ovf), fx::kMax);
  EXPECT_TRUE(ovf);
  ovf = false;
  EXPECT_EQ(fx::neg(fx::kMax, ovf), -fx::kMax);
  EXPECT_EQ(fx::neg(-5, ovf), 5);
  EXPECT_FALSE(ovf);
  // The flag is sticky: a later good sum does not clear it.
  ovf = false;
  fx::add(fx::kMax, 1, ovf);
  fx::add(1, 1, ovf);
  EXPECT_TRUE(ovf);
}

template <int S>
void check_right_shift(const std::vector<std::int32_t>& v) {
  for (std::int32_t x : v) {
    bool ovf = false;
    // floor(x / 2^S + 1/2) = floor((2x + 2^S) / 2^(S+1)): round half up.
    const std::int64_t want = floor_div(2 * std::int64_t(x) + (std::int64_t(1) << S), S + 1);
    EXPECT_EQ(fx::shift<S>(x, ovf), want) << x << " >> " << S;
    EXPECT_FALSE(ovf);
  }
}

template <int S>
void check_left_shift(const std::vector<std::int32_t>& v) {
  for (std::int32_t x : v) {
    bool ovf = false;
    const std::int64_t exact = std::int64_t(x) * (std::int64_t(1) << -S);
    EXPECT_EQ(fx::shift<S>(x, ovf), sat(exact)) << x << " << " << -S;
    EXPECT_EQ(ovf, sat(exact) != exact);
  }
}

TEST(FixedPoint, ShiftsRoundHalfUpRightAndSaturateLeft) {
  const auto v = samples();
  check_right_shift<1>(v);
  check_right_shift<2>(v);
  check_right_shift<7>(v);
  check_right_shift<16>(v);
  check_right_shift<30>(v);
  check_right_shift<31>(v);
  check_left_shift<-1>(v);
  check_left_shift<-5>(v);
  check_left_shift<-30>(v);
  bool ovf = false;
  EXPECT_EQ(fx::shift<0>(fx::kMin, ovf), fx::kMin);
  // Halves: 3/2 -> 2, -3/2 -> -1 (up), 5/4 -> 1, -5/4 -> -1.
  EXPECT_EQ(fx::shift<1>(3, ovf), 2);
  EXPECT_EQ(fx::shift<1>(-3, ovf), -1);
  EXPECT_EQ(fx::shift<2>(5, ovf), 1);
  EXPECT_EQ(fx::shift<2>(-5, ovf), -1);
  EXPECT_FALSE(ovf);
}

template <int R>
void check_mul(const std::vector<std::int32_t>& v, const std::vector<std::int16_t>& ms) {
  for (std::size_t i = 0; i < v.size(); i += 3)
    for (std::int16_t m : ms) {
      const std::int64_t p = std::int64_t(v[i]) * m;
      const std::int64_t f = floor_div(p, 16);
      ASSERT_EQ(fx::mul16(v[i], m), f) << v[i] << " * " << m;
      bool ovf = false;
      const std::int64_t scale = std::int64_t(1) << (R < 0 ? -R : 0);  // 2^-R for R < 0
      std::int64_t want;
      if (R > 0)
        want = floor_div(f + (std::int64_t(1) << (R > 0 ? R - 1 : 0)), R);  // p rounded half up by R bits
      else
        want = sat(f * scale);
      EXPECT_EQ(fx::mul<R>(v[i], m, ovf), want) << v[i] << " * " << m << ", R = " << R;
      EXPECT_EQ(ovf, R < 0 && want != f * scale);
      // The stated error bound against the exact product x m 2^-(16 + R):
      // < 1/2 + 2^-R ulp for R > 0, < 1 for R = 0, < 2^-R ulp for R < 0
      // (when not saturated).
      if (!ovf) {
        const long double exact = static_cast<long double>(p) / std::ldexp(1.0L, 16 + R);
        EXPECT_LT(std::fabs(static_cast<long double>(want) - exact),
                  R > 0 ? 0.5L + std::ldexp(1.0L, -R) : std::ldexp(1.0L, -R));
      }
    }
}

TEST(FixedPoint, SplitProductIsTheExactFloorWithoutSixtyFourBits) {
  const auto v = samples();
  std::vector<std::int16_t> ms{0, 1, -1, 2, -2, 32767, -32768, -32767, 16384, -16384, 12345, -23456};
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> d(-32768, 32767);
  for (int i = 0; i < 40; ++i) ms.push_back(static_cast<std::int16_t>(d(rng)));
  check_mul<0>(v, ms);
  check_mul<1>(v, ms);
  check_mul<9>(v, ms);
  check_mul<15>(v, ms);
  check_mul<30>(v, ms);
  check_mul<-1>(v, ms);
  check_mul<-3>(v, ms);
}

TEST(FixedPoint, ClampFlagsSaturation) {
  adrc::core::Status st = adrc::core::kOk;
  EXPECT_EQ(fx::clamp(5, -10, 10, st), 5);
  EXPECT_EQ(st, adrc::core::kOk);
  EXPECT_EQ(fx::clamp(fx::kMax, -10, 10, st), 10);
  EXPECT_EQ(st, adrc::core::kSaturated);
  st = adrc::core::kOk;
  EXPECT_EQ(fx::clamp(fx::kMin, -10, 10, st), -10);
  EXPECT_EQ(st, adrc::core::kSaturated);
}

TEST(FixedPoint, ConversionsRoundToNearestAndSaturate) {
  // 2^-4 steps: 0.03125 is half an ulp of Q4 -> away from zero.
  EXPECT_EQ(fx::from_real(1.0, 4), 16);
  EXPECT_EQ(fx::from_real(0.03125, 4), 1);
  EXPECT_EQ(fx::from_real(-0.03125, 4), -1);
  EXPECT_EQ(fx::from_real(0.0312, 4), 0);
  EXPECT_EQ(fx::from_real(-1.5, 0), -2);
  EXPECT_EQ(fx::from_real(1e12, 0), fx::kMax);
  EXPECT_EQ(fx::from_real(-1e12, 0), fx::kMin);
  EXPECT_EQ(fx::from_real(2147483647.4, 0), fx::kMax);
  EXPECT_EQ(fx::from_real(-2147483648.4, 0), fx::kMin);
  EXPECT_EQ(fx::from_real(std::numeric_limits<double>::infinity(), 3), fx::kMax);
  // NaN maps to the int32 minimum, which no generated y range admits.
  EXPECT_EQ(fx::from_real(std::numeric_limits<double>::quiet_NaN(), 3), fx::kMin);
  EXPECT_EQ(fx::from_real(std::numeric_limits<float>::quiet_NaN(), 3), fx::kMin);
  EXPECT_EQ(fx::from_real(0.75f, 2), 3);
  EXPECT_EQ(fx::to_real<double>(-3, 2), -0.75);
  EXPECT_EQ(fx::to_real<double>(fx::kMin, 31), -1.0);
  EXPECT_EQ(fx::to_real<double>(5, -2), 20.0);
  // Round trip is exact for values on the grid.
  for (int f = 0; f <= 30; f += 5)
    for (std::int32_t x : {0, 1, -1, 123456, -98765, 2147483647})
      EXPECT_EQ(fx::from_real(fx::to_real<double>(x, f), f), x) << x << " Q" << f;
}

}  // namespace
