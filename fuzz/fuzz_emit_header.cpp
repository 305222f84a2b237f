// Both header emitters, fed designs from fuzzed scenarios: bytes ->
// parse_scenario -> design_case (first and last Gamma case) -> emit_header
// (float and double; default and given measurement ranges) and
// emit_fixed_header (with and without ranges), as `adrc design --emit-header`
// does. The measurement ranges are [-10, 10], or [LO, HI] from a comment line
// "# range LO HI" of the input. Refusals must be ScenarioErrors (design_case turns DesignErrors into
// them); anything else escaping is a crash.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "adrc/codegen/emit_fixed_header.hpp"
#include "adrc/codegen/emit_header.hpp"
#include "adrc/scenario/scenario.hpp"

namespace {

using adrc::codegen::HeaderOptions;

struct Range {
  double lo = -10, hi = 10;
};

Range read_range(std::string_view text) {
  Range r;
  const std::string_view tag = "\n# range ";
  const std::size_t at = text.find(tag);
  if (at == std::string_view::npos) return r;
  const std::string line(text.substr(at + tag.size(), text.find('\n', at + tag.size()) - at - tag.size()));
  char* end = nullptr;
  r.lo = std::strtod(line.c_str(), &end);
  r.hi = std::strtod(end, nullptr);
  return r;
}

void emit(const adrc::scenario::Scenario& s, const adrc::scenario::GammaCase& c, Range r) {
  const adrc::design::Design d = adrc::scenario::design_case(s, c);
  const auto ny = static_cast<std::size_t>(d.aug.C.rows()), nx = static_cast<std::size_t>(d.lq.K.cols());
  HeaderOptions ranged;
  ranged.y_min.assign(ny, r.lo);
  ranged.y_max.assign(ny, r.hi);
  ranged.x_min.assign(nx, r.lo);
  ranged.x_max.assign(nx, r.hi);
  ranged.generator = "fuzz";
  HeaderOptions plain;
  for (HeaderOptions* o : {&plain, &ranged})
    for (const auto scalar : {adrc::codegen::HeaderScalar::float32, adrc::codegen::HeaderScalar::float64}) {
      o->scalar = scalar;
      try {
        (void)adrc::codegen::emit_header(s, c, d, *o);
      } catch (const adrc::scenario::ScenarioError&) {
      }
    }
  for (const HeaderOptions* o : {&plain, &ranged}) {
    try {
      (void)adrc::codegen::emit_fixed_header(s, c, d, *o);
    } catch (const adrc::scenario::ScenarioError&) {
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const adrc::scenario::Scenario s = adrc::scenario::parse_scenario(text, "fuzz.toml");
    (void)adrc::codegen::make_header_name(s, s.cases.front());
    try {
      (void)adrc::scenario::find_case(s, "");  // an error with several cases
    } catch (const adrc::scenario::ScenarioError&) {
    }
    std::vector<std::size_t> which{0};
    if (s.cases.size() > 1) which.push_back(s.cases.size() - 1);
    for (const std::size_t k : which) {
      try {
        emit(s, adrc::scenario::find_case(s, s.cases[k].name), read_range(text));
      } catch (const adrc::scenario::ScenarioError&) {
      }
    }
  } catch (const adrc::scenario::ScenarioError&) {
  }
  return 0;
}
