// The state reference r(t) of eq. (2) from the output references v_i(t) and
// their derivatives, in the design model's coordinates (A, B_u, C).
//
// Output i has relative degree rho_i: C_i A^k B_u = 0 for k < rho_i - 1 and
// C_i A^{rho_i - 1} B_u != 0. If the rho_i sum to n and the rows C_i A^k
// (k < rho_i) form an invertible T, then z = T x are the outputs and their
// derivatives, and r = T^{-1} [v_i, v_i', ..., v_i^(rho_i - 1)]_i is the
// state whose outputs are v: C r = v. The term A r - r' of eq. (2) then lies
// in the range of B_u (matched), which the extended state absorbs. For the
// paper's case study (eq. 16) T = I and r = (v, v').
#pragma once

#include <vector>

#include "adrc/design/design.hpp"

namespace adrc::sim {

struct StateReference {
  std::vector<unsigned> rho;  // relative degree of each output (0: a zero-padded output)
  design::Matrix M;           // n x n, T^{-1}: r = M w, w the stacked derivatives (padded states: 0)
};

// Throws SimError if an output has no relative degree (C_i A^k B_u = 0 for
// all k < n), if the degrees do not sum to n (the model has zero dynamics),
// or if T is singular; the message names the degrees found.
StateReference state_reference(const design::Matrix& A, const design::Matrix& Bu, const design::Matrix& C);
// The design model's (A, B_u, C): the top-left blocks of the augmented model.
StateReference state_reference(const design::Design& d);

}  // namespace adrc::sim
