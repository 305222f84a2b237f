// The samples of a Monte Carlo over plant uncertainty (scenario/uncertainty_spec.hpp):
// sample i is a point, one (path, value) per parameter for scenario::set_numeric, and
// a pure function of (seed, N, i) and the nominals: the same on any thread,
// shard or machine, in any order of calls.
//
// Each sample is first a point u of (0, 1)^D (unit), D the number of parameters:
//   random  u_{i,d} = ((h >> 12) + 1/2) / 2^52, h a splitmix64 hash of (seed, i, d)
//   lhs     Latin hypercube: u_{i,d} = (perm_d[i] + jitter) / N, perm_d a
//           permutation of 0..N-1 from (seed, d) alone (Fisher-Yates), the
//           jitter in (0, 1) a hash of (seed, i, d); each stratum
//           [k/N, (k+1)/N) of each dimension holds exactly one sample
//   sobol   Boost.Random's Sobol sequence (Joe-Kuo direction numbers, in
//           gray-code order, as scipy.stats.qmc.Sobol(scramble=False)), without
//           its first point (all zeros): sample i is the sequence's point i + 1.
//           A seed other than 0 XORs dimension d with a random digital shift
//           (a hash of (seed, d)), which keeps the net's strata; seed 0 is
//           the plain sequence. N a power of 2 balances it best.
// then mapped by each distribution's inverse CDF (uncertainty_spec.hpp); a
// truncated normal through Phi^-1(Phi(a) + u (Phi(b) - Phi(a))), evaluated
// in whichever tail keeps its accuracy, and clamped to [min, max].
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "adrc/scenario/sweep_spec.hpp"
#include "adrc/scenario/uncertainty_spec.hpp"

namespace adrc::studies {

// The value of dist at u in (0, 1); nominal is the file's number (used by relative only).
double inverse_cdf(const scenario::Distribution& dist, double u, double nominal);

class Sampler {
 public:
  // The spec is checked against the document (scenario::check_uncertainty); the
  // nominals of relative parameters are read from it. Errors are ScenarioErrors.
  Sampler(const scenario::UncertaintySpec& spec, std::string_view toml_text, const std::string& source = "<string>");

  std::size_t size() const { return n_; }                 // N
  std::size_t dimension() const { return keys_.size(); }  // D

  // Sample i in [0, N): u and its point. Throws std::out_of_range for i >= N.
  std::vector<double> unit(std::size_t i) const;
  scenario::SweepPoint point(std::size_t i) const;

 private:
  struct Sobol;  // Boost's engine at its first point, copied per sample

  std::size_t n_;
  scenario::UncertaintySpec::Method method_;
  std::uint64_t seed_;
  std::vector<std::string> keys_;
  std::vector<scenario::Distribution> dists_;
  std::vector<double> nominals_;
  std::vector<std::uint32_t> perm_;  // lhs: perm_d[i] at d N + i
  std::shared_ptr<const Sobol> sobol_;
};

}  // namespace adrc::studies
