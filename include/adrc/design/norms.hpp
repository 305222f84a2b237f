// System norms, as MATLAB's hinfnorm and norm(sys, 2), from SLICOT:
// AB13DD (the Bruinsma-Steinbuch iteration on the Hamiltonian or its
// symplectic pencil) and SB03MD (the gramian's Lyapunov equation).
#pragma once

#include <functional>
#include <vector>

#include "adrc/design/state_space.hpp"

namespace adrc::design {

struct PeakGain {
  double value = 0;      // sup over w of the largest singular value of G
  double frequency = 0;  // where it is reached [rad/s]; infinity if at w -> infinity
};

// The H-infinity norm of a stable system; {inf, NaN} if sys is unstable
// (the H-infinity norm of an unstable system is infinite). AB13DD can stall
// at a local peak or at ||D||, so its answer is seeded with, and bounded below
// by, the peak on the pole-shaped grid of margins.hpp refined by Brent's
// method. Throws DesignError if SLICOT fails (naming the routine and INFO).
PeakGain hinfnorm(const StateSpace& sys);
// The same with a known point of the response (its gain and frequency, from
// a grid the caller scanned already) as the seed and lower bound.
PeakGain hinfnorm(const StateSpace& sys, const PeakGain& lower_bound);
// The same with sys's poles, eig(A), already computed (the loop's blocks
// share one A).
PeakGain hinfnorm(const StateSpace& sys, const PeakGain& lower_bound, const ComplexVector& poles);

// The largest singular value of a frequency response (|g| for 1 x 1; inf if
// an entry is not finite).
double max_singular_value(const ComplexMatrix& G);
// The peak of gain(w) over a grid (values[k] = gain(grid[k]), and w = 0),
// refined by Brent's method between the best point's neighbours.
PeakGain grid_peak(const std::function<double(double)>& gain, const std::vector<double>& grid,
                   const std::vector<double>& values);

// The H2 norm of a stable system: sqrt(trace(integral of G G*)/(2 pi)),
// continuous, or the root sum of squares of the impulse response, discrete.
// Infinite for an unstable system and for a continuous one with D != 0.
double h2norm(const StateSpace& sys);

}  // namespace adrc::design
