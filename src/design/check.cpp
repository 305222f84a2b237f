#include "check.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <sstream>

#include "adrc/design/text.hpp"

namespace adrc::design::detail {
namespace {

// Relative tolerance for symmetry and semidefiniteness: a few hundred ulps of
// the matrix's scale, so that a matrix symmetric to rounding passes.
constexpr double kSymRtol = 1e-12;

double scale(const Matrix& M) { return M.size() ? M.cwiseAbs().maxCoeff() : 0.0; }

// Smallest eigenvalue of the symmetric part of M; closed form for n <= 2
// (the 2x2 one is accurate to ~eps * max |M_ij|, as the iterative solver, far
// inside kSymRtol), without the solver's heap temporaries.
double min_sym_eigenvalue(const Matrix& M) {
  if (M.rows() == 1) return M(0, 0);
  if (M.rows() == 2) {
    const double a = M(0, 0), c = M(1, 1), b = 0.5 * (M(0, 1) + M(1, 0));
    return 0.5 * (a + c) - std::hypot(0.5 * (a - c), b);
  }
  Eigen::SelfAdjointEigenSolver<Matrix> es(0.5 * (M + M.transpose()), Eigen::EigenvaluesOnly);
  return es.eigenvalues().minCoeff();
}

}  // namespace

void require_symmetric(const std::string& where, const std::string& name, const Matrix& M) {
  require_square(where, name, M);
  const double asym = (M - M.transpose()).cwiseAbs().maxCoeff();
  if (asym > kSymRtol * scale(M))
    fail(where, name + " must be symmetric, got " + name + " = " + format(M) +
                    " (max |M - M'| = " + text::general(asym) + ")");
}

std::string shape(const Matrix& M) { return std::to_string(M.rows()) + "x" + std::to_string(M.cols()); }

std::string format(const Matrix& M) {
  if (M.size() > 36) return "<" + shape(M) + " matrix>";
  std::string s = "[";
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    s += i ? ", [" : "[";
    for (Eigen::Index j = 0; j < M.cols(); ++j) s += (j ? ", " : "") + text::general(M(i, j));
    s += "]";
  }
  return s + "]";
}

std::string format(const ComplexVector& v) {
  std::string s = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    s += i ? ", " : "";
    const double re = v(i).real(), im = v(i).imag();
    s += im == 0 ? text::general(re) : text::general(re) + (im < 0 ? "-" : "+") + text::general(std::abs(im)) + "j";
  }
  return s + "]";
}

void fail(const std::string& where, const std::string& what) { throw DesignError(where + ": " + what); }

void require_finite(const std::string& where, const std::string& name, const Matrix& M) {
  for (Eigen::Index i = 0; i < M.rows(); ++i)
    for (Eigen::Index j = 0; j < M.cols(); ++j)
      if (!std::isfinite(M(i, j)))
        fail(where, name + " must be finite, got " + name + "(" + std::to_string(i) + "," +
                        std::to_string(j) + ") = " + text::general(M(i, j)));
}

void require_shape(const std::string& where, const std::string& name, const Matrix& M,
                   Eigen::Index rows, Eigen::Index cols) {
  if (M.rows() != rows || M.cols() != cols)
    fail(where, name + " must be " + std::to_string(rows) + "x" + std::to_string(cols) +
                    ", got " + shape(M));
}

void require_square(const std::string& where, const std::string& name, const Matrix& M) {
  if (M.rows() != M.cols() || M.size() == 0)
    fail(where, name + " must be square and non-empty, got " + shape(M));
}

bool is_psd(const Matrix& M) { return !(min_sym_eigenvalue(M) < -kSymRtol * scale(M)); }

void require_psd(const std::string& where, const std::string& name, const Matrix& M) {
  require_symmetric(where, name, M);
  if (!is_psd(M)) {
    const double lmin = min_sym_eigenvalue(M);
    fail(where, name + " must be positive semidefinite, got smallest eigenvalue " + text::general(lmin) +
                    " (" + name + " = " + format(M) + ")");
  }
}

void require_pd(const std::string& where, const std::string& name, const Matrix& M) {
  require_symmetric(where, name, M);
  const double lmin = min_sym_eigenvalue(M);
  if (!(lmin > kSymRtol * scale(M)))
    fail(where, name + " must be symmetric positive definite, got smallest eigenvalue " +
                    text::general(lmin) + " (" + name + " = " + format(M) + ")");
}

}  // namespace adrc::design::detail
