// Internal: pieces the solver files (care, lqr, place, ctrb, norms) share.
// Messages go through check.hpp's helpers; this header only adds solver entry
// points that take the caller's name, so that an error from lqr says "lqr: ...".
// Each numerical kernel has an Eigen-only version (portable.hpp), and with
// ADRC_WITH_SLICOT a SLICOT one, which the public functions then use.
#pragma once

#include <complex>
#include <optional>
#include <string>

#include "adrc/design/care.hpp"
#include "adrc/design/norms.hpp"
#include "adrc/design/state_space.hpp"
#include "adrc/design/types.hpp"

namespace adrc::design::detail {

// CARE (discrete = false) or DARE (discrete = true), validated and verified
// as care.hpp describes; `who` prefixes every error message. solve_riccati
// is the public functions' solver: SB02OD with SLICOT, else the portable one.
RiccatiSolution solve_riccati(const char* who, bool discrete, const Matrix& A, const Matrix& B,
                              const Matrix& Q, const Matrix& R);
// Eigen only: the Hamiltonian's sign function (care_sign.cpp) or the
// structure-preserving doubling algorithm (dare_sda.cpp), then the checks and
// the Newton refinement of riccati_verify.hpp.
RiccatiSolution solve_riccati_portable(const char* who, bool discrete, const Matrix& A, const Matrix& B,
                                       const Matrix& Q, const Matrix& R);

// Lyapunov A'X + XA = C (continuous) or Stein A'XA - X = C (discrete) with a
// symmetric C: X overwrites C, A may be overwritten. solve returns 0 on
// success, else a code for the message (SB03MD's INFO; -1: scale 0 or a
// singular equation, i.e. eigenvalues l_i + l_j = 0, or l_i l_j = 1).
struct LyapunovKernel {
  const char* name;  // "SB03MD", "Bartels-Stewart (Eigen)"
  int (*solve)(bool discrete, Matrix& A, Matrix& C);
};
extern const LyapunovKernel kLyapunovEigen;   // lyapunov.cpp
#if ADRC_WITH_SLICOT
extern const LyapunovKernel kLyapunovSlicot;  // care.cpp
#endif

// Single-input pole placement on the controller-Hessenberg form
// (place_siso.cpp): K (1 x n) with eig(A - bK) = poles, unverified. `poles`
// conjugate-closed, pairs consecutive; (A, b) controllable.
Matrix place_siso(const char* who, const Matrix& A, const Matrix& b, const ComplexVector& poles);

// Which eigenvalues of A the PBH test looks at.
enum class PbhRegion {
  all,                  // controllability
  closed_right_half,    // stabilizability, continuous time: Re(lambda) >= 0
  outside_open_disk,    // stabilizability, discrete time: |lambda| >= 1
};

// PBH test: an eigenvalue lambda of A in `region` with
// rank [A - lambda I, B] < n (singular values below rtol * sigma_max count as
// zero), or nullopt if there is none. Inputs must be validated already.
std::optional<std::complex<double>> uncontrollable_mode(const Matrix& A, const Matrix& B, PbhRegion region,
                                                        double rtol);

// The largest singular value of sys's response at w [rad/s] (the D term at
// w = infinity), from fr = FrequencyResponse(sys) (norms.cpp).
double gain_at(const FrequencyResponse& fr, double w);

// The H-infinity norm of a validated, stable sys with n, m, p > 0 by the
// Bruinsma-Steinbuch level-set iteration (hinf_norm.cpp), started from and
// bounded below by `seed`, a known point of the response.
PeakGain hinf_levelset(const StateSpace& sys, const PeakGain& seed);

// One number as check.hpp's format() writes matrix / vector entries.
std::string format_number(double v);
std::string format_complex(std::complex<double> z);

}  // namespace adrc::design::detail
