// Fill the runtime core's plain gains struct from a sampled design, checking
// that the template dimensions match the design's.
#pragma once

#include <limits>
#include <string>
#include <utility>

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

// ---- zero padding ------------------------------------------------------------
// A design run at larger template sizes than its own (the run-time-size path of
// sim::simulate_dynamic, adrc.Controller for n > 4 or MIMO): every gain matrix
// is copied into the leading blocks of a zero matrix of the padded sizes. The
// ESO state [x^ (n); xi (q)] goes to [x^ (nx); xi (nq)]: plant state i to i,
// extended state j to nx + j (padded_eso_index). Padded inputs are unbounded.
// The padded arithmetic is exact: every extra term is a product with a zero
// gain (s + 0 * v == s for finite v), so the real channels are computed as at
// the design's own sizes.
struct PaddedSizes {
  unsigned nx, nq, nu, ny;
};

// Where entry i of the design's ESO state (n plant states first) sits in the padded one.
inline unsigned padded_eso_index(unsigned i, unsigned n, unsigned nx) { return i < n ? i : nx + (i - n); }

// Only what the gains read is padded (aug.A, Bu, C, L, F, G, u_min, u_max,
// eso, and lq.K for the sizes); the rest of the Design is left empty.
inline Design pad_design(const Design& d, const PaddedSizes& to) {
  const auto n = static_cast<unsigned>(d.lq.K.cols()), m = static_cast<unsigned>(d.lq.K.rows()),
             r = static_cast<unsigned>(d.aug.C.rows()), ne = static_cast<unsigned>(d.aug.A.rows());
  if (n > to.nx || ne - n > to.nq || m > to.nu || r > to.ny)
    throw DesignError("pad_design: design n=" + std::to_string(n) + ", q=" + std::to_string(ne - n) + ", m=" +
                      std::to_string(m) + ", r=" + std::to_string(r) + " exceeds the padded sizes n=" +
                      std::to_string(to.nx) + ", q=" + std::to_string(to.nq) + ", m=" + std::to_string(to.nu) +
                      ", r=" + std::to_string(to.ny));
  const unsigned NE = to.nx + to.nq;
  const auto e_ix = [&](Eigen::Index i) { return static_cast<Eigen::Index>(padded_eso_index(static_cast<unsigned>(i), n, to.nx)); };
  // rows/cols: 'e' = ESO index, 'x' = plant state, 'u' = input, 'y' = output.
  const auto pad = [&](const Matrix& a, char rows, char cols) {
    const auto size = [&](char k) -> Eigen::Index { return k == 'e' ? NE : k == 'x' ? to.nx : k == 'u' ? to.nu : to.ny; };
    Matrix out = Matrix::Zero(size(rows), size(cols));
    for (Eigen::Index i = 0; i < a.rows(); ++i)
      for (Eigen::Index j = 0; j < a.cols(); ++j)
        out(rows == 'e' ? e_ix(i) : i, cols == 'e' ? e_ix(j) : j) = a(i, j);
    return out;
  };
  const auto pad_limit = [&](const Vector& v, double fill) {
    if (v.size() == 0) return Vector();
    Vector out = Vector::Constant(to.nu, fill);
    out.head(v.size()) = v;
    return out;
  };
  Design p;
  p.lq.K = pad(d.lq.K, 'u', 'x');
  p.aug.A = pad(d.aug.A, 'e', 'e');
  p.aug.Bu = pad(d.aug.Bu, 'e', 'u');
  p.aug.C = pad(d.aug.C, 'y', 'e');
  p.L = pad(d.L, 'e', 'y');
  p.F = pad(d.F, 'u', 'e');
  if (d.G.size() > 0) p.G = pad(d.G, 'u', 'x');
  p.u_min = pad_limit(d.u_min, -std::numeric_limits<double>::infinity());
  p.u_max = pad_limit(d.u_max, std::numeric_limits<double>::infinity());
  if (d.eso) {
    DiscreteEso e = *d.eso;
    e.Phi = pad(d.eso->Phi, 'e', 'e');
    e.Gam = pad(d.eso->Gam, 'e', 'u');
    e.Lp = pad(d.eso->Lp, 'e', 'y');
    e.M = pad(d.eso->M, 'e', 'y');
    e.Ct = pad(d.eso->Ct, 'y', 'e');
    p.eso = std::move(e);
  }
  return p;
}

// to_gains at padded sizes: the design's gains in the leading blocks (see pad_design).
template <typename T, unsigned NX, unsigned NQ, unsigned NU, unsigned NY>
core::Gains<T, NX, NQ, NU, NY> to_padded_gains(const Design& d) {
  return to_gains<T, NX, NQ, NU, NY>(pad_design(d, {NX, NQ, NU, NY}));
}

}  // namespace adrc::design
