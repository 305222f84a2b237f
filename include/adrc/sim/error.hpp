// Simulation errors: bad options (h <= 0, T <= 0, Ts not a multiple of h, a
// pulse shorter than the step, wrong dimensions) and a run that diverged
// (a state beyond SimOptions::divergence_bound or non-finite, naming the time).
// A simulation either throws SimError or returns finite numbers; it never
// returns a table with NaN in it.
#pragma once

#include <stdexcept>
#include <string>

#include "adrc/design/text.hpp"

namespace adrc::sim {

class SimError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};


}  // namespace adrc::sim
