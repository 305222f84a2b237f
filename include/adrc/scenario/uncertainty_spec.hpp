// Plant uncertainty for a Monte Carlo run (`adrc robust`, docs/scenarios.md,
// "[uncertainty]"): how many samples, how they are drawn, and a distribution for
// each uncertain number of the scenario, named by its path (scenario_paths.hpp).
// The samples themselves are studies/sampler.hpp's.
//
//   [uncertainty]
//   samples = 1000                      # N, 1 <= N <= kMaxSweepPoints; required
//   method = "lhs"                      # "random" | "lhs" | "sobol"; default "random"
//   seed = 1                            # an integer >= 0; default 0
//   [[uncertainty.parameter]]           # at least one
//   key = "simulation.plant.b"
//   uniform = [8.0, 13.0]               # exactly one of the distributions below
//
// Distributions (u is the sample's uniform number in (0, 1)):
//   uniform = [lo, hi]                  lo < hi, hi - lo finite: lo + u (hi - lo)
//   relative = r                        0 < r < 1: nominal (1 + r (2u - 1)), the
//                                       nominal being the file's own number at key
//                                       (finite, nonzero); r < 1 keeps its sign
//   normal = {mean, std[, min][, max]}  std > 0; with min and/or max, truncated
//                                       to [min, max] (min < max, with a mass of at
//                                       least the smallest normal double: within
//                                       about 37.5 std of the mean)
//   loguniform = [lo, hi]               0 < lo < hi: exp(log lo + u (log hi - log lo))
//   values = [v1, ...]                  each equally likely: values[floor(u K)]
// Every number is finite (in code, a Normal's min or max may be +-inf). A TOML integer holds at most 2^63 - 1, so a seed read
// from a file is below 2^63; the C++ struct takes any 64-bit seed.
//
// Every error is a ScenarioError naming the file, the table
// ([[uncertainty.parameter]][i] and the distribution's key), the parameter's
// path, the offending value, what was expected and the line.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace adrc::scenario {

struct Uniform {
  double lo = 0, hi = 1;
};
struct Relative {
  double r = 0;  // the half width, relative to the nominal
};
struct Normal {
  double mean = 0, std = 1;
  // +-inf: untruncated on that side
  double min = -std::numeric_limits<double>::infinity(), max = std::numeric_limits<double>::infinity();
};
struct LogUniform {
  double lo = 1, hi = 10;
};
struct Discrete {
  std::vector<double> values;
};
using Distribution = std::variant<Uniform, Relative, Normal, LogUniform, Discrete>;

// The probability the untruncated normal puts on [min, max]: Phi(b) - Phi(a)
// for the standardized ends a, b, from the upper tail's complements when
// a >= 0, so a far tail keeps its relative accuracy. The parser refuses a
// mass below the smallest normal double (an interval about 37.5 std or more
// from the mean).
double normal_mass(const Normal& d);

// "uniform", "relative", "normal", "loguniform", "values": the key of its TOML spelling.
const char* kind_name(const Distribution& d);

// The most parameters method "sobol" takes: Boost.Random's table of direction
// numbers (checked against Boost in studies/sampler.cpp).
inline constexpr std::size_t kMaxSobolDimension = 3667;

struct UncertainParameter {
  std::string key;  // a numeric path of the scenario
  Distribution distribution;
};

struct UncertaintySpec {
  enum class Method { random, lhs, sobol };
  std::size_t samples = 0;  // N; 0 only in the empty spec (no table)
  Method method = Method::random;
  std::uint64_t seed = 0;
  std::vector<UncertainParameter> parameters;
};

// The [uncertainty] table of a scenario, or an empty spec without one. Its keys
// are checked against the document (as sweep_spec.hpp's check_keys: the message
// lists the paths that exist); no number may be sampled twice, nor a number of
// the [uncertainty] table itself. parse_scenario runs the same checks, so a bad
// [uncertainty] fails `adrc design` and `adrc run` too.
UncertaintySpec parse_uncertainty_table(std::string_view toml_text, const std::string& source = "<string>");

// The checks of parse_uncertainty_table on a spec built in code, against the
// document it samples: the same messages, without lines. An empty spec is an error.
void check_uncertainty(const UncertaintySpec& spec, std::string_view toml_text, const std::string& source = "<string>");

}  // namespace adrc::scenario
