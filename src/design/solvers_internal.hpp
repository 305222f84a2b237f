// Internal: pieces the solver files (care, lqr, place, ctrb) share. Messages
// go through check.hpp's helpers; this header only adds solver entry points
// that take the caller's name, so that an error from lqr says "lqr: ...".
#pragma once

#include <complex>
#include <optional>

#include "adrc/design/care.hpp"
#include "adrc/design/types.hpp"

namespace adrc::design::detail {

// CARE (discrete = false) or DARE (discrete = true) via SB02OD, validated and
// verified as care.hpp describes; `who` prefixes every error message.
RiccatiSolution solve_riccati(const char* who, bool discrete, const Matrix& A, const Matrix& B,
                              const Matrix& Q, const Matrix& R);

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

// One number as check.hpp's format() writes matrix / vector entries.
std::string format_number(double v);
std::string format_complex(std::complex<double> z);

}  // namespace adrc::design::detail
