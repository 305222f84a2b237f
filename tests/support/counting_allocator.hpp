// Replaces the global allocation functions of the test binary that includes
// it (include it in exactly one translation unit per binary): they count every
// call in adrc_test::allocations() and otherwise behave as the default ones
// (malloc/free). For the tests that a hot path allocates nothing.
//
// GCC 12 at -O2 (the asan preset) inlines GoogleTest's new/delete of a test
// object into them, sees free() of a pointer from operator new, and warns
// -Wmismatched-new-delete: a false positive for a replaced global allocator.
#pragma once
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif

#include <atomic>
#include <cstdlib>
#include <new>

namespace adrc_test {
inline std::atomic<long>& allocations() {
  static std::atomic<long> count{0};
  return count;
}
}  // namespace adrc_test

void* operator new(std::size_t n) {
  ++adrc_test::allocations();
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
