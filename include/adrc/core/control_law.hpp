// The control law of eqs. (5)-(7) as one saturated linear map,
//   u = sat(-F e - G x),
// shared by the sampled controller (controller.hpp) and the continuous one
// (continuous.hpp). Returns kSaturated if an input hit a limit, kStateFault
// (u untouched) if the result would be non-finite.
#pragma once

#include "adrc/core/scalar.hpp"
#include "adrc/core/status.hpp"
#include "adrc/core/unroll.hpp"

namespace adrc {
namespace core {

// Skip: whether the sums skip structural zeros and ones (Sum, scalar.hpp).
template <typename T, unsigned NX, unsigned NE, unsigned NU, bool Skip = detail::SoftFloat<T>::value>
ADRC_CORE_INLINE Status control_law(const T (&F)[NU][NE], const T (&G)[NU][NX], const T (&u_min)[NU],
                          const T (&u_max)[NU], const T (&e)[NE], const T* x, T (&u)[NU]) {
  Status status = kOk;
  T un[NU];
  for (unsigned i = 0; i < NU; ++i) {
    Sum<T, Skip> acc;  // F e + G x; -(a + b) is exactly (0 - a) - b
    detail::for_each_index<NE>([&](unsigned j) ADRC_CORE_LAMBDA_INLINE { acc.add(F[i][j], e[j]); });
    if (x != nullptr) detail::for_each_index<NX>([&](unsigned j) ADRC_CORE_LAMBDA_INLINE { acc.add(G[i][j], x[j]); });
    const T s = -acc.value();
    if (!is_finite(s)) return kStateFault;
    T v = s;  // clamp(s, u_min, u_max), noting whether it clamped
    if (less(s, u_min[i])) {
      v = u_min[i];
      status |= kSaturated;
    } else if (less(u_max[i], s)) {
      v = u_max[i];
      status |= kSaturated;
    }
    un[i] = v;
  }
  for (unsigned i = 0; i < NU; ++i) u[i] = un[i];
  return status;
}

}  // namespace core
}  // namespace adrc
