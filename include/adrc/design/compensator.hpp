// The Lyapunov-based disturbance compensator of eq. (7),
//   u_D = Pi (-Gamma e - B_f e_ext),  Pi = (B_u'B_u)^{-1} B_u',
// and the total feedback of eqs. (5)-(7) as one linear map u = -F e_hat:
//   F = [K_LQ + Pi Gamma, Pi B_f].
//
// Only the part of Gamma in the range of B_u acts: B_u Pi is the orthogonal
// projector onto range(B_u), so Gamma and Gamma + N with B_u'N = 0 give the
// same u. Eq. (13), B_u u_D + e_ext = -Gamma e, and so eq. (14), hold exactly
// only when B_u is square (invertible); otherwise the code applies the
// projection B_u Pi (-Gamma e - e_ext). For the case study B_u = [0; 10]:
// only Gamma's second row matters. See docs/compensator.md.
#pragma once

#include "adrc/design/types.hpp"

namespace adrc::design {

// Pi = (B_u'B_u)^{-1}B_u'; throws if B_u'B_u is singular (Assumption 2).
Matrix compensator_pi(const Matrix& Bu);

// Throws unless Gamma is n x n, finite, and Gamma >= 0 (x'Gamma x >= 0 for
// all x: the symmetric part is positive semidefinite).
void validate_gamma(const Matrix& Gamma, Eigen::Index n);

// The part of Gamma that acts: B_u Pi Gamma.
Matrix effective_gamma(const Matrix& Bu, const Matrix& Gamma);

// F = [K_LQ + Pi Gamma, Pi B_f], m x (n+q).
Matrix total_feedback(const Matrix& K_lq, const Matrix& Pi, const Matrix& Gamma, const Matrix& Bf);

}  // namespace adrc::design
