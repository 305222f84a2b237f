// Simulation errors: bad options (h <= 0, T <= 0, Ts not a multiple of h, a
// pulse shorter than the step, wrong dimensions) and a run that diverged
// (a state beyond SimOptions::divergence_bound or non-finite, naming the time).
// A simulation either throws SimError or returns finite numbers; it never
// returns a table with NaN in it.
#pragma once

#include <cstdio>
#include <stdexcept>
#include <string>

namespace adrc::sim {

class SimError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

namespace detail {
// A number in an error message, to 9 significant digits.
inline std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}
}  // namespace detail

}  // namespace adrc::sim
