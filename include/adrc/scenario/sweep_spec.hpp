// A parameter sweep: axes (a numeric path of the scenario and its values),
// combined as a cartesian product or zipped, and its points (docs/scenarios.md,
// "[sweep]"). A point is a list of (path, value) for set_numeric
// (scenario_paths.hpp); sweep_point(spec, i) is a pure function of the spec and
// i, so points can be computed anywhere (threads, shards) without expand.
//
// A spec (the CLI's KEY=SPEC, and [[sweep.vary]] in a scenario) is one of
//
//   LO..HI:N       N values from LO to HI, equally spaced, both ends exact
//   LO..HI:N:log   N values from LO to HI, equally spaced in log10, both ends
//                  exact; LO and HI of the same strict sign (-1..-100:3:log is
//                  -1, -10, -100)
//   v1,v2,...      the listed values, in order (one value is a list of one)
//
// Numbers are read whole, as std::from_chars does (and a leading +): trailing
// characters are an error. LO and HI are finite; a list may hold +-inf (limits),
// never nan. N >= 1; N = 1 needs LO == HI (a range of one value is ambiguous:
// write the value as a list). The interior values are computed in long double
// and rounded once: lin LO + k (HI - LO) / (N - 1), log
// sign 10^(a + k (b - a) / (N - 1)) with a, b = log10 |LO|, log10 |HI| (within
// 1 ulp on x86-64; a few ulp where long double is double).
//
// Every error is a ScenarioError naming where the spec came from (--vary
// "KEY=SPEC", or the file, [[sweep.vary]][i] and the line), the offending token
// and what was expected.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace adrc::scenario {

struct SweepAxis {
  std::string key;             // a numeric path (scenario_paths.hpp)
  std::vector<double> values;  // in the spec's order
  std::string spec;            // as given after KEY=; from TOML, the same spelling ("1..100:3:log")
};

struct SweepSpec {
  enum class Combine { product, zip };
  std::vector<SweepAxis> axes;
  Combine combine = Combine::product;
};

using SweepPoint = std::vector<std::pair<std::string, double>>;  // (path, value), one per axis

// The most points a sweep may have (and values an axis may have).
inline constexpr std::size_t kMaxSweepPoints = 10'000'000;

// One CLI option's "KEY=SPEC". KEY is split off at the last '=' (a spec has none);
// its syntax is checked here, its existence by check_keys.
SweepAxis parse_vary(std::string_view key_equals_spec);

// The [sweep] table of a scenario, or an empty spec without one:
//   [sweep]
//   combine = "product"                   # or "zip"; default "product"
//   [[sweep.vary]]
//   key = "lq.R[0][0]"
//   logspace = [1, 1000, 4]               # or linspace = [lo, hi, n], or values = [...]
// Its keys are checked against the document (as check_keys). parse_scenario
// runs the same checks, so a bad [sweep] fails `adrc design` too.
SweepSpec parse_sweep_table(std::string_view toml_text, const std::string& source = "<string>");

// Every axis's key must name a number of the scenario (the message is
// set_numeric's: the file, the path and the paths that exist), and no number
// may be varied by two axes.
void check_keys(const SweepSpec& spec, std::string_view toml_text, const std::string& source = "<string>");

// The number of points: the product of the axes' lengths, or their common
// length when zipped (unequal lengths are an error naming them); 1 for no axes
// (the scenario itself). More than kMaxSweepPoints, or an axis without values,
// is an error.
std::size_t point_count(const SweepSpec& spec);

// Point i in [0, point_count): product in row-major order (the last axis
// varies fastest, the first slowest); zip: the i-th value of every axis.
// Throws std::out_of_range for i >= point_count.
SweepPoint sweep_point(const SweepSpec& spec, std::size_t i);

// All points, in sweep_point's order.
std::vector<SweepPoint> expand(const SweepSpec& spec);

}  // namespace adrc::scenario
