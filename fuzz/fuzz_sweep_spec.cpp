// Sweep specs: every input is read both as the CLI's KEY=SPEC (parse_vary)
// and as a scenario's [sweep] table (parse_sweep_table); the points of what
// parses are computed at the ends and past the end. Faults must be
// ScenarioErrors (sweep_point past the end: std::out_of_range).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string_view>

#include "adrc/scenario/scenario.hpp"
#include "adrc/scenario/sweep_spec.hpp"

namespace {

void points(const adrc::scenario::SweepSpec& spec) {
  const std::size_t n = adrc::scenario::point_count(spec);
  for (const std::size_t i : {std::size_t{0}, n / 2, n - 1})
    if (adrc::scenario::sweep_point(spec, i).size() != spec.axes.size()) std::abort();
  try {
    (void)adrc::scenario::sweep_point(spec, n);
    std::abort();  // past the end must throw
  } catch (const std::out_of_range&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    adrc::scenario::SweepSpec spec;
    spec.axes.push_back(adrc::scenario::parse_vary(text));
    points(spec);
  } catch (const adrc::scenario::ScenarioError&) {
  }
  try {
    const adrc::scenario::SweepSpec spec = adrc::scenario::parse_sweep_table(text, "fuzz.toml");
    adrc::scenario::check_keys(spec, text, "fuzz.toml");
    points(spec);
  } catch (const adrc::scenario::ScenarioError&) {
  }
  return 0;
}
