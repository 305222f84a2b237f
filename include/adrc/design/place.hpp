// Pole placement, u = -K x with eig(A - B K) = poles (python-control names).
// place: MIMO, SLICOT SB01BD (Varga's Schur method); repeated poles allowed.
// acker: SISO, Ackermann's formula.
// Complex poles must come in conjugate pairs; the result is verified
// (eigenvalues of A - BK matched to the requested ones) and a mismatch throws.
#pragma once

#include "adrc/design/types.hpp"

namespace adrc::design {

// Verification tolerance: each requested pole p must be matched by an
// eigenvalue of A - BK within scale * kPlaceRtol^(1/k), where k is the number
// of requested poles within 1e-3 * scale of p (its multiplicity; a k-fold
// pole perturbed by e moves by ~ e^(1/k)) and scale = max(max |p|, ||A||_F).
inline constexpr double kPlaceRtol = 1e-8;

Matrix place(const Matrix& A, const Matrix& B, const ComplexVector& poles);
Matrix acker(const Matrix& A, const Matrix& B, const ComplexVector& poles);

}  // namespace adrc::design
