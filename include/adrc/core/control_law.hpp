// The control law of eqs. (5)-(7) as one saturated linear map,
//   u = sat(-F e - G x),
// shared by the sampled controller (controller.hpp) and the continuous one
// (continuous.hpp). Returns kSaturated if an input hit a limit, kStateFault
// (u untouched) if the result would be non-finite.
#pragma once

#include "adrc/core/scalar.hpp"
#include "adrc/core/status.hpp"

namespace adrc {
namespace core {

template <typename T, unsigned NX, unsigned NE, unsigned NU>
inline Status control_law(const T (&F)[NU][NE], const T (&G)[NU][NX], const T (&u_min)[NU],
                          const T (&u_max)[NU], const T (&e)[NE], const T* x, T (&u)[NU]) {
  Status status = kOk;
  T un[NU];
  for (unsigned i = 0; i < NU; ++i) {
    T s = T(0);
    for (unsigned j = 0; j < NE; ++j) s -= F[i][j] * e[j];
    if (x != nullptr)
      for (unsigned j = 0; j < NX; ++j) s -= G[i][j] * x[j];
    if (!is_finite(s)) return kStateFault;
    const T v = clamp(s, u_min[i], u_max[i]);
    if (v != s) status |= kSaturated;
    un[i] = v;
  }
  for (unsigned i = 0; i < NU; ++i) u[i] = un[i];
  return status;
}

}  // namespace core
}  // namespace adrc
