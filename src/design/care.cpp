#include "adrc/design/care.hpp"

#include "adrc/design/portable.hpp"
#include "solvers_internal.hpp"

#if ADRC_WITH_SLICOT
#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "check.hpp"
#include "riccati_verify.hpp"
#include "slicot.hpp"
#endif

namespace adrc::design {

#if ADRC_WITH_SLICOT
namespace {

using fortran::Int;
using fortran::Logical;
using MapM = Eigen::Map<Matrix>;

// Newton refinement (riccati_verify.cpp): tried when SB02OD's residual
// exceeds kRefineAbove. The acceptance test stays residual <= kRiccatiResidualTol.
constexpr double kRefineAbove = 1e-13;

// The fast path (CARE only) is Laub's Schur method: LAPACK DGEES orders the
// real Schur form of the 2n Hamiltonian with SLICOT's SB02MV (stable
// eigenvalues first), as SLICOT SB02MD does; X = U21 U11^{-1} then comes from
// the LU solve the symmetry check needs anyway. SB02MD itself also scales the
// blocks and estimates rcond(U11), work the checks below make redundant
// (1.0 of its 3.7 us here). It is tried for n <= kFastMaxN when the Cholesky
// estimate of rcond(R) is at least kFastMinRcondR (always for one input;
// G = B R^{-1} B' then loses at most ~1e6 eps), and its X is kept only with a
// residual of at most kFastAccept (~45 eps: on badly scaled data, e.g. the
// double integrator with Q/R = 1e6 of test_lqr.cpp, the Schur method's
// residual, measured with SB02MD, is 3e-14 and its X off by 8e-12, where SB02OD's is exact to
// 1e-14). Anything else goes to SB02OD, which works on B and R without
// inverting R. For larger n the attempt rarely passes the gate (residuals
// grow with n) and would only add its cost.
constexpr Eigen::Index kFastMaxN = 4;
constexpr double kFastMinRcondR = 1e-6;
constexpr double kFastAccept = 1e-14;

// The fast path's and SB02OD's arrays live in one buffer per thread, grown on
// demand: after the first call of a given size the solver part allocates
// nothing (the verification keeps its own per-thread temporaries).
struct Workspace {
  std::vector<double> d;
  std::vector<Int> i;
  std::vector<Logical> l;
  double* next = nullptr;

  void reserve(std::size_t doubles, std::size_t ints, std::size_t logicals) {
    if (d.size() < doubles) d.resize(doubles);
    if (i.size() < ints) i.resize(ints);
    if (l.size() < logicals) l.resize(logicals);
    next = d.data();
  }
  double* take(std::size_t count) {
    if (next + count > d.data() + d.size()) throw std::logic_error("adrc: Riccati workspace undersized (bug)");
    double* p = next;
    next += count;
    return p;
  }
  MapM mat(Eigen::Index rows, Eigen::Index cols) {
    return MapM(take(static_cast<std::size_t>(rows * cols)), rows, cols);
  }
};

Workspace& workspace() {
  thread_local Workspace ws;
  return ws;
}

std::string info_meaning(Int info, bool discrete) {
  switch (info) {
    case 1: return "the extended matrix pencil is singular (possibly due to rounding errors)";
    case 2: return "the QZ (or QR) algorithm failed to converge";
    case 3: return "reordering of the generalized eigenvalues failed";
    case 4:
      return "after reordering, rounding errors changed some complex eigenvalues so that the leading "
             "ones no longer satisfy the stability condition (possibly due to scaling)";
    case 5:
      return std::string("the number of stable eigenvalues found is not n: the pencil has eigenvalues on the ") +
             (discrete ? "unit circle" : "imaginary axis") +
             ", so no stabilizing solution exists (typically a mode on the stability boundary that is "
             "unobservable from Q or uncontrollable, or, for an indefinite Q, a pair of eigenvalues that met on it)";
    case 6:
      return "a singular matrix was met while computing X (U11 is singular: the stable deflating subspace is not "
             "the graph of a matrix X, so no stabilizing solution exists)";
    default: return "unknown INFO value";
  }
}

// Fast path (small CARE, well-conditioned R): Laub's Schur method on the 2n
// Hamiltonian [A, -G; -Q, -A'], G = B R^{-1} B' (eq. 8). True, with X in x,
// if X passes the symmetry check, its residual is at most kFastAccept and
// A - BG is Hurwitz (v then holds its gain and poles); otherwise SB02OD
// solves it as if the fast path had not been tried. The Schur method needs
// only a symmetric Q (the stable invariant subspace of a Hamiltonian matrix
// is Lagrangian, so X is symmetric), so it serves indefinite Q too.
bool fast_care(detail::RiccatiVerifier& v, const Matrix& A, const Matrix& B, const Matrix& Q, const Matrix& R,
               Workspace& ws, MapM& x, double& residual) {
  const Eigen::Index n = A.rows(), m = B.cols();
  const Int N = static_cast<Int>(n), n2 = 2 * N;
  const auto sz = [](Int k) { return static_cast<std::size_t>(k); };
  MapM rl = ws.mat(m, m), w = ws.mat(m, n), gm = ws.mat(n, n), u11 = ws.mat(n, n), u21t = ws.mat(n, n),
       xraw = ws.mat(n, n);
  double* s = ws.take(sz(n2 * n2));
  double* u = ws.take(sz(n2 * n2));
  double* wr = ws.take(sz(n2));
  double* wi = ws.take(sz(n2));
  double* dwork = ws.take(sz(3 * n2));
  if (m == 1) {  // G = B B' / r (r > 0: require_pd)
    gm.noalias() = B * B.transpose();
    gm /= R(0, 0);
  } else {
    rl = R;
    const Eigen::LLT<Eigen::Ref<Matrix>> llt(rl);  // R passed require_pd
    if (llt.info() != Eigen::Success || !(llt.rcond() >= kFastMinRcondR)) return false;
    w = B.transpose();
    llt.matrixL().solveInPlace(w);  // W = L^{-1} B', G = W'W
    gm.noalias() = w.transpose() * w;
  }
  v.set_g_norm(gm.norm());
  // H in s (2n x 2n, column-major), from the upper triangles of G and Q,
  // with SB02MD's scaling (SCAL = 'G'): if q = sqrt||Q||_1 > g =
  // sqrt||G||_1 > 0, Q is divided and G multiplied by q/g, and the X of
  // the scaled equation times q/g solves the original one.
  const auto norm1 = [n](const auto& S) {  // 1-norm of the symmetric S (upper triangle)
    double best = 0;
    for (Eigen::Index j = 0; j < n; ++j) {
      double c = 0;
      for (Eigen::Index i = 0; i < n; ++i) c += std::abs(i <= j ? S(i, j) : S(j, i));
      best = std::max(best, c);
    }
    return best;
  };
  const double qn = std::sqrt(norm1(Q)), gn = std::sqrt(norm1(gm));
  const double scale = qn > gn && gn > 0 ? qn / gn : 1.0;
  Eigen::Map<Matrix> H(s, n2, n2);
  H.topLeftCorner(n, n) = A;
  H.bottomRightCorner(n, n) = -A.transpose();
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = 0; i < n; ++i) {
      const bool up = i <= j;
      H(i, n + j) = -(up ? gm(i, j) : gm(j, i)) * scale;
      H(n + i, j) = -(up ? Q(i, j) : Q(j, i)) / scale;
    }
  Int sdim = 0, info = 0;
  const Int lw = 3 * n2;
  dgees_("V", "S", sb02mv_, &n2, s, &n2, &sdim, wr, wi, u, &n2, dwork, &lw, ws.l.data(), &info, 1, 1);
  // n stable eigenvalues: none on the imaginary axis (else SB02OD reports it).
  if (info != 0 || sdim != N) return false;
  // X' = (U11')^{-1} U21'; symmetric to rounding if U is accurate.
  const Eigen::Map<Matrix> U(u, n2, n2);
  u11 = U.topLeftCorner(n, n);
  u21t = U.bottomLeftCorner(n, n).transpose();
  const Eigen::PartialPivLU<Eigen::Ref<Matrix>> lu(u11);
  xraw.noalias() = lu.transpose().solve(u21t);
  const double asym = (xraw - xraw.transpose()).norm();
  if (!xraw.allFinite() || asym > kRiccatiResidualTol * xraw.norm()) return false;
  x = (0.5 * scale) * (xraw + xraw.transpose());
  residual = v.evaluate(x);
  return residual <= kFastAccept && v.closed_loop_stable();
}

}  // namespace

namespace detail {

const LyapunovKernel kLyapunovSlicot = {"SB03MD", [](bool discrete, Matrix& A, Matrix& C) -> int {
  const Int n = static_cast<Int>(A.rows());
  Matrix U(n, n);
  std::vector<double> wr(static_cast<std::size_t>(n)), wi(static_cast<std::size_t>(n));
  const Int ldwork = std::max<Int>(1, std::max(n * n, 3 * n)) + 64;
  std::vector<double> dwork(static_cast<std::size_t>(ldwork));
  Int iwork = 0, info = 0;  // IWORK is not referenced for JOB = 'X'
  double scale = 1, sep = 0, ferr = 0;
  sb03md_(discrete ? "D" : "C", "X", "N", "N", &n, A.data(), &n, U.data(), &n, C.data(), &n, &scale, &sep, &ferr,
          wr.data(), wi.data(), &iwork, dwork.data(), &ldwork, &info, 1, 1, 1, 1);
  if (info != 0) return info;
  if (!(scale > 0)) return -1;
  C /= scale;
  return 0;
}};

RiccatiSolution solve_riccati(const char* who, bool discrete, const Matrix& A, const Matrix& B, const Matrix& Q,
                              const Matrix& R) {
  RiccatiVerifier v(who, discrete, A, B, Q, R);
  const Eigen::Index n = A.rows(), m = B.cols();

  // One buffer for the solvers, sizes as documented (see slicot.hpp):
  //   SB02OD (JOBB = 'B'): A, B, Q, R copies, X, L (1), ALFAR/ALFAI/BETA (2n
  //     each), S and T ((2n+m)^2 each), U ((2n)^2), DWORK;
  //   fast path: R's Cholesky factor (m x m), W = L^{-1}B' (m x n), G, U11,
  //     U21' and the unsymmetrized X (n x n each), the Hamiltonian and its
  //     Schur vectors ((2n)^2 each), WR/WI (2n each), DGEES's WORK (6n).
  const Int N = static_cast<Int>(n), M = static_cast<Int>(m), P = 0, one = 1;
  const Int nm = 2 * N + M, n2 = 2 * N;
  const Int ldwork = std::max({7 * (2 * N + 1) + 16, 16 * N, 2 * N + M, 3 * M});
  const auto sz = [](Int k) { return static_cast<std::size_t>(k); };
  Workspace& ws = workspace();
  ws.reserve(sz(N * N) * 3 + sz(N * M) + sz(M * M) + 1 + sz(3 * n2) + sz(nm * nm) * 2 + sz(n2 * n2) + sz(ldwork) +
                 sz(M * M + M * N + 4 * N * N) + sz(2 * n2 * n2 + 5 * n2),
             sz(std::max({Int(1), M, n2})), sz(n2));
  MapM x = ws.mat(n, n);
  double residual = 0;
  if (!discrete && n <= kFastMaxN && fast_care(v, A, B, Q, R, ws, x, residual))
    return v.accept_evaluated(x, residual, {"Schur method, residual", residual});

  ws.next = ws.d.data() + n * n;  // the fast path's arrays are free again
  MapM a = ws.mat(n, n), b = ws.mat(n, m), q = ws.mat(n, n), r = ws.mat(m, m);
  double* alfar = ws.take(sz(n2));
  double* alfai = ws.take(sz(n2));
  double* beta = ws.take(sz(n2));
  double* s = ws.take(sz(nm * nm));
  double* t = ws.take(sz(nm * nm));
  double* u = ws.take(sz(n2 * n2));
  double* dwork = ws.take(sz(ldwork));
  double* l = ws.take(1);
  double rcond = 0;
  Int info = 0;
  a = A;
  b = B;
  // check.hpp accepted Q and R as symmetric to rounding; SB02OD reads the
  // upper triangles (UPLO = 'U').
  q = Q;
  r = R;
  *l = 0;
  const double tol = 0;  // SB02OD's default rank tolerance for compressing the pencil
  sb02od_(discrete ? "D" : "C", "B", "N", "U", "Z", "S", &N, &M, &P, a.data(), &N, b.data(), &N, q.data(), &N,
          r.data(), &M, l, &one, &rcond, x.data(), &N, alfar, alfai, beta, s, &nm, t, &nm, u, &n2, &tol,
          ws.i.data(), dwork, &ldwork, ws.l.data(), &info, 1, 1, 1, 1, 1, 1);
  if (info < 0) fail(who, "internal error: SB02OD rejected its argument " + std::to_string(-info) + " as illegal");
  if (info > 0)
    v.fail_solver(std::string("SB02OD failed with INFO = ") + std::to_string(info) + ": " +
                      info_meaning(info, discrete),
                  info == 5 || info == 6);
  return v.accept(x, {"SB02OD rcond", rcond}, kLyapunovSlicot, kRefineAbove);
}

}  // namespace detail
#else
namespace detail {

RiccatiSolution solve_riccati(const char* who, bool discrete, const Matrix& A, const Matrix& B, const Matrix& Q,
                              const Matrix& R) {
  return solve_riccati_portable(who, discrete, A, B, Q, R);
}

}  // namespace detail
#endif

RiccatiSolution care(const Matrix& A, const Matrix& B, const Matrix& Q, const Matrix& R) {
  return detail::solve_riccati("care", false, A, B, Q, R);
}

RiccatiSolution dare(const Matrix& A, const Matrix& B, const Matrix& Q, const Matrix& R) {
  return detail::solve_riccati("dare", true, A, B, Q, R);
}

namespace portable {

RiccatiSolution care(const Matrix& A, const Matrix& B, const Matrix& Q, const Matrix& R) {
  return detail::solve_riccati_portable("care", false, A, B, Q, R);
}

RiccatiSolution dare(const Matrix& A, const Matrix& B, const Matrix& Q, const Matrix& R) {
  return detail::solve_riccati_portable("dare", true, A, B, Q, R);
}

}  // namespace portable
}  // namespace adrc::design
