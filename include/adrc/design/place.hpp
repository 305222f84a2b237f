// Pole placement, u = -K x with eig(A - B K) = poles (python-control names).
// place: MIMO. Two methods, each verified, the more accurate one returned:
//   - "knv0": Kautsky, Nichols & Van Dooren (1985), "Robust pole assignment
//     in linear state feedback", Int. J. Control 41(5), method 0: the
//     closed-loop eigenvectors X are chosen in their allowed subspaces to
//     maximize |det X| (well-conditioned X, so accurate and robust poles).
//     Tried when B has more than one column; each pole's multiplicity must
//     not exceed rank(B) (a repeated pole gets independent eigenvectors).
//   - "sb01bd": SLICOT SB01BD (Varga's Schur method); any multiplicity.
//     The only method for a single input, where the gain is unique.
// acker: SISO, Ackermann's formula.
// Complex poles must come in conjugate pairs; the result is verified
// (eigenvalues of A - BK matched to the requested ones) and, when no method
// verifies, a DesignError names what each one did.
#pragma once

#include <string>

#include "adrc/design/types.hpp"

namespace adrc::design {

// Verification tolerance: each requested pole p must be matched by an
// eigenvalue of A - BK within scale * kPlaceRtol^(1/k), where k is the number
// of requested poles within 1e-3 * scale of p (its multiplicity; a k-fold
// defective pole perturbed by e moves by ~ e^(1/k)) and
// scale = max(max |p|, ||A||_F).
inline constexpr double kPlaceRtol = 1e-8;

struct PlaceResult {
  Matrix K;                 // m x n, eig(A - B K) = poles
  ComplexVector poles;      // the achieved eig(A - B K), poles(i) paired with the requested pole i
  double pole_error = 0;    // max_i |poles(i) - requested(i)| / max_i |requested(i)| (||A||_F if all are 0)
  double cond = 0;          // 2-norm condition number of the unit-column eigenvector matrix of A - B K
  std::string method;       // "knv0" or "sb01bd"; without SLICOT (portable.hpp) "hessenberg" or "hessenberg_bv"
  int iterations = 0;       // KNV sweeps until |det X| settled (0 for sb01bd)
};

// The verified placement with its diagnostics; place() returns its K.
PlaceResult place_result(const Matrix& A, const Matrix& B, const ComplexVector& poles);
Matrix place(const Matrix& A, const Matrix& B, const ComplexVector& poles);
Matrix acker(const Matrix& A, const Matrix& B, const ComplexVector& poles);

}  // namespace adrc::design
