// Signals and the integration grid on their own (no design, no Eigen): the
// seeded gaussian's statistics, and breakpoints landing exactly on grid points.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "adrc/sim/grid.hpp"
#include "adrc/sim/signal.hpp"

namespace {

using namespace adrc::sim;

TEST(SimSignal, GaussianSampleStatisticsAgreeWithTheClt) {
  // n iid N(0,1) samples: the sample mean has std 1/sqrt(n), the sample
  // variance std sqrt(2/n), the lag-1 sample correlation std 1/sqrt(n); and
  // P(x < 0) has std 0.5/sqrt(n). Tolerances 5 standard deviations (a false
  // failure once in ~2e6 seeds), for three seeds.
  constexpr std::int64_t n = 1 << 20;
  const double sn = std::sqrt(static_cast<double>(n));
  for (const std::uint64_t seed : {0ULL, 1ULL, 0xdeadbeefULL}) {
    double s1 = 0, s2 = 0, lag = 0, prev = 0, neg = 0;
    for (std::int64_t k = 0; k < n; ++k) {
      const double v = gaussian_sample(seed, k);
      s1 += v;
      s2 += v * v;
      lag += v * prev;
      neg += v < 0 ? 1 : 0;
      prev = v;
    }
    const double mean = s1 / n, var = s2 / n - mean * mean;
    EXPECT_NEAR(mean, 0.0, 5 / sn) << "seed " << seed;
    EXPECT_NEAR(var, 1.0, 5 * std::sqrt(2.0) / sn) << "seed " << seed;
    EXPECT_NEAR(lag / n, 0.0, 5 / sn) << "seed " << seed;
    EXPECT_NEAR(neg / n, 0.5, 2.5 / sn) << "seed " << seed;
  }
  // Distinct seeds give distinct streams.
  EXPECT_NE(gaussian_sample(1, 0), gaussian_sample(2, 0));
}

TEST(SimSignal, NoiseIsHeldOverItsPeriodAndScaled) {
  const double sigma = 0.25, period = 0.01;
  const Signal s = Signal::noise(sigma, period, 42);
  for (std::int64_t k = 0; k < 200; ++k) {
    const double expect = sigma * gaussian_sample(42, k);
    const double t = static_cast<double>(k) * period;
    EXPECT_EQ(s(t), expect) << k;                   // right-continuous at the boundary
    EXPECT_EQ(s(t + 0.5 * period), expect) << k;    // held inside
    EXPECT_EQ(s.value_in_step(t + 0.9 * period, t + 0.4 * period), expect) << k;
  }
}

TEST(SimSignal, PulseStepAndSineValues) {
  const Signal p = Signal::pulse(0.1, 0.5, 2.0);
  EXPECT_EQ(p(0.0999999), 0.0);
  EXPECT_EQ(p(0.1), 2.0);
  EXPECT_EQ(p(0.4999999), 2.0);
  EXPECT_EQ(p(0.5), 0.0);
  const Signal s = Signal::sine(2.0, 3.0, 0.5) + Signal::step(1.0, -1.0);
  EXPECT_DOUBLE_EQ(s(0.7), 2.0 * std::sin(3.0 * 0.7 + 0.5));
  EXPECT_DOUBLE_EQ(s(1.0), 2.0 * std::sin(3.5) - 1.0);
}

TEST(SimSignal, SmoothMeansNoPiecewiseConstantTerm) {
  // The simulator reuses smooth signals' values across steps (simulator.hpp),
  // so a step, pulse or noise term anywhere must make the signal non-smooth.
  EXPECT_TRUE(Signal().smooth());
  EXPECT_TRUE((Signal::sine(1, 2) + Signal::constant(3)).smooth());
  EXPECT_FALSE((Signal::sine(1, 2) + Signal::step(0.5, 1)).smooth());
  EXPECT_FALSE((Signal::constant(1) + Signal::pulse(0.1, 0.5, 1)).smooth());
  EXPECT_FALSE((Signal::sine(1, 2) + Signal::noise(0.1, 1e-3, 1)).smooth());
  // For smooth signals the midpoint argument is irrelevant; for a pulse it decides.
  const Signal s = Signal::sine(2, 3) + Signal::constant(0.5);
  EXPECT_EQ(s.value_in_step(0.3, 0.1), s.value_in_step(0.3, 0.9));
  const Signal p = Signal::pulse(0.1, 0.5, 1);
  EXPECT_NE(p.value_in_step(0.1, 0.05), p.value_in_step(0.1, 0.15));
}

// All grid points of Grid(h, T, bps).
std::vector<GridPoint> points(double h, double T, std::vector<double> bps) {
  Grid g(h, T, std::move(bps), {});
  std::vector<GridPoint> out{g.current()};
  while (!g.done()) out.push_back(g.next());
  return out;
}

TEST(SimGrid, PulseEdgesLandExactlyOnGridPoints) {
  // h = 1e-4: k h in floating point is not 0.1 or 0.5 for any k in general
  // (1000 * 1e-4 != 0.1 is possible); the grid must hold the edges' values exactly.
  for (const double h : {1e-4, 1e-3, 0.03}) {
    const auto pts = points(h, 1.0, {0.5, 0.1, 0.1});
    bool at01 = false, at05 = false;
    for (std::size_t i = 1; i < pts.size(); ++i) {
      EXPECT_GT(pts[i].t, pts[i - 1].t);  // strictly increasing, no duplicates
      EXPECT_LE(pts[i].t - pts[i - 1].t, h * (1 + 1e-9));
      if (pts[i].t == 0.1) at01 = pts[i].breakpoint;
      if (pts[i].t == 0.5) at05 = pts[i].breakpoint;
    }
    EXPECT_TRUE(at01) << "h = " << h;
    EXPECT_TRUE(at05) << "h = " << h;
    EXPECT_EQ(pts.back().t, 1.0);
  }
}

TEST(SimGrid, OffGridBreakpointIsInsertedAndTheGridRealigns) {
  // h = 0.03: 0.1 falls between 0.09 and 0.12; the point after it is 0.12 = 4 h.
  const auto pts = points(0.03, 0.2, {0.1});
  std::size_t i = 0;
  while (pts[i].t != 0.1) ++i;
  EXPECT_FALSE(pts[i].regular);
  EXPECT_EQ(pts[i].k, 3u);
  EXPECT_DOUBLE_EQ(pts[i - 1].t, 0.09);
  EXPECT_DOUBLE_EQ(pts[i + 1].t, 0.12);
  EXPECT_TRUE(pts[i + 1].regular);
  EXPECT_EQ(pts[i + 1].k, 4u);
  // T = 0.2 is not a multiple of 0.03: the last step is shortened to end on it.
  EXPECT_EQ(pts.back().t, 0.2);
  EXPECT_DOUBLE_EQ(pts[pts.size() - 2].t, 0.18);
}

TEST(SimGrid, RegularPointCountOverTheCaseStudyHorizon) {
  // T / h = 1e5 steps; 0.1 and 0.5 snap onto regular points (no extra steps).
  const auto pts = points(1e-4, 10.0, {0.1, 0.5});
  EXPECT_EQ(pts.size(), 100001u);
  EXPECT_EQ(pts.back().k, 100000u);
}

}  // namespace
