// The continuous-time controller: the GESO of eq. (4) as a derivative for an
// ODE integrator, and the same control law as the sampled core. Used by the
// simulator when the controller is continuous, as in the paper's case study.
//
//   e' = A~ e + B~u u + L (y - C~ e),   u = sat(-F e - G x)
#pragma once

#include "adrc/core/control_law.hpp"
#include "adrc/core/status.hpp"

namespace adrc {
namespace core {

template <typename T, unsigned NX, unsigned NQ, unsigned NU, unsigned NY>
struct ContinuousGains {
  static constexpr unsigned kNX = NX, kNQ = NQ, kNU = NU, kNY = NY, kNE = NX + NQ;
  T A[NX + NQ][NX + NQ];  // A~
  T B[NX + NQ][NU];       // B~u
  T L[NX + NQ][NY];
  T Ct[NY][NX + NQ];      // C~
  T F[NU][NX + NQ];
  T G[NU][NX];
  bool use_measured_state;
  T u_min[NU], u_max[NU];
};

// u = sat(-F e - G x); x may be null (no measured-state term).
template <typename T, unsigned NX, unsigned NQ, unsigned NU, unsigned NY>
inline Status continuous_output(const ContinuousGains<T, NX, NQ, NU, NY>& g, const T (&e)[NX + NQ],
                                const T* x, T (&u)[NU]) {
  return control_law<T, NX, NX + NQ, NU>(g.F, g.G, g.u_min, g.u_max, e,
                                         g.use_measured_state ? x : nullptr, u);
}

// Eq. (4) with the measured output error y - C r and the applied u.
template <typename T, unsigned NX, unsigned NQ, unsigned NU, unsigned NY>
inline void eso_derivative(const ContinuousGains<T, NX, NQ, NU, NY>& g, const T (&e)[NX + NQ],
                           const T (&y)[NY], const T (&u)[NU], T (&de)[NX + NQ]) {
  constexpr unsigned NE = NX + NQ;
  T nu[NY];
  for (unsigned i = 0; i < NY; ++i) {
    T s = y[i];
    for (unsigned j = 0; j < NE; ++j) s -= g.Ct[i][j] * e[j];
    nu[i] = s;
  }
  for (unsigned i = 0; i < NE; ++i) {
    T s = T(0);
    for (unsigned j = 0; j < NE; ++j) s += g.A[i][j] * e[j];
    for (unsigned j = 0; j < NU; ++j) s += g.B[i][j] * u[j];
    for (unsigned j = 0; j < NY; ++j) s += g.L[i][j] * nu[j];
    de[i] = s;
  }
}

}  // namespace core
}  // namespace adrc
