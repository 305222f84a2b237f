#include "adrc/design/ss_margins.hpp"

#include <cmath>
#include <complex>
#include <string>

#include "adrc/design/error.hpp"

namespace adrc::design {

std::vector<double> frequency_grid(const StateSpace& sys) {
  validate(sys);
  return frequency_grid(frequency_features(sys), sys.Ts);
}

StabilityMargins margins(const StateSpace& sys) { return margins(sys, frequency_grid(sys)); }

StabilityMargins margins(const StateSpace& sys, const std::vector<double>& grid) {
  validate(sys);
  if (sys.inputs() != 1 || sys.outputs() != 1)
    throw DesignError("margins: the loop must be 1 x 1 (one input, one output), got " +
                      std::to_string(sys.outputs()) + " x " + std::to_string(sys.inputs()));
  for (std::size_t k = 0; k < grid.size(); ++k) {
    if (!std::isfinite(grid[k]) || grid[k] < 0)
      throw DesignError("margins: grid[" + std::to_string(k) + "] = " + std::to_string(grid[k]) +
                        ", expected a finite frequency >= 0 [rad/s]");
    if (k > 0 && !(grid[k] > grid[k - 1]))
      throw DesignError("margins: the grid must increase strictly, but grid[" + std::to_string(k) +
                        "] = " + std::to_string(grid[k]) + " follows " + std::to_string(grid[k - 1]));
  }
  const FrequencyResponse fr(sys);
  return margins([&fr](double w) { return fr(w)(0, 0); }, grid, sys.Ts);
}

}  // namespace adrc::design
