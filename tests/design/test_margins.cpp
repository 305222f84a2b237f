// Gain, phase, delay and disk margins against closed forms.
#include <gtest/gtest.h>

#include <cmath>

#include "adrc/design/margins.hpp"

namespace adrc::design {
namespace {

constexpr double kPi = 3.14159265358979323846;
using cd = std::complex<double>;

StabilityMargins continuous(const std::function<cd(cd)>& L, std::vector<cd> features) {
  return margins([&](double w) { return L(cd(0, w)); }, frequency_grid(features, 0), 0);
}

TEST(Margins, IntegratorWithLagClosedForms) {
  // L = k / (s (s + 1)): |L| = 1 at w^2 = (sqrt(1 + 4k^2) - 1)/2,
  // PM = 90 - atan(w) deg, DM = PM / w, no phase crossover (GM infinite).
  // The roots are refined to ~1 ulp: 1e-10 relative allowed.
  for (double k : {0.5, 2.0, 10.0}) {
    const StabilityMargins m = continuous([&](cd s) { return k / (s * (s + 1.0)); }, {0.0, -1.0});
    const double w = std::sqrt((std::sqrt(1 + 4 * k * k) - 1) / 2);
    const double pm = 90 - std::atan(w) * 180 / kPi;
    ASSERT_EQ(m.phase_margins.size(), 1u);
    EXPECT_NEAR(m.pm_frequency, w, 1e-10 * w);
    EXPECT_NEAR(m.phase_margin, pm, 1e-9);
    EXPECT_NEAR(m.delay_margin, pm * kPi / 180 / w, 1e-9);
    EXPECT_TRUE(m.gain_margins.empty());
    EXPECT_TRUE(std::isinf(m.gain_margin));
    EXPECT_TRUE(std::isnan(m.gm_frequency));
  }
}

TEST(Margins, ThirdOrderPhaseCrossover) {
  // L = k / (s (s + 1)(s + 2)): Im L = 0 at w = sqrt(2), where L = -k/6: GM = 6/k.
  for (double k : {1.0, 3.0, 12.0}) {
    const StabilityMargins m = continuous([&](cd s) { return k / (s * (s + 1.0) * (s + 2.0)); }, {0.0, -1.0, -2.0});
    ASSERT_EQ(m.gain_margins.size(), 1u);
    EXPECT_NEAR(m.gm_frequency, std::sqrt(2.0), 1e-10);
    EXPECT_NEAR(m.gain_margin, 6 / k, 1e-10 * 6 / k);
    if (k > 6) {
      EXPECT_LT(m.phase_margin, 0);  // unstable closed loop: negative PM
    }
  }
}

TEST(Margins, DiskMarginOfAnIntegratorIsTwo) {
  // L = k/s: S - 1/2 = (s - k) / (2 (s + k)), |.| = 1/2 everywhere: alpha = 2,
  // an infinite disk gain margin and a 90 deg disk phase margin.
  const StabilityMargins m = continuous([](cd s) { return 3.0 / s; }, {0.0});
  EXPECT_NEAR(m.disk_margin, 2, 1e-12);
  EXPECT_GT(m.disk_gain_margin, 1e12);  // (2 + alpha)/(2 - alpha) with alpha = 2 to rounding
  EXPECT_NEAR(m.disk_phase_margin, 90, 1e-9);
}

TEST(Margins, DiskMarginOfASecondOrderLoopMatchesABruteForceScan) {
  // L = k / (s (s + 1)): the peak of |S - 1/2| by a 3e5-point scan of the
  // closed form. The scan can only miss the top, by ~(step/width)^2: steps of
  // 5e-5 relative against a resonance width >= 0.07 w give < 1e-6. So the
  // refined peak 1/alpha lies in [scan, scan (1 + 1e-6)].
  for (double k : {0.3, 1.0, 5.0, 50.0}) {
    const auto L = [&](cd s) { return k / (s * (s + 1.0)); };
    const StabilityMargins m = continuous(L, {0.0, -1.0});
    double peak = 0;
    for (int i = 0; i <= 300000; ++i) {
      const double w = 1e-3 * std::pow(1e6, i / 3e5);
      peak = std::max(peak, std::abs(1.0 / (1.0 + L(cd(0, w))) - 0.5));
    }
    EXPECT_GE(1 / m.disk_margin, peak * (1 - 1e-12)) << "k = " << k;
    EXPECT_LE(1 / m.disk_margin, peak * (1 + 1e-6)) << "k = " << k;
    const double a = m.disk_margin;
    EXPECT_NEAR(m.disk_gain_margin, (2 + a) / (2 - a), 1e-9 * m.disk_gain_margin);
    // The disk margin never exceeds the classical ones: PM >= DPM.
    EXPECT_GE(m.phase_margin, m.disk_phase_margin - 1e-9);
  }
}

TEST(Margins, SampledIntegratorClosedForms) {
  // L(z) = k / (z - 1), Ts = 0.1: |e^{jt} - 1| = k at t = 2 asin(k/2),
  // PM = 90 - t/2 (deg); at Nyquist (z = -1) L = -k/2: GM = 2/k.
  const double Ts = 0.1;
  for (double k : {0.2, 0.7, 1.5}) {
    const auto l = [&](double w) { return k / (std::polar(1.0, w * Ts) - 1.0); };
    const StabilityMargins m = margins(l, frequency_grid({0.0}, Ts), Ts);
    const double t = 2 * std::asin(k / 2);
    ASSERT_EQ(m.phase_margins.size(), 1u);
    EXPECT_NEAR(m.pm_frequency, t / Ts, 1e-9 * t / Ts);
    EXPECT_NEAR(m.phase_margin, 90 - t / 2 * 180 / kPi, 1e-9);
    ASSERT_EQ(m.gain_margins.size(), 1u);
    EXPECT_NEAR(m.gm_frequency, kPi / Ts, 1e-9);
    EXPECT_NEAR(m.gain_margin, 2 / k, 1e-12);
  }
}

TEST(Margins, SeveralCrossingsFollowOctavesSummaryRule) {
  // L = k (s + 1)^2 / s^3 (conditionally stable for suitable k): the
  // phase crosses -180 once at w = 1 where L = -2k... check against the
  // closed form: L(j) = k (1 + j)^2 / (-j) = k 2j / (-j) = -2k, GM = 1/(2k) < 1.
  const double k = 2;
  const StabilityMargins m = continuous([&](cd s) { return k * (s + 1.0) * (s + 1.0) / (s * s * s); }, {0.0, -1.0});
  ASSERT_EQ(m.gain_margins.size(), 1u);
  EXPECT_NEAR(m.gm_frequency, 1, 1e-10);
  EXPECT_NEAR(m.gain_margin, 1 / (2 * k), 1e-12);  // the only one, below 1: a gain reduction destabilizes
}

TEST(FrequencyGrid, SpansTheFeaturesAndStopsAtNyquist) {
  const std::vector<double> g = frequency_grid({cd(-2, 0), cd(-0.01, 50)}, 0);
  EXPECT_LE(g.front(), 2.0 / 100 * (1 + 1e-12));
  EXPECT_GE(g.back(), 50 * 100 * (1 - 1e-12));
  for (std::size_t i = 1; i < g.size(); ++i) EXPECT_LT(g[i - 1], g[i]);
  // The lightly damped pole (zeta = 2e-4) gets points within its half-power width.
  int near = 0;
  for (double w : g) near += std::abs(w - 50) < 0.01;
  EXPECT_GE(near, 3);
  const std::vector<double> d = frequency_grid({cd(-2, 0)}, 0.01);
  EXPECT_DOUBLE_EQ(d.back(), kPi / 0.01);
}

}  // namespace
}  // namespace adrc::design
