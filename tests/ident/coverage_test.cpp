// Coverage of the 95% intervals: a known first-order plant with dead time
// (Kp = 2, Tp1 = 0.5 s, Td = 0.33 s: 6.6 samples of 50 ms), driven by a
// seeded random binary input and measured with white noise (std 0.05, about
// 2.5% of the response), fitted in 200 seeded experiments. Each interval
// value +- 1.96 SE must hold the true value in 90-99% of the runs (the
// brief's band: 95% expected; with 200 runs a binomial's 95% range is
// 92-98%). The data are simulated in closed form, independently of the
// model's simulator: between the input's switches the first-order response
// relaxes exponentially, y(t) = y_s + (y(t_s) - y_s) e^{-(t - t_s)/Tp1}.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "adrc/ident/identify.hpp"

namespace adrc::ident {
namespace {

Experiment noisy_fopdt(unsigned seed, double K, double T, double L, double y0, double noise) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0, noise);
  std::uniform_int_distribution<int> hold(8, 30);
  const double h = 0.05;
  const int N = 400;
  Experiment e;
  e.name = e.source = "coverage";
  e.input_name = "u";
  e.output_name = "y";
  std::vector<double> switches{0}, levels{0};  // u = levels[i] from switches[i]
  double level = 0;
  for (int k = 0; k < N;) {
    k += hold(rng);
    level = level == 0 ? 1 : 0;
    switches.push_back(k * h);
    levels.push_back(level);
  }
  for (int k = 0; k < N; ++k) {
    const double t = k * h;
    e.t.push_back(t);
    std::size_t i = 0;
    while (i + 1 < switches.size() && switches[i + 1] <= t + 1e-12) ++i;
    e.u.push_back(levels[i]);
    // The output: the input delayed by L, relaxing between its switches.
    double x = 0, now = 0;
    for (std::size_t j = 1; j < switches.size() && switches[j] + L < t; ++j) {
      x = K * levels[j - 1] + (x - K * levels[j - 1]) * std::exp(-(switches[j] + L - now) / T);
      now = switches[j] + L;
      i = j;
    }
    std::size_t active = 0;
    while (active + 1 < switches.size() && switches[active + 1] + L < t) ++active;
    x = K * levels[active] + (x - K * levels[active]) * std::exp(-(t - now) / T);
    e.y.push_back(y0 + x + n(rng));
    e.line.push_back(k + 2);
  }
  return e;
}

TEST(IdentCoverage, FirstOrderDeadTime95PercentIntervals) {
  const double K = 2, T = 0.5, L = 0.33, y0 = 0.4;
  const std::array<double, 4> truth{K, T, L, y0};
  std::array<int, 4> inside{};
  const int runs = 200;
  IdentifyOptions o;
  o.model = parse_model("fopdt");
  for (int run = 0; run < runs; ++run) {
    const IdentifyResult r = identify({noisy_fopdt(1000 + run, K, T, L, y0, 0.05)}, o);
    std::array<Estimate, 4> est{r.parameters[0], r.parameters[1], r.parameters[2], r.experiments[0].initial[0]};
    for (std::size_t j = 0; j < 4; ++j)
      if (est[j].ci95_low() <= truth[j] && truth[j] <= est[j].ci95_high()) ++inside[j];
  }
  const char* names[] = {"Kp", "Tp1", "Td", "y0"};
  for (std::size_t j = 0; j < 4; ++j) {
    const double share = 100.0 * inside[j] / runs;
    RecordProperty(names[j], std::to_string(share));
    std::printf("coverage of %s: %.1f%%\n", names[j], share);
    EXPECT_GE(share, 90) << names[j];
    EXPECT_LE(share, 99) << names[j];
  }
}

}  // namespace
}  // namespace adrc::ident
