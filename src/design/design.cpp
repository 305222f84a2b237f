#include "adrc/design/design.hpp"

#include <cmath>
#include <sstream>

#include "adrc/design/compensator.hpp"
#include "adrc/design/ctrb.hpp"
#include "adrc/design/observer.hpp"
#include "check.hpp"

namespace adrc::design {
namespace {

std::string sci(double v) {
  std::ostringstream s;
  s.precision(3);
  s << std::scientific << v;
  return s.str();
}

std::string fixed(double v, int digits = 6) {
  std::ostringstream s;
  s.precision(digits);
  s << v;
  return s.str();
}

void validate_limits(const Vector& lo, const Vector& hi, Eigen::Index m) {
  if (lo.size() == 0 && hi.size() == 0) return;
  if (lo.size() != m || hi.size() != m)
    detail::fail("limits", "u_min and u_max must have m = " + std::to_string(m) + " entries each, got " +
                               std::to_string(lo.size()) + " and " + std::to_string(hi.size()));
  for (Eigen::Index i = 0; i < m; ++i)
    if (std::isnan(lo(i)) || std::isnan(hi(i)) || !(lo(i) < hi(i)))
      detail::fail("limits", "u_min(" + std::to_string(i) + ") < u_max(" + std::to_string(i) +
                                 ") is required, got " + fixed(lo(i)) + " and " + fixed(hi(i)));
}

Matrix observer_gain_from(const ObserverSpec& o, const AugmentedModel& aug) {
  const int given = int(o.poles.has_value()) + int(o.bandwidth.has_value()) + int(o.gain.has_value());
  if (given != 1)
    detail::fail("observer", "exactly one of poles, bandwidth or L must be given, got " + std::to_string(given));
  if (o.gain) {
    detail::require_shape("observer", "L", *o.gain, aug.A.rows(), aug.C.rows());
    detail::require_finite("observer", "L", *o.gain);
    return *o.gain;
  }
  const ComplexVector poles = o.poles ? *o.poles : bandwidth_poles(*o.bandwidth, aug.A.rows());
  return observer_gain(aug, poles);
}

}  // namespace

Design design(const DesignSpec& s) {
  Design d;
  const PlantModel& p = s.plant;
  d.aug = augment(p);  // validates the plant
  const auto n = p.A.rows(), m = p.Bu.cols();

  // Assumption 1 (first half) and Assumption 2.
  if (!is_controllable(p.A, p.Bu))
    detail::fail("plant", "(A, B_u) must be controllable (Assumption 1), got rank(ctrb) = " +
                              std::to_string(rank(ctrb(p.A, p.Bu))) + " < n = " + std::to_string(n) +
                              " with A = " + detail::format(p.A) + ", B_u = " + detail::format(p.Bu));
  d.checks.push_back("(A, B_u) controllable");
  if (!is_observable(d.aug.A, d.aug.C))
    detail::fail("plant", "(A~, C~) must be observable (Assumption 1), got rank(obsv) = " +
                              std::to_string(rank(obsv(d.aug.A, d.aug.C))) + " < n + q = " +
                              std::to_string(d.aug.A.rows()) + " with A~ = " + detail::format(d.aug.A) +
                              ", C~ = " + detail::format(d.aug.C));
  d.checks.push_back("(A~, C~) observable");
  d.Pi = compensator_pi(p.Bu);
  d.checks.push_back("B_u'B_u invertible");

  // LQ feedback (eq. 8); lqr validates Q >= 0, R > 0 and checks the solution.
  d.lq = lqr(p.A, p.Bu, s.Q, s.R);
  d.checks.push_back("CARE solved: relative residual " + sci(d.lq.residual) + ", A - B_u K_LQ Hurwitz");

  // GESO (eq. 4).
  d.L = observer_gain_from(s.observer, d.aug);
  d.observer_poles = observer_poles(d.aug, d.L);
  const double obs_rate = d.observer_poles.real().maxCoeff();
  if (!(obs_rate < 0))
    detail::fail("observer", "A~ - L C~ must be Hurwitz, got eigenvalues " + detail::format(d.observer_poles) +
                                 " for L = " + detail::format(d.L));
  d.checks.push_back("A~ - L C~ Hurwitz (slowest " + fixed(obs_rate) + ")");

  // Compensator (eq. 7) and total feedback.
  d.Gamma = s.Gamma.size() ? s.Gamma : Matrix::Zero(n, n);
  validate_gamma(d.Gamma, n);
  d.checks.push_back("Gamma >= 0");
  d.Gamma_effective = p.Bu * d.Pi * d.Gamma;
  if (s.gamma_acts_on == ActsOn::measured) {
    d.F = total_feedback(d.lq.K, d.Pi, Matrix::Zero(n, n), p.Bf);
    d.G = d.Pi * d.Gamma;
  } else {
    d.F = total_feedback(d.lq.K, d.Pi, d.Gamma, p.Bf);
  }
  validate_limits(s.u_min, s.u_max, m);
  d.u_min = s.u_min;
  d.u_max = s.u_max;

  d.continuous = closed_loop_poles(p, d.aug, d.L, d.F, d.G);
  if (d.continuous.slowest_rate < 0)
    d.checks.push_back("continuous closed loop Hurwitz (slowest " + fixed(d.continuous.slowest_rate) + ")");
  else
    d.warnings.push_back("the continuous linearized closed loop is not stable: max Re = " +
                         fixed(d.continuous.slowest_rate));

  if (s.Ts) {
    d.eso = discretize_eso(d.aug, d.L, *s.Ts, s.discretization, s.form);
    d.sampled = sampled_closed_loop_poles(p, *d.eso, d.F, d.G);
    if (d.sampled->spectral_radius < 1)
      d.checks.push_back("sampled closed loop stable (spectral radius " + fixed(d.sampled->spectral_radius, 7) + ")");
    else
      d.warnings.push_back("the sampled closed loop is not stable: spectral radius " +
                           fixed(d.sampled->spectral_radius, 7) + " >= 1 at Ts = " + fixed(*s.Ts) +
                           "; try another ESO discretization or a shorter Ts");
  }
  return d;
}

}  // namespace adrc::design
