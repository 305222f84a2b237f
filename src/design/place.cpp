// place: the choice between the robust KNV method (place_knv.cpp) and SLICOT
// SB01BD by their verified accuracy (place.hpp); acker: Ackermann. The
// portable place (portable.hpp; the public one without SLICOT) replaces
// SB01BD by the controller-Hessenberg method (place_siso.cpp): alone for one
// input, and as the fallback on B v for several (KNV needs each pole's
// multiplicity <= rank(B); a single input's closed loop takes any).
#include "adrc/design/place.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "adrc/design/ctrb.hpp"
#include "adrc/design/portable.hpp"
#include "check.hpp"
#include "place_internal.hpp"
#include "solvers_internal.hpp"
#if ADRC_WITH_SLICOT
#include "slicot.hpp"
#endif

namespace adrc::design {
namespace {

using cplx = std::complex<double>;

// A complex pole's partner must be its conjugate to this relative accuracy.
constexpr double kConjugateRtol = 1e-12;

struct RealPoles {
  std::vector<double> wr, wi;  // conjugate pairs consecutive, +imag first
};

void validate(const char* who, const Matrix& A, const Matrix& B, const ComplexVector& poles) {
  detail::require_square(who, "A", A);
  detail::require_finite(who, "A", A);
  const Eigen::Index n = A.rows();
  if (B.cols() == 0) detail::fail(who, "B must have at least one column, got " + detail::shape(B));
  detail::require_shape(who, "B", B, n, B.cols());
  detail::require_finite(who, "B", B);
  if (poles.size() != n)
    detail::fail(who, "poles must have n = " + std::to_string(n) + " entries (one per state), got " +
                          std::to_string(poles.size()) + ": poles = " + detail::format(poles));
  if (!poles.allFinite()) detail::fail(who, "poles must be finite, got poles = " + detail::format(poles));
}

RealPoles split_conjugates(const char* who, const ComplexVector& poles) {
  const Eigen::Index n = poles.size();
  RealPoles r;
  r.wr.reserve(static_cast<std::size_t>(n));
  r.wi.reserve(static_cast<std::size_t>(n));
  std::vector<bool> used(static_cast<std::size_t>(n), false);
  for (Eigen::Index i = 0; i < n; ++i) {
    if (used[std::size_t(i)]) continue;
    used[std::size_t(i)] = true;
    const cplx p = poles(i);
    if (p.imag() == 0) {
      r.wr.push_back(p.real());
      r.wi.push_back(0);
      continue;
    }
    Eigen::Index partner = -1;
    for (Eigen::Index j = i + 1; j < n && partner < 0; ++j)
      if (!used[std::size_t(j)] && std::abs(poles(j) - std::conj(p)) <= kConjugateRtol * std::abs(p)) partner = j;
    if (partner < 0)
      detail::fail(who, "poles must be closed under complex conjugation, got " + detail::format_complex(p) +
                            " without its conjugate " + detail::format_complex(std::conj(p)) +
                            ": poles = " + detail::format(poles));
    used[std::size_t(partner)] = true;
    const double re = 0.5 * (p.real() + poles(partner).real());
    const double im = 0.5 * (std::abs(p.imag()) + std::abs(poles(partner).imag()));
    r.wr.insert(r.wr.end(), {re, re});
    r.wi.insert(r.wi.end(), {im, -im});
  }
  return r;
}

void require_controllable(const char* who, const Matrix& A, const Matrix& B) {
  if (const auto z = detail::uncontrollable_mode(A, B, detail::PbhRegion::all, kRankRtol))
    detail::fail(who, "(A, B) must be controllable, but the eigenvalue " + detail::format_complex(*z) +
                          " of A is uncontrollable (PBH: rank [A - lambda I, B] < n = " + std::to_string(A.rows()) +
                          "); A = " + detail::format(A) + ", B = " + detail::format(B));
}

// The verification of place_verify.cpp, as a DesignError when it fails.
detail::PoleCheck require_verified(const char* who, const Matrix& A, const Matrix& B, const Matrix& K,
                                   const ComplexVector& poles) {
  detail::PoleCheck c = detail::check_poles(A, B, K, poles);
  if (!c.failure.empty()) detail::fail(who, c.failure);
  return c;
}

#if ADRC_WITH_SLICOT
using fortran::Int;

std::string sb01bd_meaning(Int info) {
  switch (info) {
    case 1: return "the reduction of A to a real Schur form failed";
    case 2:
      return "a failure was detected during the ordering of the real Schur form of A, or in the iterative "
             "process for reordering the eigenvalues of Z'(A + B F)Z along the diagonal";
    case 3:
      return "the number of eigenvalues to be assigned is less than the number of possibly assignable "
             "eigenvalues";
    case 4: return "an attempt was made to place a complex conjugate pair on the location of a real eigenvalue";
    default: return "unknown INFO value";
  }
}

// SLICOT SB01BD with every eigenvalue of A assigned; K unverified.
Matrix sb01bd(const char* who, const Matrix& A, const Matrix& B, RealPoles p) {
  const Int N = static_cast<Int>(A.rows()), M = static_cast<Int>(B.cols()), NP = N;
  // Every eigenvalue of A must be assigned: SB01BD keeps those with
  // Re < ALPHA fixed, so ALPHA goes below the smallest real part.
  const ComplexVector eigA = Eigen::EigenSolver<Matrix>(A, false).eigenvalues();
  const double min_re = eigA.real().minCoeff();
  const double alpha = min_re - std::max(1.0, std::abs(min_re));
  Matrix a = A, b = B, f(M, N), z(N, N);
  const Int ldwork = std::max({Int(1), 5 * M, 5 * N, 2 * N + 4 * M});
  std::vector<double> dwork(static_cast<std::size_t>(ldwork));
  const double tol = 0;  // SB01BD's default controllability tolerance
  Int nfp = 0, nap = 0, nup = 0, iwarn = 0, info = 0;
  sb01bd_("C", &N, &M, &NP, &alpha, a.data(), &N, b.data(), &N, p.wr.data(), p.wi.data(), &nfp, &nap, &nup,
          f.data(), &M, z.data(), &N, &tol, dwork.data(), &ldwork, &iwarn, &info, 1);
  if (info < 0)
    detail::fail(who, "internal error: SB01BD rejected its argument " + std::to_string(-info) + " as illegal");
  if (nup > 0)
    detail::fail(who, "(A, B) must be controllable, but SB01BD found " + std::to_string(nup) +
                          " uncontrollable eigenvalue(s) of A; A = " + detail::format(A) +
                          ", B = " + detail::format(B));
  if (info > 0)
    detail::fail(who, "SB01BD failed with INFO = " + std::to_string(info) + ": " + sb01bd_meaning(info) + " (" +
                          std::to_string(nap) + " of " + std::to_string(N) + " poles assigned)");
  if (nap != N || nfp != 0)
    detail::fail(who, "SB01BD assigned " + std::to_string(nap) + " of " + std::to_string(N) + " poles (" +
                          std::to_string(nfp) + " kept fixed)");
  return -f;  // SB01BD: eig(A + B F) = poles; u = -K x
}
#endif

PlaceResult make_result(Matrix K, detail::PoleCheck c, const char* method, int iterations) {
  return PlaceResult{std::move(K), std::move(c.achieved), c.error, c.cond, method, iterations};
}

// The single-input method on B v for several inputs: the first v of ones,
// e_1, ..., e_m that makes (A, Bv) controllable; K = v k.
Matrix hessenberg_bv(const char* who, const Matrix& A, const Matrix& B, const ComplexVector& ordered) {
  const Eigen::Index m = B.cols();
  std::string why;
  for (Eigen::Index j = -1; j < m; ++j) {
    const Vector v = j < 0 ? Vector(Vector::Ones(m) / std::sqrt(double(m))) : Vector(Vector::Unit(m, j));
    try {
      return v * detail::place_siso(who, A, B * v, ordered);
    } catch (const DesignError& e) {
      why = e.what();
    }
  }
  detail::fail(who, "no input direction v in {ones, e_1, ..., e_m} makes (A, B v) controllable (last: " + why + ")");
}

// place_result with SLICOT's SB01BD (slicot) or the controller-Hessenberg
// method as the second method.
PlaceResult place_with(bool slicot, const Matrix& A, const Matrix& B, const ComplexVector& poles) {
  const char* who = "place";
  validate(who, A, B, poles);
  RealPoles p = split_conjugates(who, poles);
  require_controllable(who, A, B);
  ComplexVector ordered(A.rows());
  for (Eigen::Index i = 0; i < ordered.size(); ++i) ordered(i) = {p.wr[std::size_t(i)], p.wi[std::size_t(i)]};
#if !ADRC_WITH_SLICOT
  slicot = false;
#endif
  const char* second = slicot ? "sb01bd" : B.cols() == 1 ? "hessenberg" : "hessenberg_bv";
  const auto second_gain = [&]() -> Matrix {
#if ADRC_WITH_SLICOT
    if (slicot) return sb01bd(who, A, B, p);
#endif
    return B.cols() == 1 ? detail::place_siso(who, A, B, ordered) : hessenberg_bv(who, A, B, ordered);
  };
  if (B.cols() == 1 && slicot) {  // unique gain: SB01BD alone, as its errors say
    Matrix K = second_gain();
    detail::PoleCheck c = require_verified(who, A, B, K, poles);
    return make_result(std::move(K), std::move(c), second, 0);
  }
  // Both methods, each verified; the better verified accuracy wins (KNV on
  // ties). The accuracy includes eig's own rounding, eps * cond(X) *
  // ||A - BK||, below which the measured pole errors are noise. (Without
  // SLICOT also for one input: the Hessenberg method's rounding grows with
  // ||phi(H)||, KNV's (the unique eigenvectors, K from them) with their
  // condition number; neither bounds the other, and KNV refuses repeated
  // poles.)
  std::optional<PlaceResult> best;
  double best_accuracy = 0;
  std::string failures;
  const auto consider = [&](const char* method, const auto& compute) {
    try {
      auto [K, iterations] = compute();
      detail::PoleCheck c = detail::check_poles(A, B, K, poles);
      if (!c.failure.empty()) {
        failures += std::string(failures.empty() ? "" : "; ") + method + ": " + c.failure;
      } else if (!best || c.accuracy < best_accuracy) {
        best_accuracy = c.accuracy;
        best = make_result(std::move(K), std::move(c), method, iterations);
      }
    } catch (const DesignError& e) {
      const std::string what = e.what(), prefix = std::string(who) + ": ";
      failures += std::string(failures.empty() ? "" : "; ") + method + ": " +
                  (what.rfind(prefix, 0) == 0 ? what.substr(prefix.size()) : what);
    }
  };
  consider("knv0", [&] {
    detail::KnvGain g = detail::place_knv0(who, A, B, ordered);
    return std::pair<Matrix, int>(std::move(g.K), g.iterations);
  });
  consider(second, [&] { return std::pair<Matrix, int>(second_gain(), 0); });
  if (!best) detail::fail(who, "no method placed the poles " + detail::format(poles) + ": " + failures);
  return *best;
}

}  // namespace

PlaceResult place_result(const Matrix& A, const Matrix& B, const ComplexVector& poles) {
  return place_with(true, A, B, poles);
}

Matrix place(const Matrix& A, const Matrix& B, const ComplexVector& poles) { return place_result(A, B, poles).K; }

Matrix acker(const Matrix& A, const Matrix& B, const ComplexVector& poles) {
  const char* who = "acker";
  validate(who, A, B, poles);
  if (B.cols() != 1) detail::fail(who, "B must have a single column (SISO), got " + detail::shape(B));
  split_conjugates(who, poles);
  require_controllable(who, A, B);
  const Eigen::Index n = A.rows();

  // Desired characteristic polynomial s^n + c(1) s^(n-1) + ... + c(n): real
  // for conjugate-closed poles.
  Eigen::VectorXcd c = Eigen::VectorXcd::Zero(n + 1);
  c(0) = 1;
  for (Eigen::Index k = 0; k < n; ++k)
    for (Eigen::Index j = k + 1; j >= 1; --j) c(j) -= poles(k) * c(j - 1);
  // phi(A) by Horner.
  Matrix phi = Matrix::Identity(n, n);
  for (Eigen::Index j = 1; j <= n; ++j) {
    phi = phi * A;
    phi.diagonal().array() += c(j).real();
  }
  // K = e_n' ctrb^{-1} phi(A): solve ctrb' y = e_n, then K = y' phi(A).
  const Matrix C = ctrb(A, B);
  const Eigen::PartialPivLU<Matrix> lu(C.transpose());
  const double rc = lu.rcond();
  if (!(rc > std::numeric_limits<double>::epsilon()))
    detail::fail(who, "ctrb(A, B) is numerically singular (reciprocal condition " + detail::format_number(rc) +
                          "): use place for this pair; A = " + detail::format(A) + ", B = " + detail::format(B));
  const Vector y = lu.solve(Vector::Unit(n, n - 1));
  const Matrix K = y.transpose() * phi;
  require_verified(who, A, B, K, poles);
  return K;
}

namespace portable {
PlaceResult place_result(const Matrix& A, const Matrix& B, const ComplexVector& poles) {
  return place_with(false, A, B, poles);
}
Matrix place(const Matrix& A, const Matrix& B, const ComplexVector& poles) { return place_result(A, B, poles).K; }
}  // namespace portable

}  // namespace adrc::design
