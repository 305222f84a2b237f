#include "adrc/design/ctrb.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <cmath>
#include <limits>
#include <vector>

#include "check.hpp"
#include "solvers_internal.hpp"

namespace adrc::design {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

// Eigenvalues of a perturbed k-fold defective eigenvalue spread over a circle
// of radius ~ eps^(1/k) ||A||, but their mean is accurate to O(eps ||A||).
// The PBH test therefore also tries the mean of each cluster of eigenvalues
// closer than this (relative to ||A||_F) to each other: without it, a
// similarity-transformed uncontrollable Jordan block would pass the test at
// each of its (perturbed) computed eigenvalues.
constexpr double kClusterRtol = 1e-5;

// Eigenvalues this close to the stability boundary (relative to ||A||_F, or
// to 1 for the unit circle) are treated as on it, so that an integrator
// computed as -1e-17 is still tested.
constexpr double kBoundaryMargin = 1e3 * kEps;

void require_pair(const char* who, const Matrix& A, const char* bname, const Matrix& B, bool by_rows) {
  detail::require_square(who, "A", A);
  detail::require_finite(who, "A", A);
  if (by_rows)
    detail::require_shape(who, bname, B, A.rows(), B.cols());
  else
    detail::require_shape(who, bname, B, B.rows(), A.rows());
  detail::require_finite(who, bname, B);
}

void require_rtol(const char* who, double rtol) {
  if (!std::isfinite(rtol) || rtol < 0)
    detail::fail(who, "rtol must be finite and >= 0, got " + detail::format_number(rtol));
}

// Numerical rank: singular values (descending) above rtol * sigma_max.
template <class M>
Eigen::Index rank_of(const M& m, double rtol) {
  if (m.size() == 0) return 0;
  const Eigen::JacobiSVD<M> svd(m);
  const auto& s = svd.singularValues();
  Eigen::Index r = 0;
  while (r < s.size() && s(r) > 0 && s(r) > rtol * s(0)) ++r;
  return r;
}

bool in_region(std::complex<double> z, detail::PbhRegion region, double margin) {
  switch (region) {
    case detail::PbhRegion::all: return true;
    case detail::PbhRegion::closed_right_half: return z.real() >= -margin;
    case detail::PbhRegion::outside_open_disk: return std::abs(z) >= 1 - margin;
  }
  return true;
}

}  // namespace

namespace detail {

std::string format_number(double v) {
  const std::string s = format(Matrix(Matrix::Constant(1, 1, v)));
  return s.substr(2, s.size() - 4);  // drop "[[" and "]]"
}

std::string format_complex(std::complex<double> z) {
  const std::string s = format(ComplexVector(ComplexVector::Constant(1, z)));
  return s.substr(1, s.size() - 2);  // drop the vector's brackets
}

std::optional<std::complex<double>> uncontrollable_mode(const Matrix& A, const Matrix& B, PbhRegion region,
                                                        double rtol) {
  const Eigen::Index n = A.rows(), m = B.cols();
  const ComplexVector lambda = Eigen::EigenSolver<Matrix>(A, false).eigenvalues();
  const double normA = A.norm();
  const double margin = region == PbhRegion::outside_open_disk ? kBoundaryMargin * std::max(1.0, normA)
                                                                : kBoundaryMargin * normA;
  // Candidates: each eigenvalue and each cluster mean, upper half plane only
  // (the test at conj(z) is the conjugate of the test at z).
  std::vector<std::complex<double>> candidates;
  candidates.reserve(2 * static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) {
    if (lambda(i).imag() < 0) continue;
    candidates.push_back(lambda(i));
    std::complex<double> sum = 0;
    int count = 0;
    for (Eigen::Index j = 0; j < n; ++j)
      if (std::abs(lambda(j) - lambda(i)) <= kClusterRtol * normA) {
        sum += lambda(j);
        ++count;
      }
    if (count > 1) {
      const std::complex<double> mean = sum / double(count);
      candidates.emplace_back(mean.real(), std::max(0.0, mean.imag()));
    }
  }
  Eigen::MatrixXcd M(n, n + m);
  M.rightCols(m) = B.cast<std::complex<double>>();
  for (const std::complex<double> z : candidates) {
    if (!in_region(z, region, margin)) continue;
    M.leftCols(n) = A.cast<std::complex<double>>();
    M.leftCols(n).diagonal().array() -= z;
    if (rank_of(M, rtol) < n) return z;
  }
  return std::nullopt;
}

}  // namespace detail

Matrix ctrb(const Matrix& A, const Matrix& B) {
  require_pair("ctrb", A, "B", B, true);
  const Eigen::Index n = A.rows(), m = B.cols();
  Matrix C(n, n * m);
  if (m == 0) return C;
  C.leftCols(m) = B;
  for (Eigen::Index k = 1; k < n; ++k) C.middleCols(k * m, m).noalias() = A * C.middleCols((k - 1) * m, m);
  return C;
}

Matrix obsv(const Matrix& A, const Matrix& C) {
  require_pair("obsv", A, "C", C, false);
  const Eigen::Index n = A.rows(), p = C.rows();
  Matrix O(n * p, n);
  if (p == 0) return O;
  O.topRows(p) = C;
  for (Eigen::Index k = 1; k < n; ++k) O.middleRows(k * p, p).noalias() = O.middleRows((k - 1) * p, p) * A;
  return O;
}

Eigen::Index rank(const Matrix& M, double rtol) {
  require_rtol("rank", rtol);
  detail::require_finite("rank", "M", M);
  return rank_of(M, rtol);
}

bool is_controllable(const Matrix& A, const Matrix& B, double rtol) {
  require_pair("is_controllable", A, "B", B, true);
  require_rtol("is_controllable", rtol);
  return !detail::uncontrollable_mode(A, B, detail::PbhRegion::all, rtol);
}

bool is_observable(const Matrix& A, const Matrix& C, double rtol) {
  require_pair("is_observable", A, "C", C, false);
  require_rtol("is_observable", rtol);
  return !detail::uncontrollable_mode(A.transpose(), C.transpose(), detail::PbhRegion::all, rtol);
}

bool is_stabilizable(const Matrix& A, const Matrix& B, bool discrete, double rtol) {
  require_pair("is_stabilizable", A, "B", B, true);
  require_rtol("is_stabilizable", rtol);
  const auto region = discrete ? detail::PbhRegion::outside_open_disk : detail::PbhRegion::closed_right_half;
  return !detail::uncontrollable_mode(A, B, region, rtol);
}

bool is_detectable(const Matrix& A, const Matrix& C, bool discrete, double rtol) {
  require_pair("is_detectable", A, "C", C, false);
  require_rtol("is_detectable", rtol);
  const auto region = discrete ? detail::PbhRegion::outside_open_disk : detail::PbhRegion::closed_right_half;
  return !detail::uncontrollable_mode(A.transpose(), C.transpose(), region, rtol);
}

}  // namespace adrc::design
