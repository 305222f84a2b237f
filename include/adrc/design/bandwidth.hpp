// Gao's bandwidth parameterization (Gao 2003, "Scaling and bandwidth-
// parameterization based controller tuning") for the integrator chain
// y^(n) = b0 u: the state feedback with every closed-loop pole at -omega_c,
// K_i = C(n, i) omega_c^(n-i) / b0 on y^(i), and the LQ weights that give
// exactly that K, so a bandwidth design is written as [lq] of a scenario:
// R = 1, Q = diag(C(n, i) omega_c^(2(n-i)) / b0^2). (For the chain the
// return difference gives det(sI - A + BK) det(-sI - A + BK) = (omega^2 -
// s^2)^n, whose stable root is -omega_c, n-fold.) The observer's half is
// design::bandwidth_poles(omega_o, n + 1).
#pragma once

#include "adrc/design/augment.hpp"
#include "adrc/design/types.hpp"

namespace adrc::design {

struct BandwidthWeights {
  Matrix Q, R;
};

// Throws DesignError unless 1 <= n <= 20, b0 finite and nonzero, omega_c finite and > 0.
BandwidthWeights bandwidth_weights(int n, double b0, double omega_c);
// K (1 x n), the gains on (y, y', ..., y^(n-1)).
Matrix bandwidth_gains(int n, double b0, double omega_c);
// The chain's A (n x n), B_u (n x 1, b0 in the last row), C = [1, 0, ...].
PlantModel integrator_chain(int n, double b0);

}  // namespace adrc::design
