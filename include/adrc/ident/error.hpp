// Identification errors: bad data (a file, line and column named, the value
// and what was expected) and a model that cannot be fitted to it. The CLI
// maps a DataError to exit code 2, like a ScenarioError.
#pragma once

#include <stdexcept>
#include <string>

namespace adrc::ident {

class DataError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

}  // namespace adrc::ident
