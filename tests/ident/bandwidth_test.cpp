// Gao's bandwidth parameterization as LQ weights: the CARE's K for the
// chain with bandwidth_weights is the binomial K_i = C(n, i) omega^(n-i)/b0
// of (s + omega)^n, computed here by hand; 1e-8 relative (the CARE's
// residual is ~1e-15, the repeated pole makes K's conditioning ~1e-8).
#include <gtest/gtest.h>

#include <cmath>

#include "adrc/design/bandwidth.hpp"
#include "adrc/design/error.hpp"
#include "adrc/design/lqr.hpp"

namespace adrc::design {
namespace {

TEST(IdentBandwidth, LqWeightsGiveThePolesAtMinusOmegaC) {
  const double b0 = 4.5, w = 7.0;
  const double by_hand[4][4] = {{w / b0}, {w * w / b0, 2 * w / b0}, {w * w * w / b0, 3 * w * w / b0, 3 * w / b0},
                                {std::pow(w, 4) / b0, 4 * std::pow(w, 3) / b0, 6 * w * w / b0, 4 * w / b0}};
  for (int n = 1; n <= 4; ++n) {
    const PlantModel p = integrator_chain(n, b0);
    const BandwidthWeights bw = bandwidth_weights(n, b0, w);
    const LqrResult lq = lqr(p.A, p.Bu, bw.Q, bw.R);
    const Matrix K = bandwidth_gains(n, b0, w);
    for (int i = 0; i < n; ++i) {
      EXPECT_NEAR(lq.K(0, i), by_hand[n - 1][i], 1e-8 * by_hand[n - 1][i]) << "n = " << n << ", i = " << i;
      EXPECT_NEAR(K(0, i), by_hand[n - 1][i], 1e-12 * by_hand[n - 1][i]);
    }
  }
  EXPECT_THROW(bandwidth_weights(2, 0.0, 1.0), DesignError);
  EXPECT_THROW(bandwidth_weights(2, 1.0, -1.0), DesignError);
}

}  // namespace
}  // namespace adrc::design
