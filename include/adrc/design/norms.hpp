// System norms, as MATLAB's hinfnorm and norm(sys, 2), from SLICOT:
// AB13DD (the Bruinsma-Steinbuch iteration on the Hamiltonian or its
// symplectic pencil) and AB13BD (a Lyapunov equation).
#pragma once

#include "adrc/design/state_space.hpp"

namespace adrc::design {

struct PeakGain {
  double value = 0;      // sup over w of the largest singular value of G
  double frequency = 0;  // where it is reached [rad/s]; infinity if at w -> infinity
};

// The H-infinity norm of a stable system; {inf, NaN} if sys is unstable
// (the H-infinity norm of an unstable system is infinite). Throws
// DesignError if SLICOT fails (the message names the routine and INFO).
PeakGain hinfnorm(const StateSpace& sys);

// The H2 norm of a stable system: sqrt(trace(integral of G G*)/(2 pi)),
// continuous, or the root sum of squares of the impulse response, discrete.
// Infinite for an unstable system and for a continuous one with D != 0.
double h2norm(const StateSpace& sys);

}  // namespace adrc::design
