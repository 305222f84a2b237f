// DARE by the structure-preserving doubling algorithm (E. K.-W. Chu, H.-Y.
// Fan & W.-W. Lin, "A structure-preserving doubling algorithm for
// continuous-time algebraic Riccati equations", Linear Algebra Appl. 396,
// 2005; the discrete SDA of its section 2, also W.-W. Lin & S.-F. Xu, SIAM
// J. Matrix Anal. Appl. 28, 2006). With G = B R^{-1} B' the DARE reads
// X = A'X(I + GX)^{-1}A + Q, and from A_0 = A, G_0 = G, H_0 = Q,
//   W_k = I + G_k H_k,
//   A_{k+1} = A_k W_k^{-1} A_k,
//   G_{k+1} = G_k + A_k W_k^{-1} G_k A_k',
//   H_{k+1} = H_k + A_k' H_k W_k^{-1} A_k,
// H_k converges quadratically to the stabilizing X when the symplectic
// pencil has no eigenvalue on the unit circle. A singular A is fine (no
// inverse of A or of the pencil). The Newton refinement of
// riccati_verify.cpp follows; a breakdown (W_k singular) or no convergence
// is refused, naming the pencil's eigenvalue closest to the unit circle.
#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <string>

#include "check.hpp"
#include "riccati_verify.hpp"

namespace adrc::design::detail {
namespace {

constexpr int kMaxIterations = 100;
constexpr double kConverged = 1e-15;  // relative change of H_k (a few ulps) at which it stops

}  // namespace

Matrix dare_sda(const RiccatiVerifier& v, const Matrix& A, const Matrix& G, const Matrix& Q, int& iterations) {
  const Eigen::Index n = A.rows();
  Matrix Ak = A, Gk = G, Hk = Q;
  const double eps = std::numeric_limits<double>::epsilon();
  double step = std::numeric_limits<double>::infinity(), previous = step;
  bool converged = false;
  for (iterations = 0; iterations < kMaxIterations && !converged; ++iterations) {
    Matrix W = Matrix::Identity(n, n);
    W.noalias() += Gk * Hk;
    const Eigen::PartialPivLU<Matrix> lu(W);
    if (!(lu.rcond() > eps))
      v.fail_solver("no stabilizing solution found: the doubling iteration broke down, I + G_k H_k is singular "
                    "(reciprocal condition " + format_number(lu.rcond()) + " at iteration " +
                        std::to_string(iterations) + ")",
                    true);
    const Matrix WA = lu.solve(Ak), WG = lu.solve(Gk);
    Matrix H1 = Hk;
    H1.noalias() += Ak.transpose() * Hk * WA;
    Matrix G1 = Gk;
    G1.noalias() += Ak * WG * Ak.transpose();
    Ak = Ak * WA;
    previous = step;
    const double hn = H1.norm();
    step = hn > 0 ? (H1 - Hk).norm() / hn : 0;
    Hk = 0.5 * (H1 + H1.transpose());
    Gk = 0.5 * (G1 + G1.transpose());
    converged = step <= kConverged || (step < 1e-8 && step >= previous) || !Ak.allFinite();
  }
  if (!converged || !Hk.allFinite())
    v.fail_solver("no stabilizing solution found: the doubling iteration did not converge in " +
                      std::to_string(iterations) + " iterations (last relative step " + format_number(step) +
                      "), so the symplectic pencil has eigenvalues on or near the unit circle",
                  true);
  return Hk;
}

}  // namespace adrc::design::detail
