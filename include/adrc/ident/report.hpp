// An identification's result as text and as JSON (adrc identify, --json).
// Here rather than in report/ until identification is a study kind.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

#include "adrc/ident/identify.hpp"

namespace adrc::ident {

std::string identify_text(const IdentifyResult& r);
nlohmann::json identify_json(const IdentifyResult& r);

}  // namespace adrc::ident
