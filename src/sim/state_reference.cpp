#include "adrc/sim/state_reference.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <string>

#include "adrc/sim/error.hpp"

namespace adrc::sim {

StateReference state_reference(const design::Design& d) {
  const Eigen::Index n = d.lq.K.cols();
  return state_reference(d.aug.A.topLeftCorner(n, n), d.aug.Bu.topRows(n), d.aug.C.leftCols(n));
}

StateReference state_reference(const design::Matrix& A, const design::Matrix& B, const design::Matrix& C) {
  using design::Matrix;
  const Eigen::Index n = A.rows(), r = C.rows();
  // Zero-padded channels (sim's run-time-size path, design::pad_design) take
  // no part: a state with a zero row and column in A, a zero row in B_u and a
  // zero column in C (a real one would be uncontrollable, and the design
  // refuses those), an output with a zero row in C. Their r is 0.
  std::vector<Eigen::Index> states;
  for (Eigen::Index j = 0; j < n; ++j)
    if (A.row(j).any() || A.col(j).any() || B.row(j).any() || C.col(j).any()) states.push_back(j);
  const auto na_states = static_cast<Eigen::Index>(states.size());
  // Zero test of C_i A^k B_u relative to ||C_i|| ||A||^k ||B_u|| (rounding in a linearized model).
  const double na = std::max(A.norm(), 1e-300), nb = B.norm();
  StateReference s;
  Matrix T(na_states, na_states);
  Eigen::Index row = 0;
  std::string degrees;
  for (Eigen::Index i = 0; i < r; ++i) {
    Matrix ci = C.row(i);
    if (!ci.any()) {
      s.rho.push_back(0);
      continue;
    }
    const double nc = ci.norm();
    unsigned rho = 0;
    double scale = nc * nb;
    for (Eigen::Index k = 0; k < n; ++k) {
      if (row < na_states)
        for (Eigen::Index j = 0; j < na_states; ++j) T(row, j) = ci(0, states[static_cast<std::size_t>(j)]);
      ++row;
      if ((ci * B).norm() > 1e-10 * scale) {
        rho = static_cast<unsigned>(k + 1);
        break;
      }
      ci = ci * A;
      scale *= na;
    }
    if (rho == 0)
      throw SimError("simulation: reference tracking needs every output to have a relative degree; output " +
                     std::to_string(i) + " has C_i A^k B_u = 0 for all k < n = " + std::to_string(na_states) +
                     " (the inputs do not reach it in the design model)");
    s.rho.push_back(rho);
    degrees += (degrees.empty() ? "" : ", ") + std::to_string(rho);
  }
  if (row != na_states)
    throw SimError("simulation: reference tracking needs the outputs' relative degrees to sum to n = " +
                   std::to_string(na_states) + " (a design model without zero dynamics); they are [" + degrees +
                   "], sum " + std::to_string(row));
  const Eigen::FullPivLU<Matrix> lu(T);
  if (!lu.isInvertible() || lu.rcond() < 1e-12)
    throw SimError("simulation: reference tracking needs the rows C_i A^k (k < rho_i, rho = [" + degrees +
                   "]) to be linearly independent; they are not (rcond " + std::to_string(lu.rcond()) + ")");
  const Matrix Ti = lu.inverse();
  s.M = Matrix::Zero(n, n);
  for (Eigen::Index a = 0; a < na_states; ++a) s.M.row(states[static_cast<std::size_t>(a)]).head(na_states) = Ti.row(a);
  return s;
}

}  // namespace adrc::sim
