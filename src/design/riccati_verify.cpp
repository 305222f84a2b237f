// The verification of a Riccati solution (riccati_verify.hpp), one copy for
// both backends.
#include "riccati_verify.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <string>

#include "adrc/design/ctrb.hpp"
#include "check.hpp"

namespace adrc::design::detail {
namespace {

constexpr int kNewtonSteps = 4;
constexpr double kInf = std::numeric_limits<double>::infinity();

// The verification's temporaries, one set per thread: after the first call
// of a given size, evaluate() allocates nothing.
struct Scratch {
  Matrix btx, g, t1, t2, t3, res, acl, rr, xb, xt, c;
};
Scratch& scratch() {
  thread_local Scratch s;
  return s;
}

// Eigenvalues of a 1x1 or 2x2 real matrix in closed form; false (nothing
// written) for n > 2 or if an intermediate overflows. For [[p, q], [r, s]]:
// lambda = h +- sqrt(d^2 + qr), h = (p + s)/2, d = (p - s)/2; the real pair
// as l1 = h + sign(h) sqrt(.) and l2 = det / l1 (no cancellation). Accurate
// to ~eps * ||M||, as a backward-stable solver.
bool eigenvalues_small(const Matrix& M, ComplexVector& out) {
  if (M.rows() == 1) {
    out.resize(1);
    out(0) = M(0, 0);
    return true;
  }
  if (M.rows() != 2) return false;
  const double p = M(0, 0), q = M(0, 1), r = M(1, 0), s = M(1, 1);
  const double h = 0.5 * (p + s), d = 0.5 * (p - s), disc = d * d + q * r, det = p * s - q * r;
  if (!std::isfinite(disc) || !std::isfinite(det) || !std::isfinite(h)) return false;
  out.resize(2);
  if (disc >= 0) {
    const double l1 = h + std::copysign(std::sqrt(disc), h);
    out(0) = l1;
    out(1) = l1 != 0 ? det / l1 : 0.0;  // l1 = 0 only if h = 0 and disc = 0: a double zero
  } else {
    const double w = std::sqrt(-disc);
    out(0) = std::complex<double>(h, w);
    out(1) = std::complex<double>(h, -w);
  }
  return true;
}

// X <- (X + X')/2 in place. (X = 0.5 * (X + X.transpose()) aliases: Eigen
// overwrites X(i, j) before it reads it back as X'(j, i).)
void symmetrize(Matrix& X) {
  for (Eigen::Index j = 0; j < X.cols(); ++j)
    for (Eigen::Index i = 0; i < j; ++i) X(i, j) = X(j, i) = 0.5 * (X(i, j) + X(j, i));
}

}  // namespace

std::string SolverTag::str() const { return std::string(" (") + text + " " + format_number(value) + ")"; }

RiccatiVerifier::RiccatiVerifier(const char* who, bool discrete, const Matrix& A, const Matrix& B, const Matrix& Q,
                                 const Matrix& R)
    : who_(who), discrete_(discrete), A_(A), B_(B), Q_(Q), R_(R) {
  require_square(who, "A", A);
  require_finite(who, "A", A);
  const Eigen::Index n = A.rows(), m = B.cols();
  if (m == 0) fail(who, "B must have at least one column, got " + shape(B));
  require_shape(who, "B", B, n, m);
  require_finite(who, "B", B);
  require_shape(who, "Q", Q, n, n);
  require_finite(who, "Q", Q);
  // Any symmetric Q (the general Riccati equation, as scipy's
  // solve_continuous_are and MATLAB's icare): no solver factors Q, and a
  // solution is returned only if it is verified stabilizing. lqr and dlqr
  // require Q >= 0 themselves (lqr.cpp).
  require_symmetric(who, "Q", Q);
  require_shape(who, "R", R, m, m);
  require_finite(who, "R", R);
  require_pd(who, "R", R);
}

// Gain, residual matrix and relative residual (care.hpp) of a symmetric X:
//   CARE: res = A'X + XA - (B'X)' G + Q,   G = R^{-1} B'X
//   DARE: res = A'XA - X - (B'XA)' G + Q,  G = (R + B'XB)^{-1} B'XA
// (With an indefinite Q, R + B'XB may be indefinite at the stabilizing X:
// then an LU solve instead of Cholesky.)
double RiccatiVerifier::evaluate(const Matrix& X) {
  Scratch& s = scratch();
  const Matrix &A = A_, &B = B_, &Q = Q_;
  s.rr = R_;
  if (!discrete_) {
    s.btx.noalias() = B.transpose() * X;
    s.t1.noalias() = A.transpose() * X;  // A'X; XA = (A'X)'
  } else {
    s.t2.noalias() = X * A;                   // XA
    s.t1.noalias() = A.transpose() * s.t2;    // A'XA
    s.btx.noalias() = B.transpose() * s.t2;   // B'XA
    s.xb.noalias() = X * B;
    s.rr.noalias() += B.transpose() * s.xb;
  }
  if (B.cols() == 1) {  // one input: a division, no factorization
    if (!(std::abs(s.rr(0, 0)) > 0) || !std::isfinite(s.rr(0, 0))) return kInf;
    s.g = s.btx / s.rr(0, 0);
  } else {
    Eigen::LLT<Eigen::Ref<Matrix>> llt(s.rr);  // R passed require_pd
    if (llt.info() == Eigen::Success) {
      s.g = s.btx;
      llt.solveInPlace(s.g);
    } else {
      if (!discrete_) return kInf;
      s.rr = R_;  // the failed LLT overwrote rr's lower triangle
      s.rr.noalias() += B.transpose() * s.xb;
      const Eigen::PartialPivLU<Eigen::Ref<Matrix>> lu(s.rr);
      if (!(lu.rcond() > std::numeric_limits<double>::epsilon())) return kInf;
      s.g = lu.solve(s.btx);
    }
  }
  s.t3.noalias() = s.btx.transpose() * s.g;
  double denom = 0;
  if (!discrete_) {
    s.res = s.t1 + s.t1.transpose() - s.t3 + Q;
    denom = 2 * s.t1.norm() + s.t3.norm() + Q.norm();
  } else {
    s.res = s.t1 - X - s.t3 + Q;
    denom = s.t1.norm() + X.norm() + s.t3.norm() + Q.norm();
  }
  const double num = s.res.norm();
  return denom > 0 ? num / denom : num;
}

// n <= 2 in closed form; else Eigen's solver, which beats LAPACK's DGEEV on
// small matrices.
bool RiccatiVerifier::closed_loop_stable() {
  Scratch& s = scratch();
  s.acl = A_;
  s.acl.noalias() -= B_ * s.g;
  if (!eigenvalues_small(s.acl, poles_)) {
    const Eigen::EigenSolver<Matrix> eig(s.acl, false);
    if (eig.info() != Eigen::Success) fail(who_, "internal error: the eigenvalues of A - B G did not converge");
    poles_ = eig.eigenvalues();
  }
  return discrete_ ? (poles_.cwiseAbs().array() < 1).all() : (poles_.real().array() < 0).all();
}

void RiccatiVerifier::require_stabilizable() const {
  const auto region = discrete_ ? PbhRegion::outside_open_disk : PbhRegion::closed_right_half;
  if (const auto z = uncontrollable_mode(A_, B_, region, kRankRtol))
    fail(who_, std::string("(A, B) must be stabilizable, but the eigenvalue ") + format_complex(*z) + " of A (" +
                   (discrete_ ? "|lambda| >= 1" : "Re >= 0") +
                   ") is uncontrollable (PBH: rank [A - lambda I, B] < n = " + std::to_string(A_.rows()) +
                   "); A = " + format(A_) + ", B = " + format(B_));
}

// The eigenvalue of the Hamiltonian matrix H = [A, -BR^{-1}B'; -Q, -A']
// closest to the imaginary axis (CARE), or of the symplectic pencil
// [A, 0; -Q, I] - z [I, BR^{-1}B'; 0, A'] closest to the unit circle (DARE).
// With (A, B) stabilizable, a stabilizing solution of the CARE exists iff
// none lies on the axis, for any symmetric Q (Zhou, Doyle & Glover, Robust
// and Optimal Control, 1996, ch. 13); eigenvalues come in pairs
// (lambda, -conj lambda), or (z, 1/conj z) for the DARE. Error path only.
std::string RiccatiVerifier::boundary_eigenvalue() const {
  const Eigen::Index n = A_.rows();
  const Matrix G = B_ * R_.llt().solve(B_.transpose());  // R passed require_pd
  Matrix H = Matrix::Zero(2 * n, 2 * n), E = Matrix::Identity(2 * n, 2 * n);
  H.topLeftCorner(n, n) = A_;
  H.bottomLeftCorner(n, n) = -Q_;
  ComplexVector ev;
  if (!discrete_) {
    H.topRightCorner(n, n) = -G;
    H.bottomRightCorner(n, n) = -A_.transpose();
    const Eigen::EigenSolver<Matrix> eig(H, false);
    if (eig.info() != Eigen::Success) return "";
    ev = eig.eigenvalues();
  } else {
    H.bottomRightCorner(n, n) = Matrix::Identity(n, n);
    E.topRightCorner(n, n) = G;
    E.bottomRightCorner(n, n) = A_.transpose();
    Eigen::GeneralizedEigenSolver<Matrix> eig(H, E, false);
    if (eig.info() != Eigen::Success) return "";
    ev.resize(2 * n);
    Eigen::Index k = 0;
    for (Eigen::Index i = 0; i < 2 * n; ++i)  // beta = 0: an infinite eigenvalue, paired with z = 0
      if (eig.betas()(i) != 0) ev(k++) = eig.alphas()(i) / eig.betas()(i);
    ev.conservativeResize(k);
  }
  if (ev.size() == 0) return "";
  Eigen::Index best = 0;
  const auto dist = [&](Eigen::Index i) { return discrete_ ? std::abs(std::abs(ev(i)) - 1) : std::abs(ev(i).real()); };
  for (Eigen::Index i = 1; i < ev.size(); ++i)
    if (dist(i) < dist(best)) best = i;
  return std::string("; the ") + (discrete_ ? "symplectic pencil's eigenvalue closest to the unit circle is "
                                            : "Hamiltonian's eigenvalue closest to the imaginary axis is ") +
         format_complex(ev(best)) + (discrete_ ? " (||z| - 1| = " : " (|Re| = ") + format_number(dist(best)) +
         (discrete_ ? std::string(")") : ", ||H||_F = " + format_number(H.norm()) + ")");
}

void RiccatiVerifier::fail_solver(const std::string& what, bool boundary) const {
  require_stabilizable();
  fail(who_, what + (boundary ? boundary_eigenvalue() : std::string()) + "; A = " + format(A_) +
                 ", B = " + format(B_) + ", Q = " + format(Q_) + ", R = " + format(R_));
}

// A solver's X can be inaccurate (ill-conditioned Schur vectors or sign
// function: badly scaled or nearly unstabilizable data, CAREX 2.1, 2.2,
// 4.1). Newton's method on the Riccati equation (Kleinman for the CARE,
// Hewer for the DARE) in correction form: with A_k = A - B G,
//   CARE: A_k' D + D A_k = -res,   DARE: A_k' D A_k - D = -res,
// X <- X + D; a step is kept only if it lowers the residual. Q >= 0 is not
// needed: from a stabilizing X the iteration converges to the stabilizing
// solution whenever one exists (Guo & Lancaster, Math. Comp. 67, 1998, for
// any symmetric Q); -res is then an indefinite right-hand side.
double RiccatiVerifier::newton(Matrix& x, double residual, const LyapunovKernel& lyap, double stop_below,
                               int max_steps) {
  Scratch& s = scratch();
  bool gain_of_x = true;  // the scratch's g and res belong to x
  for (int step = 0; step < max_steps && residual > stop_below; ++step) {
    s.acl = A_;
    s.acl.noalias() -= B_ * s.g;
    s.c = -0.5 * (s.res + s.res.transpose());
    if (lyap.solve(discrete_, s.acl, s.c) != 0 || !s.c.allFinite()) break;
    s.xt = x + s.c;
    symmetrize(s.xt);
    const double trial = evaluate(s.xt);
    gain_of_x = trial < residual;
    if (!gain_of_x) break;  // rejected: x stays, g and res are the trial's
    x = s.xt;
    residual = trial;
  }
  if (!gain_of_x) evaluate(x);
  return residual;
}

RiccatiSolution RiccatiVerifier::accept(Matrix x, const SolverTag& tag, const LyapunovKernel& lyap,
                                        double refine_above) {
  // Symmetry of X as computed, then symmetrize.
  const double asym = (x - x.transpose()).norm();
  if (!x.allFinite() || asym > kRiccatiResidualTol * x.norm()) {
    require_stabilizable();
    fail(who_, "the Riccati solution is not symmetric: ||X - X'||_F / ||X||_F = " + format_number(asym / x.norm()) +
                   " > " + format_number(kRiccatiResidualTol) + tag.str());
  }
  symmetrize(x);
  double residual = evaluate(x);

  const bool refined = std::isfinite(residual) && residual > refine_above;
  if (refined) residual = newton(x, residual, lyap, refine_above, kNewtonSteps);
  if (!(residual <= kRiccatiResidualTol)) {
    require_stabilizable();
    if (std::isinf(residual))
      fail(who_, "the Riccati solution failed verification: R + B'XB is singular for the computed X" + tag.str());
    fail(who_, "the Riccati solution failed verification: relative residual " + format_number(residual) + " > " +
                   format_number(kRiccatiResidualTol) + (refined ? " after Newton refinement" : "") + tag.str() +
                   "; A = " + format(A_) + ", B = " + format(B_) + ", Q = " + format(Q_) + ", R = " + format(R_));
  }
  return finish(x, residual, false, tag);
}

RiccatiSolution RiccatiVerifier::accept_evaluated(const Matrix& X, double residual, const SolverTag& tag) {
  return finish(X, residual, true, tag);
}

RiccatiSolution RiccatiVerifier::finish(const Matrix& x, double residual, bool stable_known, const SolverTag& tag) {
  const bool stable = stable_known || closed_loop_stable();
  if (!stable) {
    require_stabilizable();
    fail(who_, std::string("the Riccati solution failed verification: A - B G is not ") +
                   (discrete_ ? "Schur stable" : "Hurwitz") + ", eigenvalues " + format(poles_) + tag.str() +
                   ": no stabilizing solution found" + boundary_eigenvalue());
  }

  // Boundary test, indefinite Q only. Rounding splits a pair of Hamiltonian
  // (symplectic) eigenvalues that lies on the boundary, e.g. a double +-i,
  // by up to ~sqrt(eps) h, h = sqrt(2||A||^2 + 2||G|| ||Q||) (+2 for the
  // pencil's identity blocks), the Frobenius norm of H balanced by
  // diag(I, sI): a closed-loop margin below that does not prove that a
  // stabilizing solution exists (CAREX 2.5 at eps = 0, H with +-i double:
  // the computed X has poles -5.9e-8 +- i, tau = 1.6e-7). With Q >= 0 (and
  // G >= 0) an eigenvalue on the boundary forces Qx = 0 and B'y = 0 for its
  // eigenvector [x; y]: a mode of A, not a collision, so near-boundary poles
  // are kept (CAREX 2.8 at eps = 1e-6: -5e-13 +- i).
  const Eigen::Index n = A_.rows();
  Eigen::Index worst = 0;
  for (Eigen::Index i = 1; i < n; ++i)
    if (discrete_ ? std::abs(poles_(i)) > std::abs(poles_(worst)) : poles_(i).real() > poles_(worst).real())
      worst = i;
  const double margin = discrete_ ? 1 - std::abs(poles_(worst)) : -poles_(worst).real();
  if (g_norm_ < 0) {  // G = W'W, W = L^{-1}B', and ||W'W||_F = ||WW'||_F
    const Eigen::LLT<Matrix> llt(R_);  // R passed require_pd
    const Matrix w = llt.matrixL().solve(B_.transpose());
    g_norm_ = (w * w.transpose()).norm();
  }
  const double an = A_.norm(), tau = std::sqrt(std::numeric_limits<double>::epsilon() *
                                              ((discrete_ ? 2 : 0) + 2 * an * an + 2 * g_norm_ * Q_.norm()));
  if (margin < tau && !is_psd(Q_))
    fail(who_, std::string("no stabilizing solution exists to working precision: Q is indefinite (Q = ") +
                   format(Q_) + ") and the closed-loop pole " + format_complex(poles_(worst)) + " lies within " +
                   format_number(margin) + " of the " + (discrete_ ? "unit circle" : "imaginary axis") +
                   ", below the rounding bound sqrt(eps) h = " + format_number(tau) +
                   " by which a pair of eigenvalues on it can split" + boundary_eigenvalue() + "; A = " +
                   format(A_) + ", B = " + format(B_) + ", R = " + format(R_));
  RiccatiSolution sol;
  sol.X = x;
  sol.K = scratch().g;
  sol.poles = poles_;
  sol.residual = residual;
  return sol;
}

}  // namespace adrc::design::detail
