// Fill the runtime core's plain gains struct from a sampled design, checking
// that the template dimensions match the design's.
#pragma once

#include <limits>
#include <string>

#include "adrc/core/continuous.hpp"
#include "adrc/core/gains.hpp"
#include "adrc/design/design.hpp"
#include "adrc/design/error.hpp"

namespace adrc::design {

namespace detail {

template <unsigned NX, unsigned NQ, unsigned NU, unsigned NY>
void check_gain_dims(const Design& d, const char* who) {
  const auto n = d.lq.K.cols(), m = d.lq.K.rows(), ne = d.aug.A.rows(), r = d.aug.C.rows();
  if (n != NX || m != NU || ne != NX + NQ || r != NY)
    throw DesignError(std::string(who) + ": design has n=" + std::to_string(n) + ", q=" +
                      std::to_string(ne - n) + ", m=" + std::to_string(m) + ", r=" +
                      std::to_string(r) + ", expected n=" + std::to_string(NX) + ", q=" +
                      std::to_string(NQ) + ", m=" + std::to_string(NU) + ", r=" +
                      std::to_string(NY));
}

// F, G and the limits, common to both gain structs.
template <typename T, class Out>
void fill_law(const Design& d, Out& g) {
  const T inf = std::numeric_limits<T>::infinity();
  g.use_measured_state = d.G.size() > 0;
  for (unsigned i = 0; i < Out::kNU; ++i) {
    for (unsigned j = 0; j < Out::kNE; ++j) g.F[i][j] = static_cast<T>(d.F(i, j));
    for (unsigned j = 0; j < Out::kNX; ++j)
      g.G[i][j] = g.use_measured_state ? static_cast<T>(d.G(i, j)) : T(0);
    g.u_min[i] = d.u_min.size() ? static_cast<T>(d.u_min(i)) : -inf;
    g.u_max[i] = d.u_max.size() ? static_cast<T>(d.u_max(i)) : inf;
  }
}

}  // namespace detail

template <typename T, unsigned NX, unsigned NQ, unsigned NU, unsigned NY>
core::Gains<T, NX, NQ, NU, NY> to_gains(const Design& d) {
  if (!d.eso)
    throw DesignError("to_gains: the design is continuous; the runtime core needs Ts");
  const DiscreteEso& e = *d.eso;
  detail::check_gain_dims<NX, NQ, NU, NY>(d, "to_gains");
  core::Gains<T, NX, NQ, NU, NY> g{};
  g.form = e.form;
  g.Ts = static_cast<T>(e.Ts);
  for (unsigned i = 0; i < NX + NQ; ++i) {
    for (unsigned j = 0; j < NX + NQ; ++j) g.Phi[i][j] = static_cast<T>(e.Phi(i, j));
    for (unsigned j = 0; j < NU; ++j) g.Gam[i][j] = static_cast<T>(e.Gam(i, j));
    for (unsigned j = 0; j < NY; ++j) {
      g.Lp[i][j] = static_cast<T>(e.Lp(i, j));
      g.M[i][j] = static_cast<T>(e.M(i, j));
      g.Ct[j][i] = static_cast<T>(e.Ct(j, i));
    }
  }
  detail::fill_law<T>(d, g);
  const T inf = std::numeric_limits<T>::infinity();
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

// The continuous controller's gains (A~, B~u, L, C~, F, G, limits).
template <typename T, unsigned NX, unsigned NQ, unsigned NU, unsigned NY>
core::ContinuousGains<T, NX, NQ, NU, NY> to_continuous_gains(const Design& d) {
  detail::check_gain_dims<NX, NQ, NU, NY>(d, "to_continuous_gains");
  core::ContinuousGains<T, NX, NQ, NU, NY> g{};
  for (unsigned i = 0; i < NX + NQ; ++i) {
    for (unsigned j = 0; j < NX + NQ; ++j) g.A[i][j] = static_cast<T>(d.aug.A(i, j));
    for (unsigned j = 0; j < NU; ++j) g.B[i][j] = static_cast<T>(d.aug.Bu(i, j));
    for (unsigned j = 0; j < NY; ++j) {
      g.L[i][j] = static_cast<T>(d.L(i, j));
      g.Ct[j][i] = static_cast<T>(d.aug.C(j, i));
    }
  }
  detail::fill_law<T>(d, g);
  return g;
}

}  // namespace adrc::design
