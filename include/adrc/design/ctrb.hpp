// Controllability and observability: ctrb, obsv, numerical rank, and the
// PBH tests (rank [A - lambda I, B] = n at the eigenvalues of A, and at the
// mean of each cluster of nearly equal ones) behind is_controllable,
// is_observable, is_stabilizable and is_detectable. Ranks use a relative
// tolerance: singular values <= rtol * sigma_max count as zero, so scaling a
// matrix as a whole does not change its rank.
#pragma once

#include "adrc/design/types.hpp"

namespace adrc::design {

inline constexpr double kRankRtol = 1e-10;

Matrix ctrb(const Matrix& A, const Matrix& B);
Matrix obsv(const Matrix& A, const Matrix& C);
Eigen::Index rank(const Matrix& M, double rtol = kRankRtol);

bool is_controllable(const Matrix& A, const Matrix& B, double rtol = kRankRtol);
bool is_observable(const Matrix& A, const Matrix& C, double rtol = kRankRtol);
// PBH: rank [A - lambda I, B] = n for every eigenvalue with Re(lambda) >= 0
// (continuous) or |lambda| >= 1 (discrete = true).
bool is_stabilizable(const Matrix& A, const Matrix& B, bool discrete = false,
                     double rtol = kRankRtol);
bool is_detectable(const Matrix& A, const Matrix& C, bool discrete = false,
                   double rtol = kRankRtol);

}  // namespace adrc::design
