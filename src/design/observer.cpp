#include "adrc/design/observer.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "adrc/design/ctrb.hpp"
#include "adrc/design/place.hpp"
#include "check.hpp"

namespace adrc::design {

ComplexVector bandwidth_poles(double omega_o, Eigen::Index count) {
  if (!std::isfinite(omega_o) || !(omega_o > 0))
    detail::fail("observer", "bandwidth omega_o must be finite and > 0, got " + std::to_string(omega_o));
  return ComplexVector::Constant(count, std::complex<double>(-omega_o, 0.0));
}

Matrix observer_gain(const AugmentedModel& aug, const ComplexVector& poles) {
  const auto ne = aug.A.rows();
  if (poles.size() != ne)
    detail::fail("observer", "poles must number n + q = " + std::to_string(ne) + ", got " +
                                 std::to_string(poles.size()) + " (" + detail::format(poles) + ")");
  for (Eigen::Index i = 0; i < poles.size(); ++i)
    if (!std::isfinite(poles(i).real()) || !std::isfinite(poles(i).imag()) || !(poles(i).real() < 0))
      detail::fail("observer", "poles must be stable (finite, Re < 0), got " + detail::format(poles));
  if (!is_observable(aug.A, aug.C))
    detail::fail("observer", "(A~, C~) must be observable (Assumption 1), got rank " +
                                 std::to_string(rank(obsv(aug.A, aug.C))) + " < " + std::to_string(ne) +
                                 " with A~ = " + detail::format(aug.A) + ", C~ = " + detail::format(aug.C));
  // Duality: eig(A~ - L C~) = eig(A~' - C~' L').
  const Matrix At = aug.A.transpose(), Ct = aug.C.transpose();
  const Matrix K = aug.C.rows() == 1 ? acker(At, Ct, poles) : place(At, Ct, poles);
  return K.transpose();
}

ComplexVector observer_poles(const AugmentedModel& aug, const Matrix& L) {
  detail::require_shape("observer", "L", L, aug.A.rows(), aug.C.rows());
  detail::require_finite("observer", "L", L);
  return Eigen::EigenSolver<Matrix>(aug.A - L * aug.C, false).eigenvalues();
}

}  // namespace adrc::design
