// A loop over 0..N-1 written out at compile time: for_each_index<N>(f) calls
// f(0), f(1), ..., f(N-1), each index a constant once inlined. The core's
// sums run over the gains' rows this way, so that with compile-time gains
// (StaticController) every structural zero and one folds away even at -Os,
// where GCC does not peel these loops by itself.
#pragma once

#include "adrc/core/scalar.hpp"  // ADRC_CORE_INLINE

#if defined(__GNUC__)
#define ADRC_CORE_LAMBDA_INLINE __attribute__((always_inline))
#else
#define ADRC_CORE_LAMBDA_INLINE
#endif

namespace adrc {
namespace core {
namespace detail {

template <unsigned I, unsigned N>
struct Unroll {
  template <typename F>
  static ADRC_CORE_INLINE void run(F& f) {
    f(I);
    Unroll<I + 1, N>::run(f);
  }
};
template <unsigned N>
struct Unroll<N, N> {
  template <typename F>
  static ADRC_CORE_INLINE void run(F&) {}
};

template <unsigned N, typename F>
ADRC_CORE_INLINE void for_each_index(F f) {
  Unroll<0, N>::run(f);
}

}  // namespace detail
}  // namespace core
}  // namespace adrc
