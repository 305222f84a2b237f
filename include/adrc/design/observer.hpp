// Observer gain of the GESO (eq. 4): L with eig(A~ - L C~) at the requested
// poles, by pole placement on the dual pair (A~', C~'); or by bandwidth
// (Gao 2003): all poles at -omega_o. Placement uses the full A~, so the gain is
// exact when A has non-integrator terms: the case study's 1/40 terms give
// L = [1200.025, 480030, 6.4e7] rather than the integrator-chain
// [3w, 3w^2, w^3] = [1200, 480000, 6.4e7].
#pragma once

#include "adrc/design/augment.hpp"
#include "adrc/design/types.hpp"

namespace adrc::design {

// Poles all at -omega_o; throws unless omega_o is finite and > 0.
ComplexVector bandwidth_poles(double omega_o, Eigen::Index count);

// L (n+q) x r. Throws if (A~, C~) is unobservable, or a pole is not stable
// (Re >= 0) or not closed under conjugation.
Matrix observer_gain(const AugmentedModel& aug, const ComplexVector& poles);

// eig(A~ - L C~); throws on wrong dimensions of L.
ComplexVector observer_poles(const AugmentedModel& aug, const Matrix& L);

}  // namespace adrc::design
