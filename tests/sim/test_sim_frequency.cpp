// Steady-state sine response of the linear closed loop (the case study's
// design model, eq. 17, as the true plant, no input limit) against |T(j w)|
// assembled here from eqs. (1), (4)-(7), not through adrc's closed_loop.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include <Eigen/Dense>

#include "adrc/sim/simulate.hpp"
#include "test_support.hpp"

namespace {

using namespace adrc;

// K_LQ from scipy.linalg.solve_continuous_are(A, B_u, Q, R) for eq. (17),
// Q = diag(20, 1), R = 100 (the paper prints [0.449 0.318]); L by Ackermann's
// formula on (A~', C~') with poles -400 x3 (numpy, the paper prints
// [1200, 480030, 6.4e7]).
constexpr double kK[2] = {0.4497205831577968, 0.318649279030586};
constexpr double kL[3] = {1200.025, 480030.025625, 64000000.0};

// d -> y of  x' = A x + B_u u + B_f d,  e' = A~ e + B~u u + L (C x - C~ e),
// u = -(K + Pi Gamma) e_{1..2} - Pi B_f e_3,  Pi = (B_u'B_u)^-1 B_u'.
std::complex<double> d_to_y(double g11, double g22, double w) {
  const design::PlantModel m = design::case_study_model();
  Eigen::Matrix<double, 3, 3> At = Eigen::Matrix<double, 3, 3>::Zero();
  At.topLeftCorner<2, 2>() = m.A;
  At.topRightCorner<2, 1>() = m.Bf;
  const Eigen::Vector3d Bt(m.Bu(0, 0), m.Bu(1, 0), 0.0), L(kL[0], kL[1], kL[2]);
  const Eigen::RowVector2d Pi = (m.Bu.transpose() * m.Bu).inverse() * m.Bu.transpose();
  const Eigen::Matrix2d Gamma = Eigen::Vector2d(g11, g22).asDiagonal();
  Eigen::RowVector3d F;
  F.head<2>() = Eigen::RowVector2d(kK[0], kK[1]) + Pi * Gamma;
  F(2) = (Pi * m.Bf)(0, 0);
  Eigen::Matrix<double, 5, 5> M = Eigen::Matrix<double, 5, 5>::Zero();
  M.topLeftCorner<2, 2>() = m.A;
  M.topRightCorner<2, 3>() = -m.Bu * F;
  M.bottomLeftCorner<3, 2>() = L * m.C;
  M.bottomRightCorner<3, 3>() = At - L * Eigen::RowVector3d(1, 0, 0) - Bt * F;
  Eigen::Matrix<std::complex<double>, 5, 1> N = Eigen::Matrix<std::complex<double>, 5, 1>::Zero();
  N(0) = m.Bf(0, 0);
  N(1) = m.Bf(1, 0);
  const Eigen::Matrix<std::complex<double>, 5, 5> S =
      std::complex<double>(0, w) * Eigen::Matrix<std::complex<double>, 5, 5>::Identity() -
      M.cast<std::complex<double>>();
  return S.partialPivLu().solve(N)(0);
}

// Least-squares fit y ~ alpha sin(w t) + beta cos(w t) over the trace rows
// with t >= t_from; returns sqrt(alpha^2 + beta^2).
double fitted_amplitude(const sim::Trace& tr, double w, double t_from) {
  double ss = 0, sc = 0, cc = 0, ys = 0, yc = 0;
  for (std::size_t k = 0; k < tr.size(); ++k) {
    if (tr.t[k] < t_from) continue;
    const double s = std::sin(w * tr.t[k]), c = std::cos(w * tr.t[k]), y = tr.y_at(k, 0);
    ss += s * s, sc += s * c, cc += c * c, ys += y * s, yc += y * c;
  }
  const double det = ss * cc - sc * sc;
  const double alpha = (ys * cc - yc * sc) / det, beta = (yc * ss - ys * sc) / det;
  return std::hypot(alpha, beta);
}

TEST(SimFrequency, GainsAreThePapersCaseStudy) {
  const design::Design d = sim_test::case_study_design(1, false, 0);
  // scipy against SLICOT: both backward stable on a well-conditioned CARE.
  EXPECT_NEAR(d.lq.K(0, 0), kK[0], 1e-10);
  EXPECT_NEAR(d.lq.K(0, 1), kK[1], 1e-10);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(d.L(i, 0), kL[i], 1e-9 * kL[i]);
}

TEST(SimFrequency, SineAmplitudeMatchesTheClosedLoopResponse) {
  // Slowest closed-loop pole -1.58 (Gamma = 0) and -2.08 (Gamma = diag(1, 1)):
  // by t = 18 the transient is below exp(-1.58 * 18) = 4e-13 of its start.
  // Gamma = diag(1, 10) would have a pole at -0.35 and need T ~ 100 s.
  const double w = 1.0, amp = 2.0, T = 24.0, t_from = 18.0;
  for (const double g : {0.0, 1.0}) {
    const design::Design d = sim_test::case_study_design(1, g == 0, 0);
    sim::SimOptions o;
    o.T = T;
    o.record_every = 10;  // every 1 ms: 6000 rows in the fit
    o.disturbance = {sim::Signal::sine(amp, w)};
    const sim::Result r = sim::simulate_lti(design::case_study_model(), d, o);
    const double expect = amp * std::abs(d_to_y(g, g, w));
    const double got = fitted_amplitude(r.trace, w, t_from);
    // RK4 at h |lambda| = 0.04 (the observer's -400): amplitude error
    // ~ (h lambda)^4 / 120 = 2e-8 relative; the leftover transient 4e-13.
    // 1e-6 relative leaves margin and is far below the Gamma effect (13 %).
    EXPECT_NEAR(got, expect, 1e-6 * expect) << "Gamma = diag(" << g << ", " << g << ")";
  }
  // The reference itself against numpy (np.linalg.solve of the same 5x5
  // system, K from scipy's CARE, L from Ackermann): 1e-12 absolute on ~1e-3.
  EXPECT_NEAR(std::abs(d_to_y(0, 0, 1)), 1.6098711662065445e-3, 1e-12);
  EXPECT_NEAR(std::abs(d_to_y(1, 1, 1)), 1.3982997288267895e-3, 1e-12);
}

}  // namespace
