// The scenario reader: bytes -> parse_scenario. Every fault of a text must be
// a ScenarioError (scenario.hpp); any other exception escapes and is a crash.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "adrc/scenario/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const adrc::scenario::Scenario s = adrc::scenario::parse_scenario(text, "fuzz.toml");
    if (s.simulation)
      for (std::size_t k = 0; k < s.simulation->disturbances.size(); ++k) (void)adrc::scenario::simulation_options(s, k);
  } catch (const adrc::scenario::ScenarioError&) {
  }
  return 0;
}
