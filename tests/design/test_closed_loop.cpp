// The case study's loop: values from scipy 1.10 / numpy 1.24 (computed once:
// scipy.linalg.solve_continuous_are, scipy.linalg.expm and numpy.linalg.eigvals
// on the same matrices, written out independently of this code), and the
// closed form of the separation principle.
#include <gtest/gtest.h>

#include <cmath>

#include "adrc/design/design.hpp"
#include "adrc/design/observer.hpp"
#include "adrc/design/paper_plants.hpp"
#include "case_study_spec.hpp"

namespace {

using namespace adrc::design;
using adrc::core::EsoForm;

using test::case_study;

TEST(ClosedLoop, SlowestModeMatchesTheSeparationClosedForm) {
  // On the design model the loop's poles are eig(A - B_u (K_LQ + Pi Gamma))
  // and the observer's. With k = K_LQ + [0, gamma22/10]: s^2 + (10 k2 - 1/40) s
  // + (10 k1 - 1/40). Tolerance 1e-6 absolute: the triple observer pole at
  // -400 is computed to ~1e-3, but it does not couple into the slow pair.
  const double K1 = 0.44972058, K2 = 0.31864928;  // scipy, see header
  for (double g22 : {0.0, 1.0, 10.0, 100.0}) {
    const Design d = design(case_study(g22));
    const double b = 10 * (K2 + g22 / 10) - 1.0 / 40, c = 10 * K1 - 1.0 / 40;
    const double disc = b * b - 4 * c;
    const double slow = disc < 0 ? -b / 2 : (-b + std::sqrt(disc)) / 2;
    EXPECT_NEAR(d.continuous.slowest_rate, slow, 1e-6) << "Gamma22 = " << g22;
  }
}

TEST(ClosedLoop, LargerGammaSlowsTheSlowestMode) {
  // Remark 2 says a larger Gamma converges faster; the slowest pole says
  // otherwise: -1.5807 (Gamma = 0), -0.3491 (diag(1,10)), -0.04337 (diag(1,100)).
  EXPECT_NEAR(design(case_study(0)).continuous.slowest_rate, -1.580746395153, 1e-6);
  EXPECT_NEAR(design(case_study(10)).continuous.slowest_rate, -0.349051819379, 1e-6);
  EXPECT_NEAR(design(case_study(100)).continuous.slowest_rate, -0.043369736562, 1e-6);
}

TEST(ClosedLoop, SampledSpectralRadiusDependsOnTheDiscretization) {
  // scipy, Ts = 1 ms, Gamma = 0 (predictor form): forward Euler 0.998420235650,
  // ZOH of the continuous observer 1.001106959109 (unstable). Tolerance 1e-9:
  // the radius is a simple eigenvalue, well conditioned.
  DesignSpec s = case_study(0);
  s.Gamma = Matrix::Zero(2, 2);
  s.Ts = 1e-3;
  s.discretization = EsoDiscretization::euler;
  const Design de = design(s);
  ASSERT_TRUE(de.sampled);
  EXPECT_NEAR(de.sampled->spectral_radius, 0.998420235650, 1e-9);
  EXPECT_TRUE(de.warnings.empty());
  s.discretization = EsoDiscretization::zoh;
  const Design dz = design(s);
  EXPECT_NEAR(dz.sampled->spectral_radius, 1.001106959109, 1e-9);
  ASSERT_EQ(dz.warnings.size(), 1u);
  EXPECT_NE(dz.warnings[0].find("spectral radius 1.001107"), std::string::npos);
  // Gamma = diag(1, 10): euler 0.999650948186, zoh 0.999335395211.
  s = case_study(10);
  s.Ts = 1e-3;
  EXPECT_NEAR(design(s).sampled->spectral_radius, 0.999650948186, 1e-9);
  s.discretization = EsoDiscretization::zoh;
  EXPECT_NEAR(design(s).sampled->spectral_radius, 0.999335395211, 1e-9);
}

TEST(ClosedLoop, SampledTendsToContinuousAsTsShrinks) {
  // ln(rho)/Ts converges to the continuous slowest rate, O(Ts).
  DesignSpec s = case_study(10);
  const double cont = design(s).continuous.slowest_rate;
  s.Ts = 1e-5;
  for (auto method : {EsoDiscretization::euler, EsoDiscretization::zoh, EsoDiscretization::matched})
    for (auto form : {EsoForm::predictor, EsoForm::current}) {
      s.discretization = method;
      s.form = form;
      EXPECT_NEAR(design(s).sampled->slowest_rate, cont, 1e-3);
    }
}

}  // namespace
