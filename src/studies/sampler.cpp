// Samples of plant uncertainty (include/adrc/studies/sampler.hpp). Every random
// number is a splitmix64 hash of its coordinates (seed, stream, i, d), never a
// generator's state carried between samples, so sample i needs nothing but i.
#include "adrc/studies/sampler.hpp"

#include <boost/math/distributions/normal.hpp>
#include <boost/random/sobol.hpp>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <numeric>
#include <stdexcept>
#include <variant>

#include "adrc/scenario/scenario_paths.hpp"

namespace adrc::studies {
namespace {

static_assert(scenario::kMaxSobolDimension == boost::random::default_sobol_table::max_dimension);
static_assert(scenario::kMaxSweepPoints <= UINT32_MAX, "lhs permutations are stored as 32-bit");

constexpr std::uint64_t kGolden = 0x9e3779b97f4a7c15;

// splitmix64's output function (Steele, Lea & Flood 2014).
std::uint64_t finalize(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9;
  z = (z ^ (z >> 27)) * 0x94d049bb133111eb;
  return z ^ (z >> 31);
}

// Independent streams of one seed.
enum Stream : std::uint64_t { kRandom = 1, kJitter, kPermutation, kShift };

std::uint64_t hash(std::initializer_list<std::uint64_t> words) {
  std::uint64_t h = 0;
  for (const std::uint64_t w : words) h = finalize((h ^ w) + kGolden);
  return h;
}

// 64 random bits to (0, 1): the top 52 bits and a half, k + 1/2 exact below 2^52,
// so u lies in [2^-53, 1 - 2^-53], never 0 or 1.
double open_unit(std::uint64_t bits) { return (static_cast<double>(bits >> 12) + 0.5) * 0x1p-52; }

// splitmix64 (the generator) and an unbiased integer in [0, bound) by rejection.
struct SplitMix {
  std::uint64_t state;
  std::uint64_t operator()() { return finalize(state += kGolden); }
  std::uint64_t below(std::uint64_t bound) {
    const std::uint64_t reject = (0 - bound) % bound;  // 2^64 mod bound
    for (;;)
      if (const std::uint64_t x = (*this)(); x >= reject) return x % bound;
  }
};

// Phi^-1(Phi(a) + u (Phi(b) - Phi(a))) for the standardized ends, from the
// lower tail's probability below 1/2 and the upper tail's complement above.
double truncated_quantile(const scenario::Normal& g, double u) {
  const boost::math::normal z;
  const double a = (g.min - g.mean) / g.std, b = (g.max - g.mean) / g.std;
  const double mass = scenario::normal_mass(g);
  const double lower = cdf(z, a) + u * mass;                    // P(X < x)
  const double upper = cdf(complement(z, b)) + (1 - u) * mass;  // P(X > x)
  if (lower < 0.5) return lower > 0 ? quantile(z, lower) : a;
  return upper > 0 ? quantile(complement(z, upper)) : b;
}

}  // namespace

double inverse_cdf(const scenario::Distribution& dist, double u, double nominal) {
  if (const auto* d = std::get_if<scenario::Uniform>(&dist)) return std::clamp(d->lo + u * (d->hi - d->lo), d->lo, d->hi);
  if (const auto* d = std::get_if<scenario::Relative>(&dist)) return nominal * (1 + d->r * (2 * u - 1));
  if (const auto* d = std::get_if<scenario::Normal>(&dist))
    return std::clamp(d->mean + d->std * truncated_quantile(*d, u), d->min, d->max);
  if (const auto* d = std::get_if<scenario::LogUniform>(&dist)) {
    const double a = std::log(d->lo), b = std::log(d->hi);
    return std::clamp(std::exp(a + u * (b - a)), d->lo, d->hi);
  }
  const std::vector<double>& v = std::get<scenario::Discrete>(dist).values;
  const auto k = static_cast<std::size_t>(u * static_cast<double>(v.size()));
  return v[std::min(k, v.size() - 1)];
}

struct Sampler::Sobol {
  boost::random::sobol engine;
  std::vector<std::uint64_t> shift;  // per dimension; all 0 for seed 0
};

Sampler::Sampler(const scenario::UncertaintySpec& spec, std::string_view toml_text, const std::string& source)
    : n_(spec.samples), method_(spec.method), seed_(spec.seed) {
  scenario::check_uncertainty(spec, toml_text, source);
  for (const scenario::UncertainParameter& p : spec.parameters) {
    keys_.push_back(p.key);
    dists_.push_back(p.distribution);
    nominals_.push_back(
        std::holds_alternative<scenario::Relative>(p.distribution) ? scenario::numeric_value(toml_text, p.key, source) : 0.0);
  }
  const std::size_t dims = keys_.size();
  if (method_ == scenario::UncertaintySpec::Method::lhs) {
    perm_.resize(dims * n_);
    for (std::size_t d = 0; d < dims; ++d) {
      std::uint32_t* p = perm_.data() + d * n_;
      std::iota(p, p + n_, std::uint32_t{0});
      SplitMix g{hash({seed_, kPermutation, d})};
      for (std::size_t k = n_; k-- > 1;) std::swap(p[k], p[g.below(k + 1)]);  // Fisher-Yates
    }
  } else if (method_ == scenario::UncertaintySpec::Method::sobol) {
    Sobol s{boost::random::sobol(dims), std::vector<std::uint64_t>(dims, 0)};
    if (seed_ != 0)
      for (std::size_t d = 0; d < dims; ++d) s.shift[d] = hash({seed_, kShift, d});
    sobol_ = std::make_shared<const Sobol>(std::move(s));
  }
}

std::vector<double> Sampler::unit(std::size_t i) const {
  if (i >= n_) throw std::out_of_range("Sampler: sample " + std::to_string(i) + " of " + std::to_string(n_));
  const std::size_t dims = keys_.size();
  std::vector<double> u(dims);
  switch (method_) {
    case scenario::UncertaintySpec::Method::random:
      for (std::size_t d = 0; d < dims; ++d) u[d] = open_unit(hash({seed_, kRandom, i, d}));
      break;
    case scenario::UncertaintySpec::Method::lhs: {
      const double n = static_cast<double>(n_);
      for (std::size_t d = 0; d < dims; ++d) {
        const double k = perm_[d * n_ + i];
        double v = (k + open_unit(hash({seed_, kJitter, i, d}))) / n;
        // Rounding must not leave the stratum [k/N, (k+1)/N), as floor(v N) sees it.
        while (v * n >= k + 1) v = std::nextafter(v, 0.0);
        while (v * n < k) v = std::nextafter(v, 1.0);
        u[d] = v;
      }
      break;
    }
    case scenario::UncertaintySpec::Method::sobol: {
      boost::random::sobol e = sobol_->engine;
      e.seed(static_cast<std::uint64_t>(i));  // the sequence's point i + 1
      for (std::size_t d = 0; d < dims; ++d) {
        // 53 bits of a 64-bit fraction: exact for the plain sequence (N <= 2^53);
        // a shifted 0 (probability 2^-53) becomes half the step, 2^-54.
        const std::uint64_t x = (e() ^ sobol_->shift[d]) >> 11;
        u[d] = x ? static_cast<double>(x) * 0x1p-53 : 0x1p-54;
      }
      break;
    }
  }
  return u;
}

scenario::SweepPoint Sampler::point(std::size_t i) const {
  const std::vector<double> u = unit(i);
  scenario::SweepPoint p;
  p.reserve(u.size());
  for (std::size_t d = 0; d < u.size(); ++d) p.emplace_back(keys_[d], inverse_cdf(dists_[d], u[d], nominals_[d]));
  return p;
}

}  // namespace adrc::studies
