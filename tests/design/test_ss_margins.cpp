// Margins of a state-space loop (ss_margins.hpp) against the scalar-loop
// margins of the same transfer function written as a closed form.
#include <gtest/gtest.h>

#include <cmath>

#include "adrc/design/c2d.hpp"
#include "adrc/design/error.hpp"
#include "adrc/design/ss_margins.hpp"

namespace adrc::design {
namespace {

using cd = std::complex<double>;

// L = k / (s (s + 1)(s + 2)) in companion form.
StateSpace third_order(double k) {
  StateSpace s;
  s.A = Matrix{{0, 1, 0}, {0, 0, 1}, {0, -2, -3}};
  s.B = Matrix{{0}, {0}, {1}};
  s.C = Matrix{{k, 0, 0}};
  s.D = Matrix::Zero(1, 1);
  return s;
}

TEST(SsMargins, ThirdOrderMatchesTheClosedFormLoop) {
  // Same grid, same crossings: the two loops differ by rounding only (1e-12).
  for (double k : {1.0, 3.0, 12.0}) {
    const StateSpace sys = third_order(k);
    const std::vector<double> grid = frequency_grid(sys);
    const StabilityMargins m = margins(sys);
    const StabilityMargins ref =
        margins([k](double w) { const cd s(0, w); return k / (s * (s + 1.0) * (s + 2.0)); }, grid, 0);
    EXPECT_NEAR(m.gain_margin, 6 / k, 1e-10 * 6 / k);
    EXPECT_NEAR(m.gm_frequency, std::sqrt(2.0), 1e-10);
    ASSERT_EQ(m.pm_frequencies.size(), ref.pm_frequencies.size());
    EXPECT_NEAR(m.pm_frequency, ref.pm_frequency, 1e-12 * ref.pm_frequency);
    EXPECT_NEAR(m.phase_margin, ref.phase_margin, 1e-9);
    EXPECT_NEAR(m.disk_margin, ref.disk_margin, 1e-12);
  }
}

TEST(SsMargins, GridFromPolesAndNyquist) {
  // Poles 0, -1, -2: 0 is skipped, so the grid spans [1/100, 2 * 100].
  const std::vector<double> g = frequency_grid(third_order(1));
  EXPECT_NEAR(g.front(), 0.01, 1e-15);
  EXPECT_NEAR(g.back(), 200, 1e-12);
  StateSpace d = third_order(1);
  const Discretized z = c2d(d.A, d.B, 0.1, C2dMethod::zoh);
  d.A = z.Ad, d.B = z.Bd, d.Ts = 0.1;
  EXPECT_NEAR(frequency_grid(d).back(), 3.14159265358979323846 / 0.1, 1e-12);
}

TEST(SsMargins, RefusesNonScalarLoopsAndBadGrids) {
  StateSpace s = third_order(1);
  s.B = Matrix::Ones(3, 2);
  s.D = Matrix::Zero(1, 2);
  EXPECT_THROW(margins(s), DesignError);
  EXPECT_THROW(margins(third_order(1), {1.0, 0.5}), DesignError);
  EXPECT_THROW(margins(third_order(1), {-1.0, 0.5}), DesignError);
  EXPECT_THROW(margins(third_order(1), {1.0, NAN}), DesignError);
}

}  // namespace
}  // namespace adrc::design
