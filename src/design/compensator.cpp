#include "adrc/design/compensator.hpp"

#include <Eigen/Eigenvalues>

#include "check.hpp"

namespace adrc::design {

// Condition number above which B_u'B_u counts as singular (Assumption 2).
constexpr double kMaxCond = 1e12;

Matrix compensator_pi(const Matrix& Bu) {
  const Matrix BtB = Bu.transpose() * Bu;
  Eigen::JacobiSVD<Matrix> svd(BtB);
  const auto& s = svd.singularValues();
  const double smax = s.size() ? s(0) : 0.0, smin = s.size() ? s(s.size() - 1) : 0.0;
  if (!(smin > 0) || smax / smin > kMaxCond)
    detail::fail("compensator", "B_u'B_u must be invertible (Assumption 2), got singular values " +
                                    detail::format(Matrix(s)) + " for B_u = " + detail::format(Bu));
  return BtB.ldlt().solve(Bu.transpose());
}

void validate_gamma(const Matrix& Gamma, Eigen::Index n) {
  detail::require_shape("compensator", "Gamma", Gamma, n, n);
  detail::require_finite("compensator", "Gamma", Gamma);
  // Gamma need not be symmetric; x'Gamma x >= 0 is a property of its symmetric part.
  detail::require_psd("compensator", "Gamma (symmetric part)", 0.5 * (Gamma + Gamma.transpose()));
}

Matrix effective_gamma(const Matrix& Bu, const Matrix& Gamma) { return Bu * compensator_pi(Bu) * Gamma; }

// Eqs. (5)-(7): u = -K_LQ e + Pi(-Gamma e - B_f e_ext) = -[K_LQ + Pi Gamma, Pi B_f] e_hat.
Matrix total_feedback(const Matrix& K_lq, const Matrix& Pi, const Matrix& Gamma, const Matrix& Bf) {
  const auto m = K_lq.rows(), n = K_lq.cols(), q = Bf.cols();
  Matrix F(m, n + q);
  F.leftCols(n) = K_lq + Pi * Gamma;
  F.rightCols(q) = Pi * Bf;
  return F;
}

}  // namespace adrc::design
