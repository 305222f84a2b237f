// The stability margins of a scalar open loop given as a state-space system,
// as MATLAB's allmargin(sys) and Octave's margin(sys): the loop gain is the
// system's frequency response, scanned on a grid shaped by its poles.
#pragma once

#include <vector>

#include "adrc/design/margins.hpp"
#include "adrc/design/state_space.hpp"

namespace adrc::design {

// frequency_grid (margins.hpp) of the s-plane equivalents of sys's poles,
// up to the Nyquist frequency for a discrete sys.
std::vector<double> frequency_grid(const StateSpace& sys);

// margins (margins.hpp) of l = sys (1 x 1; negative feedback u = -l u) on
// frequency_grid(sys), or on `grid` [rad/s] (finite, >= 0, increasing).
// Throws DesignError if sys is not 1 x 1 or the grid is bad.
StabilityMargins margins(const StateSpace& sys);
StabilityMargins margins(const StateSpace& sys, const std::vector<double>& grid);

}  // namespace adrc::design
