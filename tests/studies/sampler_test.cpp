// The sampler: purity (any order, object, thread or shard gives the same
// samples), the Latin hypercube's strata, the marginals of every distribution
// under every method (Kolmogorov-Smirnov against the exact CDFs, written here
// with std::erfc rather than Boost), and Sobol's first points against the
// sequence worked out by hand from Joe & Kuo's direction numbers.
#include "adrc/studies/sampler.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <thread>
#include <vector>

#include "adrc/scenario/scenario.hpp"
#include "studies_test_util.hpp"

namespace adrc::studies {
namespace {

using scenario::UncertaintySpec;
using Method = UncertaintySpec::Method;

// Only the numbers matter to the sampler: the nominals, and the paths' existence.
const std::string kText = "[p]\nuniform = 1.0\nrelative = 10.0\nnormal = 0.0\ntruncated = 0.0\nfar = 0.0\n"
                          "log = 1.0\ndiscrete = 1\n";
constexpr double kInf = std::numeric_limits<double>::infinity();

UncertaintySpec spec(std::size_t n, Method method, std::uint64_t seed) {
  UncertaintySpec s;
  s.samples = n;
  s.method = method;
  s.seed = seed;
  s.parameters = {
      {"p.uniform", scenario::Uniform{8, 13}},
      {"p.relative", scenario::Relative{0.2}},  // uniform on [8, 12]
      {"p.normal", scenario::Normal{10, 0.5}},
      {"p.truncated", scenario::Normal{10, 0.5, 9.6, 11.5}},
      {"p.far", scenario::Normal{0, 1, 30, 31}},  // 30 std out: only the upper tail's complement resolves it
      {"p.log", scenario::LogUniform{1e-3, 1e-1}},
      {"p.discrete", scenario::Discrete{{0.9, 1.0, 1.1, 1.3}}},
  };
  return s;
}

const Method kMethods[] = {Method::random, Method::lhs, Method::sobol};

std::vector<scenario::SweepPoint> points(const Sampler& s, std::size_t first, std::size_t last) {
  std::vector<scenario::SweepPoint> out;
  for (std::size_t i = first; i < last; ++i) out.push_back(s.point(i));
  return out;
}

TEST(Sampler, SampleIIsAPureFunctionOfSeedNAndI) {
  for (const Method m : kMethods) {
    const std::size_t n = 257;
    const Sampler a(spec(n, m, 42), kText), b(spec(n, m, 42), kText);
    ASSERT_EQ(a.size(), n);
    ASSERT_EQ(a.dimension(), 7u);
    const std::vector<scenario::SweepPoint> whole = points(a, 0, n);
    // Reverse order, another object.
    for (std::size_t i = n; i-- > 0;) ASSERT_EQ(b.point(i), whole[i]) << i;
    // Shards [0, 100), [100, 101), [101, n) concatenated, from fresh objects.
    std::vector<scenario::SweepPoint> shards;
    for (const auto& [first, last] : {std::pair<std::size_t, std::size_t>{0, 100}, {100, 101}, {101, n}}) {
      const std::vector<scenario::SweepPoint> part = points(Sampler(spec(n, m, 42), kText), first, last);
      shards.insert(shards.end(), part.begin(), part.end());
    }
    EXPECT_EQ(shards, whole);
    // Two threads sharing one object.
    std::vector<scenario::SweepPoint> threaded(n);
    const auto run = [&](std::size_t first) {
      for (std::size_t i = first; i < n; i += 2) threaded[i] = a.point(i);
    };
    std::thread t0(run, 0), t1(run, 1);
    t0.join();
    t1.join();
    EXPECT_EQ(threaded, whole);
    // Another seed gives other samples.
    EXPECT_NE(Sampler(spec(n, m, 43), kText).point(5), whole[5]);
    // Points carry the parameters' paths in order.
    EXPECT_EQ(whole[0][0].first, "p.uniform");
    EXPECT_EQ(whole[0][6].first, "p.discrete");
  }
  // Random sample i does not depend on N (lhs's does: its strata are 1/N wide).
  EXPECT_EQ(Sampler(spec(10, Method::random, 7), kText).unit(3), Sampler(spec(1000, Method::random, 7), kText).unit(3));
}

TEST(Sampler, LatinHypercubeHasOneSampleInEachStratum) {
  for (const std::size_t n : {1u, 2u, 7u, 1000u, 4099u}) {
    const Sampler s(spec(n, Method::lhs, 3), kText);
    std::vector<std::vector<int>> hits(s.dimension(), std::vector<int>(n, 0));
    for (std::size_t i = 0; i < n; ++i) {
      const std::vector<double> u = s.unit(i);
      for (std::size_t d = 0; d < u.size(); ++d) {
        ASSERT_GT(u[d], 0);
        ASSERT_LT(u[d], 1);
        ++hits[d][static_cast<std::size_t>(std::floor(u[d] * static_cast<double>(n)))];
      }
    }
    for (std::size_t d = 0; d < s.dimension(); ++d)
      EXPECT_TRUE(std::all_of(hits[d].begin(), hits[d].end(), [](int h) { return h == 1; })) << "N " << n << " d " << d;
  }
}

// ------------------------------------------------------------------ marginals

double phi(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }   // P(Z < x)
double upper(double x) { return 0.5 * std::erfc(x / std::sqrt(2.0)); }  // P(Z > x), accurate far out

// The Kolmogorov-Smirnov statistic of x against the CDF F.
double ks(std::vector<double> x, const std::function<double(double)>& F) {
  std::sort(x.begin(), x.end());
  const double n = static_cast<double>(x.size());
  double d = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    const double f = F(x[k]);
    d = std::max({d, (static_cast<double>(k) + 1) / n - f, f - static_cast<double>(k) / n});
  }
  return d;
}

TEST(Sampler, MarginalsMatchTheirDistributions) {
  // N = 20000: the KS statistic of a correct sampler exceeds 1.95 / sqrt(N)
  // (the asymptotic critical value at the 1e-3 level) with probability 1e-3;
  // lhs and sobol, being stratified, stay far below it. Discrete frequencies
  // within 4 binomial sigma.
  const std::size_t n = 20000;
  const double critical = 1.95 / std::sqrt(static_cast<double>(n));
  const std::vector<std::function<double(double)>> cdf = {
      [](double x) { return (x - 8) / 5; },
      [](double x) { return (x - 8) / 4; },
      [](double x) { return phi((x - 10) / 0.5); },
      [](double x) { return (phi((x - 10) / 0.5) - phi(-0.8)) / (phi(3.0) - phi(-0.8)); },
      [](double x) { return (upper(30) - upper(x)) / (upper(30) - upper(31)); },
      [](double x) { return (std::log(x) - std::log(1e-3)) / (std::log(1e-1) - std::log(1e-3)); },
  };
  const double bounds[][2] = {{8, 13}, {8, 12}, {-kInf, kInf}, {9.6, 11.5}, {30, 31}, {1e-3, 1e-1}};
  for (const Method m : kMethods) {
    const Sampler s(spec(n, m, 2024), kText);
    std::vector<std::vector<double>> x(7);
    for (std::size_t i = 0; i < n; ++i) {
      const scenario::SweepPoint p = s.point(i);
      for (std::size_t d = 0; d < 7; ++d) x[d].push_back(p[d].second);
    }
    for (std::size_t d = 0; d < cdf.size(); ++d) {
      const auto [lo, hi] = std::minmax_element(x[d].begin(), x[d].end());
      EXPECT_GE(*lo, bounds[d][0]) << "method " << static_cast<int>(m) << " d " << d;
      EXPECT_LE(*hi, bounds[d][1]) << "method " << static_cast<int>(m) << " d " << d;
      EXPECT_LT(ks(x[d], cdf[d]), critical) << "method " << static_cast<int>(m) << " d " << d;
    }
    const double values[] = {0.9, 1.0, 1.1, 1.3};
    const double sigma = std::sqrt(static_cast<double>(n) * 0.25 * 0.75);
    for (const double v : values) {
      const auto count = static_cast<double>(std::count(x[6].begin(), x[6].end(), v));
      EXPECT_LT(std::fabs(count - static_cast<double>(n) / 4), 4 * sigma)
          << "method " << static_cast<int>(m) << " " << v;
    }
    const auto listed = [&](double v) { return std::count(std::begin(values), std::end(values), v) == 1; };
    EXPECT_TRUE(std::all_of(x[6].begin(), x[6].end(), listed));
  }
}

TEST(Sampler, InverseCdfAtTheEnds) {
  const double tiny = 0x1p-53, top = 1 - 0x1p-53;  // the extreme u of random and lhs
  EXPECT_EQ(inverse_cdf(scenario::Uniform{8, 13}, 0.5, 0), 10.5);
  EXPECT_EQ(inverse_cdf(scenario::Relative{0.2}, 0.75, -10), -11);
  EXPECT_EQ(inverse_cdf(scenario::Discrete{{1, 2, 3}}, top, 0), 3);
  EXPECT_EQ(inverse_cdf(scenario::Discrete{{1, 2, 3}}, tiny, 0), 1);
  EXPECT_EQ(inverse_cdf(scenario::Normal{10, 2}, 0.5, 0), 10);
  // Phi^-1(2^-53) = -8.209536151601387 (scipy.stats.norm.ppf(2**-53)); to 1e-12,
  // and the upper end from its complement (1 - u = 2^-53 exactly) the same.
  EXPECT_NEAR(inverse_cdf(scenario::Normal{0, 1}, tiny, 0), -8.209536151601387, 1e-12);
  EXPECT_NEAR(inverse_cdf(scenario::Normal{0, 1}, top, 0), 8.209536151601387, 1e-12);
  // Truncated 37 std out (mass 5.7e-300): still inside, and ordered.
  const scenario::Normal far{0, 1, 37, kInf};
  EXPECT_GE(inverse_cdf(far, tiny, 0), 37);
  EXPECT_LT(inverse_cdf(far, 0.5, 0), inverse_cdf(far, top, 0));
  EXPECT_NEAR(inverse_cdf(scenario::LogUniform{1e-3, 1e-1}, 0.5, 0), 1e-2, 1e-15);
}

// --------------------------------------------------------------------- sobol

TEST(Sampler, SobolIsThePublishedSequenceWithoutItsZeroPoint) {
  // Gray-code order (Antonov-Saleev), direction numbers v_k = m_k / 2^k:
  // dimension 1 m_k = 1 (van der Corput); dimension 2 (x + 1, m_1 = 1)
  // m_k = 2 m_{k-1} ^ m_{k-1} = 1, 3, 5, 15; dimension 3 (x^2 + x + 1, Joe-Kuo's
  // m_1, m_2 = 1, 3) m_k = 2 m_{k-1} ^ 4 m_{k-2} ^ m_{k-2} = 1, 3, 3, 9.
  // Point n XORs v_k over the set bits k of gray(n) = n ^ (n >> 1); the same
  // as scipy.stats.qmc.Sobol(3, scramble=False) from its second row on.
  const double expected[][3] = {{0.5, 0.5, 0.5},         {0.75, 0.25, 0.25},    {0.25, 0.75, 0.75},
                                {0.375, 0.375, 0.625},   {0.875, 0.875, 0.125}, {0.625, 0.125, 0.875},
                                {0.125, 0.625, 0.375},   {0.1875, 0.3125, 0.9375}};
  UncertaintySpec s;
  s.samples = 8;
  s.method = Method::sobol;
  s.parameters = {{"p.uniform", scenario::Uniform{0, 1}}, {"p.log", scenario::Uniform{0, 1}}, {"p.far", scenario::Uniform{0, 1}}};
  const Sampler sobol(s, kText);
  for (std::size_t i = 0; i < 8; ++i)
    EXPECT_EQ(sobol.unit(i), std::vector<double>(std::begin(expected[i]), std::end(expected[i]))) << i;
  // Seeking far, in 5 dimensions: scipy.stats.qmc.Sobol(5, scramble=False).random(1002)[1001].
  s.samples = 1001;
  s.parameters.push_back({"p.normal", scenario::Uniform{0, 1}});
  s.parameters.push_back({"p.truncated", scenario::Uniform{0, 1}});
  EXPECT_EQ(Sampler(s, kText).unit(1000),
            (std::vector<double>{0.7197265625, 0.5966796875, 0.0185546875, 0.1767578125, 0.7802734375}));
}

TEST(Sampler, RandomIsTheDocumentedHash) {
  // u = ((h >> 12) + 1/2) / 2^52, h = the splitmix64 chain of (seed, 1, i, d)
  // (sampler.cpp), from a Python transcription of the formula: a change to the
  // hash changes every study's samples, so it is pinned here.
  UncertaintySpec s = spec(20000, Method::random, 1);
  const Sampler r(s, kText);
  EXPECT_EQ(r.unit(0)[0], 0.7867101553239043);
  EXPECT_EQ(r.unit(0)[1], 0.17928534074863067);
  EXPECT_EQ(r.unit(12345)[6], 0.778636831486149);
}

TEST(Sampler, ShiftedSobolKeepsItsStrata) {
  // The first 2^m points of the sequence fill the 2^m strata of each dimension
  // once; a digital shift permutes the strata. Without the zero point, the
  // first 2^m - 1 samples leave exactly one stratum empty in each dimension.
  const std::size_t strata = 1024;
  const Sampler s(spec(strata - 1, Method::sobol, 99), kText);
  std::vector<std::vector<int>> hits(s.dimension(), std::vector<int>(strata, 0));
  for (std::size_t i = 0; i + 1 < strata; ++i) {
    const std::vector<double> u = s.unit(i);
    for (std::size_t d = 0; d < u.size(); ++d) ++hits[d][static_cast<std::size_t>(u[d] * strata)];
  }
  std::size_t moved = 0;  // dimensions whose empty stratum is not the plain sequence's, 0
  for (std::size_t d = 0; d < s.dimension(); ++d) {
    EXPECT_EQ(std::count(hits[d].begin(), hits[d].end(), 1), static_cast<long>(strata - 1)) << d;
    moved += hits[d][0] != 0;
  }
  EXPECT_GT(moved, 0u);
}

TEST(Sampler, Errors) {
  UncertaintySpec bad = spec(10, Method::random, 0);
  bad.parameters[1].key = "p.missing";
  EXPECT_THAT(test::error_of([&] { Sampler(bad, kText, "t.toml"); }),
              ::testing::HasSubstr("t.toml: [[uncertainty.parameter]][1] key: unknown path \"p.missing\""));
  const Sampler s(spec(10, Method::lhs, 0), kText);
  EXPECT_THROW(s.point(10), std::out_of_range);
  EXPECT_THROW(s.unit(10), std::out_of_range);
}

}  // namespace
}  // namespace adrc::studies
