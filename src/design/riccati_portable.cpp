// The Eigen-only Riccati solvers (portable.hpp): the sign function (CARE,
// care_sign.cpp; Laub's Schur method, care_schur.cpp, if the sign function's
// X is not symmetric) or doubling (DARE, dare_sda.cpp), then riccati_verify.cpp's
// checks with Newton refinement, Lyapunov equations by Bartels-Stewart.
#include <Eigen/Cholesky>
#include <cmath>

#include "riccati_verify.hpp"
#include "solvers_internal.hpp"

namespace adrc::design::detail {
namespace {

// Newton steps are tried until one no longer lowers the residual (at most
// four): the sign function's and SDA's X lose accuracy with the conditioning
// of the 2n problem, which the refinement recovers.
constexpr double kRefineAbove = 0;
constexpr int kKleinmanSteps = 30;  // Kleinman's iteration as the last resort (below)

}  // namespace

RiccatiSolution solve_riccati_portable(const char* who, bool discrete, const Matrix& A, const Matrix& B,
                                       const Matrix& Q, const Matrix& R) {
  RiccatiVerifier v(who, discrete, A, B, Q, R);
  const Eigen::LLT<Matrix> llt(R);  // R passed require_pd
  const Matrix W = llt.matrixL().solve(B.transpose());  // G = W'W = B R^{-1} B', symmetric by construction
  const Matrix G = W.transpose() * W;
  v.set_g_norm(G.norm());
  int iterations = 0;
  Matrix X = discrete ? dare_sda(v, A, G, Q, iterations) : care_sign(v, A, G, Q, iterations);
  SolverTag tag{discrete ? "doubling iterations" : "sign-function iterations", double(iterations)};
  if (!discrete && X.allFinite() && (X - X.transpose()).norm() > kRiccatiResidualTol * X.norm()) {
    X = care_schur(v, A, G, Q);  // accept() checks its symmetry as computed
    tag = {"Schur method after sign-function iterations", double(iterations)};
    if (X.allFinite() && (X - X.transpose()).norm() > kRiccatiResidualTol * X.norm()) {
      // Neither X is symmetric (eigenvalue pairs ~1e-12 apart, CAREX 2.8 at
      // eps = 1e-6): the symmetric part only starts Kleinman's iteration,
      // whose iterates are symmetric by construction; what it ends with
      // passes accept()'s checks or is refused (a non-stabilizing start ends
      // in the stability check).
      X = (0.5 * (X + X.transpose())).eval();
      const double residual = v.evaluate(X);
      if (std::isfinite(residual)) v.newton(X, residual, kLyapunovEigen, 0, kKleinmanSteps);
    }
  }
  return v.accept(std::move(X), tag, kLyapunovEigen, kRefineAbove);
}

}  // namespace adrc::design::detail
