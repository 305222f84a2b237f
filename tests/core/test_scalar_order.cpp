// core::less and core::in_range compare IEEE values through integer keys
// (scalar.hpp); the reference is the hardware's own floating-point <, over
// every pair of a set of edge values: signed zeros, subnormals, the smallest
// and largest normals, infinities, and values one ulp apart.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "adrc/core/scalar.hpp"

namespace {

namespace core = adrc::core;

template <typename T>
std::vector<T> edge_values() {
  using L = std::numeric_limits<T>;
  std::vector<T> base = {T(0), L::denorm_min(), L::min(), T(1e-30), T(0.5), T(1), T(2), T(10), L::max(),
                         L::infinity()};
  std::vector<T> out;
  for (T b : base)
    for (T v : {b, std::nextafter(b, T(0)), std::nextafter(b, L::infinity())}) {
      out.push_back(v);
      out.push_back(-v);
    }
  return out;
}

template <typename T>
void expect_order_as_hardware() {
  const auto vals = edge_values<T>();
  for (T a : vals)
    for (T b : vals) {
      EXPECT_EQ(core::less(a, b), a < b) << a << " < " << b;
      if (std::isfinite(a) && std::isfinite(b) && !(b < a)) {  // a valid range [a, b]
        for (T v : vals) EXPECT_EQ(core::in_range(v, a, b), std::isfinite(v) && a <= v && v <= b);
      }
    }
}

TEST(CoreScalarOrder, LessAndInRangeAgreeWithTheFloatCompare) {
  expect_order_as_hardware<float>();
  expect_order_as_hardware<double>();
}

TEST(CoreScalarOrder, SignedZerosAreEqualAndNaNIsNeverInRange) {
  EXPECT_FALSE(core::less(-0.0f, 0.0f));
  EXPECT_FALSE(core::less(0.0, -0.0));
  EXPECT_TRUE(core::in_range(-0.0f, 0.0f, 1.0f));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(core::in_range(nan, -1.0f, 1.0f));
  EXPECT_FALSE(core::in_range(-nan, -std::numeric_limits<float>::max(), std::numeric_limits<float>::max()));
  EXPECT_FALSE(core::in_range(std::numeric_limits<double>::quiet_NaN(), -1.0, 1.0));
}

}  // namespace
