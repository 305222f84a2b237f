// Eigen-only versions of the design layer's numerical kernels (a
// WebAssembly build has no Fortran, so no SLICOT or LAPACK). With
// ADRC_WITH_SLICOT=OFF the public care, dare, place, hinfnorm and h2norm are
// these; with it ON (native) the public ones use SLICOT and these stay
// reachable here, so that the tests can compare the two. Same names,
// conventions, verification and DesignError messages' function names as the
// public ones (care.hpp, place.hpp, norms.hpp). Methods and measured accuracy:
// docs/portable_numerics.md.
//   care:  matrix sign function of the Hamiltonian with determinant scaling
//          (Byers 1987), X from Roberts' formula, Newton-Kleinman refinement.
//   dare:  structure-preserving doubling algorithm (Chu, Fan & Lin 2005),
//          Newton-Hewer refinement.
//   lyap, dlyap: Bartels-Stewart on Eigen's complex Schur form.
//   place: single input, Ackermann's formula on the controller-Hessenberg
//          form; several inputs, KNV method 0 (place_knv.cpp), falling back
//          to the single-input method on B v.
//   hinfnorm: Bruinsma-Steinbuch level-set iteration on the Hamiltonian's
//          imaginary eigenvalues (discrete: on the bilinear transform).
//   h2norm: the observability gramian by dlyap / lyap.
#pragma once

#include "adrc/design/care.hpp"
#include "adrc/design/norms.hpp"
#include "adrc/design/place.hpp"
#include "adrc/design/state_space.hpp"
#include "adrc/design/types.hpp"

namespace adrc::design {

// Whether the public functions use SLICOT (the CMake option ADRC_WITH_SLICOT).
#if defined(ADRC_WITH_SLICOT) && ADRC_WITH_SLICOT
inline constexpr bool kWithSlicot = true;
#else
inline constexpr bool kWithSlicot = false;
#endif

namespace portable {

RiccatiSolution care(const Matrix& A, const Matrix& B, const Matrix& Q, const Matrix& R);
RiccatiSolution dare(const Matrix& A, const Matrix& B, const Matrix& Q, const Matrix& R);

// MATLAB's lyap(A, Q): A X + X A' + Q = 0, and dlyap(A, Q): A X A' - X + Q = 0,
// for a square A and a symmetric Q. Throws DesignError if the equation is
// singular (eigenvalues with l_i + l_j = 0, or l_i l_j = 1) or the result
// is not finite.
Matrix lyap(const Matrix& A, const Matrix& Q);
Matrix dlyap(const Matrix& A, const Matrix& Q);

PlaceResult place_result(const Matrix& A, const Matrix& B, const ComplexVector& poles);
Matrix place(const Matrix& A, const Matrix& B, const ComplexVector& poles);

PeakGain hinfnorm(const StateSpace& sys);
PeakGain hinfnorm(const StateSpace& sys, const PeakGain& lower_bound);
double h2norm(const StateSpace& sys);

}  // namespace portable
}  // namespace adrc::design
