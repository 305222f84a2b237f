// Design-time errors: every check that fails throws DesignError with what
// failed, the offending numbers and what was expected. The runtime core never
// throws; it reports faults through status codes (core/status.hpp).
#pragma once

#include <stdexcept>
#include <string>

namespace adrc::design {

class DesignError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

}  // namespace adrc::design
