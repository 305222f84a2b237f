// The checks and text helpers both header emitters share (emit_header.cpp,
// emit_fixed_header.cpp). Internal to the io layer.
#pragma once

#include <string>

#include "adrc/design/design.hpp"
#include "adrc/scenario/scenario.hpp"

namespace adrc::codegen::detail {

// Letters, digits and '_', not starting with a digit.
bool is_identifier(const std::string& n);

// Comment text that cannot close the comment or hide a line break.
std::string comment_safe(std::string t);


// The refusals every emitted header shares, as the message (empty when d can
// be emitted under the namespace `name`): a name that is not a C++
// identifier, a continuous design (the core steps at a fixed Ts), a sampled
// closed loop that is not stable (spectral radius >= 1), and input limits
// that are missing or not finite (the chip needs a bound).
std::string emit_refusal(const design::Design& d, const std::string& name);

}  // namespace adrc::codegen::detail
