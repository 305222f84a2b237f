// [uncertainty] tables: bytes -> parse_uncertainty_table, then the checks of
// a spec built in code on what parsed, and the normal's mass. Faults must be
// ScenarioErrors; a parsed normal must have a mass the parser accepted.
#include <cfloat>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>
#include <variant>

#include "adrc/scenario/scenario.hpp"
#include "adrc/scenario/uncertainty_spec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const adrc::scenario::UncertaintySpec spec = adrc::scenario::parse_uncertainty_table(text, "fuzz.toml");
    if (spec.parameters.empty()) return 0;
    adrc::scenario::check_uncertainty(spec, text, "fuzz.toml");  // what parsed passes again
    for (const auto& p : spec.parameters) {
      (void)adrc::scenario::kind_name(p.distribution);
      if (const auto* nd = std::get_if<adrc::scenario::Normal>(&p.distribution))
        if (!(adrc::scenario::normal_mass(*nd) >= DBL_MIN)) std::abort();
    }
  } catch (const adrc::scenario::ScenarioError&) {
  }
  return 0;
}
