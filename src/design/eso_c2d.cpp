#include "adrc/design/eso_c2d.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "adrc/design/c2d.hpp"
#include "adrc/design/observer.hpp"
#include "adrc/design/place.hpp"
#include "check.hpp"

namespace adrc::design {

DiscreteEso discretize_eso(const AugmentedModel& aug, const Matrix& L, double Ts,
                           EsoDiscretization method, core::EsoForm form) {
  if (!std::isfinite(Ts) || !(Ts > 0))
    detail::fail("sampling", "Ts must be finite and > 0, got " + std::to_string(Ts));
  detail::require_shape("observer", "L", L, aug.A.rows(), aug.C.rows());
  const auto ne = aug.A.rows(), m = aug.Bu.cols(), r = aug.C.rows();
  DiscreteEso e;
  e.method = method;
  e.form = form;
  e.Ts = Ts;
  e.Ct = aug.C;
  Matrix Ld;
  switch (method) {
    case EsoDiscretization::euler: {
      const Discretized d = c2d(aug.A, aug.Bu, Ts, C2dMethod::euler);
      e.Phi = d.Ad;
      e.Gam = d.Bd;
      Ld = L * Ts;
      break;
    }
    case EsoDiscretization::zoh: {
      // The continuous observer with inputs [u, y] held over the sample.
      Matrix B(ne, m + r);
      B << aug.Bu, L;
      const Discretized d = c2d(aug.A - L * aug.C, B, Ts, C2dMethod::zoh);
      e.Gam = d.Bd.leftCols(m);
      Ld = d.Bd.rightCols(r);
      e.Phi = d.Ad + Ld * aug.C;
      break;
    }
    case EsoDiscretization::matched: {
      const Discretized d = c2d(aug.A, aug.Bu, Ts, C2dMethod::zoh);
      e.Phi = d.Ad;
      e.Gam = d.Bd;
      const ComplexVector z = (observer_poles(aug, L) * Ts).array().exp().matrix();
      const Matrix Pt = e.Phi.transpose(), Ctt = aug.C.transpose();
      Ld = (r == 1 ? acker(Pt, Ctt, z) : place(Pt, Ctt, z)).transpose();
      break;
    }
  }
  if (form == core::EsoForm::predictor) {
    e.Lp = Ld;
    e.M = Matrix::Zero(ne, r);
  } else {
    Eigen::FullPivLU<Matrix> lu(e.Phi);
    if (!lu.isInvertible())
      detail::fail("sampling", "the current-form ESO needs an invertible Phi, got Phi = " + detail::format(e.Phi));
    e.M = lu.solve(Ld);
    e.Lp = Matrix::Zero(ne, r);
  }
  return e;
}

ComplexVector discrete_observer_poles(const DiscreteEso& e) {
  return Eigen::EigenSolver<Matrix>(e.Phi - e.Phi * e.M * e.Ct - e.Lp * e.Ct, false).eigenvalues();
}

}  // namespace adrc::design
