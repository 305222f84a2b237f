// Fill the runtime core's plain gains struct from a sampled design, checking
// that the template dimensions match the design's.
#pragma once

#include <limits>
#include <string>

#include "adrc/core/gains.hpp"
#include "adrc/design/design.hpp"
#include "adrc/design/error.hpp"

namespace adrc::design {

template <typename T, unsigned NX, unsigned NQ, unsigned NU, unsigned NY>
core::Gains<T, NX, NQ, NU, NY> to_gains(const Design& d) {
  if (!d.eso)
    throw DesignError("to_gains: the design is continuous; the runtime core needs Ts");
  const DiscreteEso& e = *d.eso;
  const auto n = d.lq.K.cols(), m = d.lq.K.rows(), ne = e.Phi.rows(), r = e.Ct.rows();
  if (n != NX || m != NU || ne != NX + NQ || r != NY)
    throw DesignError("to_gains: design has n=" + std::to_string(n) + ", q=" +
                      std::to_string(ne - n) + ", m=" + std::to_string(m) + ", r=" +
                      std::to_string(r) + ", expected n=" + std::to_string(NX) + ", q=" +
                      std::to_string(NQ) + ", m=" + std::to_string(NU) + ", r=" +
                      std::to_string(NY));
  core::Gains<T, NX, NQ, NU, NY> g{};
  g.form = e.form;
  g.Ts = static_cast<T>(e.Ts);
  const T inf = std::numeric_limits<T>::infinity();
  for (unsigned i = 0; i < NX + NQ; ++i) {
    for (unsigned j = 0; j < NX + NQ; ++j) g.Phi[i][j] = static_cast<T>(e.Phi(i, j));
    for (unsigned j = 0; j < NU; ++j) g.Gam[i][j] = static_cast<T>(e.Gam(i, j));
    for (unsigned j = 0; j < NY; ++j) {
      g.Lp[i][j] = static_cast<T>(e.Lp(i, j));
      g.M[i][j] = static_cast<T>(e.M(i, j));
      g.Ct[j][i] = static_cast<T>(e.Ct(j, i));
    }
  }
  g.use_measured_state = d.G.size() > 0;
  for (unsigned i = 0; i < NU; ++i) {
    for (unsigned j = 0; j < NX + NQ; ++j) g.F[i][j] = static_cast<T>(d.F(i, j));
    for (unsigned j = 0; j < NX; ++j) g.G[i][j] = g.use_measured_state ? static_cast<T>(d.G(i, j)) : T(0);
    g.u_min[i] = d.u_min.size() ? static_cast<T>(d.u_min(i)) : -inf;
    g.u_max[i] = d.u_max.size() ? static_cast<T>(d.u_max(i)) : inf;
  }
  for (unsigned i = 0; i < NY; ++i) {
    g.y_min[i] = -inf;
    g.y_max[i] = inf;
  }
  for (unsigned i = 0; i < NX; ++i) {
    g.x_min[i] = -inf;
    g.x_max[i] = inf;
  }
  return g;
}

}  // namespace adrc::design
