// step() must never allocate: the global allocation functions are replaced
// for this test binary and count every call while the controller runs.
//
// The replacements pair operator new with malloc and operator delete with
// free. GCC 12 at -O2 (the asan preset) inlines GoogleTest's new/delete of a
// test object into them, sees free() of a pointer from operator new, and warns
// -Wmismatched-new-delete: a false positive for a replaced global allocator.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <limits>
#include <new>

#include "adrc/core/controller.hpp"

namespace {
std::atomic<long> g_allocations{0};
}

void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace {

TEST(CoreNoAllocation, StepAllocatesNothing) {
  using C = adrc::core::Controller<double, 2, 1, 1, 1>;
  const double inf = std::numeric_limits<double>::infinity();
  C::GainsType g{};
  g.form = adrc::core::EsoForm::current;
  for (unsigned i = 0; i < 3; ++i) g.Phi[i][i] = 1.0;
  g.M[0][0] = 0.1;
  g.Ct[0][0] = 1.0;
  g.F[0][0] = 0.5;
  g.u_min[0] = -10;
  g.u_max[0] = 10;
  g.y_min[0] = g.x_min[0] = g.x_min[1] = -inf;
  g.y_max[0] = g.x_max[0] = g.x_max[1] = inf;
  C c(g);
  double u[1];
  // The counter must see allocations at all, or the test could not fail.
  const long before_probe = g_allocations.load();
  void* volatile probe = ::operator new(16);
  ::operator delete(probe);
  ASSERT_EQ(g_allocations.load(), before_probe + 1);

  const long before = g_allocations.load();
  for (int k = 0; k < 10000; ++k) {
    const double y[1] = {0.001 * k};
    c.step(y, u);
    const double nan[1] = {std::numeric_limits<double>::quiet_NaN()};
    c.step(nan, u);  // the fault path too
  }
  EXPECT_EQ(g_allocations.load(), before);
}

}  // namespace
