// CARE by the matrix sign function of the Hamiltonian H = [A, -G; -Q, -A'],
// G = B R^{-1} B': Newton's iteration Z <- (Z/c + c Z^{-1})/2 with Byers'
// determinant scaling c = |det Z|^{1/2n} (R. Byers, "Solving the algebraic
// Riccati equation with the matrix sign function", Linear Algebra Appl. 85,
// 1987), then X from the stable invariant subspace ker(sign(H) + I) by
// Roberts' formula [S12; S22 + I] X = -[S11 + I; S21], solved in the least
// squares sense (J. D. Roberts, Int. J. Control 32, 1980). The Newton
// refinement of riccati_verify.cpp then brings X to the residual SLICOT's
// reaches. An eigenvalue of H on the imaginary axis (no stabilizing solution)
// makes the iteration singular or stall: refused, naming the eigenvalue.
#include <Eigen/LU>
#include <Eigen/QR>
#include <cmath>
#include <limits>
#include <string>

#include "check.hpp"
#include "riccati_verify.hpp"

namespace adrc::design::detail {
namespace {

constexpr int kMaxIterations = 100;
constexpr double kStopScaling = 1e-2;  // relative step below which c = 1 (scaling would only perturb)
constexpr double kConverged = 1e-13;   // relative step at which the iteration stops
constexpr double kStagnation = 1e-5;   // below this, a step that does not shrink is rounding

double norm1(const Matrix& M) { return M.cwiseAbs().colwise().sum().maxCoeff(); }

}  // namespace

Matrix scaled_hamiltonian(const Matrix& A, const Matrix& G, const Matrix& Q, double& s) {
  // Scaling after SLICOT SB02MD's (SCAL = 'G', which applies it only for
  // ||Q|| > ||G||): G s and Q / s with s = sqrt(||Q||_1 / ||G||_1) balance
  // the off-diagonal blocks; the scaled equation's X times s solves the
  // original one.
  const double gn = norm1(G), qn = norm1(Q);
  s = gn > 0 && qn > 0 ? std::sqrt(qn / gn) : 1.0;
  Matrix H(2 * A.rows(), 2 * A.rows());
  H << A, -s * G, -Q / s, -A.transpose();
  return H;
}

Matrix care_sign(const RiccatiVerifier& v, const Matrix& A, const Matrix& G, const Matrix& Q, int& iterations) {
  const Eigen::Index n = A.rows(), n2 = 2 * n;
  double s = 1;
  Matrix Z = scaled_hamiltonian(A, G, Q, s);
  const double eps = std::numeric_limits<double>::epsilon();
  double step = std::numeric_limits<double>::infinity(), previous = step;
  bool converged = false;
  for (iterations = 0; iterations < kMaxIterations && !converged; ++iterations) {
    const Eigen::PartialPivLU<Matrix> lu(Z);
    if (!(lu.rcond() > eps))
      v.fail_solver("no stabilizing solution exists: the sign iteration of the Hamiltonian met a singular matrix "
                    "(reciprocal condition " + format_number(lu.rcond()) + " at iteration " +
                        std::to_string(iterations) + "), so H has an eigenvalue on or within rounding of the "
                        "imaginary axis",
                    true);
    double c = 1;
    if (step > kStopScaling) {
      double logdet = 0;
      for (Eigen::Index i = 0; i < n2; ++i) logdet += std::log(std::abs(lu.matrixLU()(i, i)));
      c = std::exp(logdet / static_cast<double>(n2));
    }
    Matrix next = (0.5 / c) * Z + (0.5 * c) * lu.inverse();
    if (!next.allFinite() || !(norm1(next) > 0))  // e.g. H^2 = -w^2 I: the first step gives 0
      v.fail_solver("no stabilizing solution exists: the sign iteration of the Hamiltonian broke down at "
                    "iteration " + std::to_string(iterations) + " (a zero or non-finite iterate), so H has "
                    "eigenvalues on the imaginary axis",
                    true);
    previous = step;
    step = norm1(next - Z) / norm1(next);
    Z.swap(next);
    // Quadratic convergence: done at kConverged, or when rounding stops the
    // steps from shrinking once they are small (eigenvalues near the axis
    // raise that floor: ~1e-7 for CAREX 2.5 at eps = 1e-4).
    converged = step <= kConverged || (step < kStagnation && step >= previous);
  }
  if (!converged)
    v.fail_solver("no stabilizing solution exists: the sign iteration of the Hamiltonian did not converge in " +
                      std::to_string(kMaxIterations) + " iterations (last relative step " + format_number(step) +
                      "), so H has eigenvalues on or near the imaginary axis",
                  true);
  Matrix M(n2, n), rhs(n2, n);
  M << Z.topRightCorner(n, n), Z.bottomRightCorner(n, n) + Matrix::Identity(n, n);
  rhs << Z.topLeftCorner(n, n) + Matrix::Identity(n, n), Z.bottomLeftCorner(n, n);
  const Eigen::ColPivHouseholderQR<Matrix> qr(M);
  if (qr.rank() < n)
    v.fail_solver("no stabilizing solution exists: the stable invariant subspace of the Hamiltonian is not the "
                  "graph of a matrix X (rank " + std::to_string(qr.rank()) + " < n = " + std::to_string(n) + ")",
                  true);
  return -s * qr.solve(rhs);
}

}  // namespace adrc::design::detail
