// Discretization of x' = A x + B u at period Ts (python-control's c2d):
//   zoh:   Ad = e^{A Ts}, Bd = int_0^Ts e^{A s} ds B, from one matrix
//          exponential of [[A, B], [0, 0]] Ts (Van Loan);
//   euler: Ad = I + A Ts, Bd = B Ts (forward Euler).
#pragma once

#include "adrc/design/types.hpp"

namespace adrc::design {

enum class C2dMethod { zoh, euler };

struct Discretized {
  Matrix Ad;
  Matrix Bd;
};

Discretized c2d(const Matrix& A, const Matrix& B, double Ts, C2dMethod method = C2dMethod::zoh);

}  // namespace adrc::design
