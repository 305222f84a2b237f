#include "adrc/design/state_space.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "adrc/design/error.hpp"

namespace adrc::design {
namespace {

void expect_shape(const Matrix& M, Eigen::Index rows, Eigen::Index cols, const char* name) {
  if (M.rows() != rows || M.cols() != cols)
    throw DesignError(std::string("state space: ") + name + " is " + std::to_string(M.rows()) + " x " +
                      std::to_string(M.cols()) + ", expected " + std::to_string(rows) + " x " +
                      std::to_string(cols));
  if (!M.allFinite()) throw DesignError(std::string("state space: ") + name + " has a non-finite entry");
}

}  // namespace

void validate(const StateSpace& s) {
  const auto n = s.A.rows(), m = s.D.cols(), p = s.D.rows();
  expect_shape(s.A, n, n, "A");
  expect_shape(s.B, n, m, "B");
  expect_shape(s.C, p, n, "C");
  if (!s.D.allFinite()) throw DesignError("state space: D has a non-finite entry");
  if (!(s.Ts >= 0) || !std::isfinite(s.Ts))
    throw DesignError("state space: Ts = " + std::to_string(s.Ts) + ", expected 0 (continuous) or > 0");
}

StateSpace subsystem(const StateSpace& s, const std::vector<Eigen::Index>& rows,
                     const std::vector<Eigen::Index>& cols) {
  StateSpace out;
  out.A = s.A;
  out.Ts = s.Ts;
  out.B = s.B(Eigen::all, cols);
  out.C = s.C(rows, Eigen::all);
  out.D = s.D(rows, cols);
  return out;
}

StateSpace complement(const StateSpace& s) {
  StateSpace out = s;
  out.C = -s.C;
  out.D = Matrix::Identity(s.D.rows(), s.D.cols()) - s.D;
  return out;
}

StateSpace shifted(const StateSpace& s, double c) {
  StateSpace out = s;
  out.D += c * Matrix::Identity(s.D.rows(), s.D.cols());
  return out;
}

ComplexVector poles(const StateSpace& s) {
  if (s.A.rows() == 0) return ComplexVector();
  return Eigen::EigenSolver<Matrix>(s.A, false).eigenvalues();
}

bool is_stable(const StateSpace& s) { return is_stable(poles(s), s.discrete()); }

bool is_stable(const ComplexVector& p, bool discrete) {
  // A pole within 1e-10 of the boundary is a computed integrator (the IWP's
  // wheel-speed level at z = 1 - 4e-14): marginal, and its gramian singular.
  constexpr double tol = 1e-10;
  for (Eigen::Index i = 0; i < p.size(); ++i)
    if (discrete ? !(std::abs(p[i]) < 1 - tol) : !(p[i].real() < -tol * std::max(1.0, std::abs(p[i]))))
      return false;
  return true;
}

std::complex<double> s_equivalent(std::complex<double> pole, double Ts) {
  return Ts > 0 ? std::log(pole) / Ts : pole;
}

std::vector<std::complex<double>> frequency_features(const StateSpace& s) { return frequency_features(s, poles(s)); }

std::vector<std::complex<double>> frequency_features(const StateSpace& s, const ComplexVector& p) {
  std::vector<std::complex<double>> out;
  const double scale = s.A.size() ? s.A.cwiseAbs().colwise().sum().maxCoeff() : 0;  // ||A||_1
  const double tiny = 1e3 * std::numeric_limits<double>::epsilon() * scale;
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    // discrete: |z - 1| is the s-plane distance times Ts, to first order
    if (std::abs(s.discrete() ? p[i] - 1.0 : p[i]) <= tiny) continue;
    out.push_back(s_equivalent(p[i], s.Ts));
  }
  return out;
}

FrequencyResponse::FrequencyResponse(const StateSpace& sys) : sys_(sys) {
  validate(sys_);
  Dc_ = sys_.D.cast<std::complex<double>>();
  Ac_ = sys_.A.cast<std::complex<double>>();
  Bc_ = sys_.B.cast<std::complex<double>>();
  Cc_ = sys_.C.cast<std::complex<double>>();
  M_.resize(Ac_.rows(), Ac_.cols());
  X_.resize(Bc_.rows(), Bc_.cols());
  inv_pivot_.resize(Ac_.rows());
}

std::complex<double> FrequencyResponse::variable(double w) const {
  return sys_.discrete() ? std::polar(1.0, w * sys_.Ts) : std::complex<double>(0.0, w);
}

namespace {

// 1 / z by Smith's method (1962): two real divisions, no overflow of |z|^2;
// libgcc's __divdc3 (what 1.0 / z calls, for C99 Annex G's infinities) was
// an eighth of the loop analysis. z is finite and nonzero here.
inline std::complex<double> reciprocal(std::complex<double> z) {
  const double a = z.real(), b = z.imag();
  if (std::abs(a) >= std::abs(b)) {
    const double r = b / a, d = a + b * r;
    return {1.0 / d, -r / d};
  }
  const double r = a / b, d = a * r + b;
  return {r / d, -1.0 / d};
}

}  // namespace

template <class Out>
void FrequencyResponse::eval(double w, Out& G) const {
  using cd = std::complex<double>;
  const Eigen::Index n = sys_.order(), m = X_.cols();
  if (n == 0) return;
  M_ = -Ac_;
  M_.diagonal().array() += variable(w);
  X_ = Bc_;
  // P M = L U in place (column-major, M(i, j) = a[i + j n]), P applied to X
  // as the rows swap; the unit L below the diagonal, U on and above it.
  cd* a = M_.data();
  cd* x = X_.data();
  const auto cabs1 = [](cd z) { return std::abs(z.real()) + std::abs(z.imag()); };
  for (Eigen::Index k = 0; k < n; ++k) {
    Eigen::Index p = k;
    double best = cabs1(a[k + k * n]);
    for (Eigen::Index i = k + 1; i < n; ++i)
      if (cabs1(a[i + k * n]) > best) best = cabs1(a[i + k * n]), p = i;
    // A singular sI - A (s is a pole): a pivot column of exact zeros.
    if (!(best > 0)) {
      G.setConstant(std::numeric_limits<double>::infinity());
      return;
    }
    if (p != k) {
      for (Eigen::Index j = 0; j < n; ++j) std::swap(a[k + j * n], a[p + j * n]);
      for (Eigen::Index j = 0; j < m; ++j) std::swap(x[k + j * n], x[p + j * n]);
    }
    const cd r = reciprocal(a[k + k * n]);
    inv_pivot_[k] = r;
    for (Eigen::Index i = k + 1; i < n; ++i) a[i + k * n] *= r;
    for (Eigen::Index j = k + 1; j < n; ++j) {
      const cd u = a[k + j * n];
      for (Eigen::Index i = k + 1; i < n; ++i) a[i + j * n] -= a[i + k * n] * u;
    }
  }
  // X = U^{-1} L^{-1} P B, column by column.
  for (Eigen::Index j = 0; j < m; ++j) {
    cd* b = x + j * n;
    for (Eigen::Index k = 0; k < n; ++k) {
      const cd bk = b[k];
      for (Eigen::Index i = k + 1; i < n; ++i) b[i] -= bk * a[i + k * n];
    }
    for (Eigen::Index k = n - 1; k >= 0; --k) {
      const cd bk = b[k] *= inv_pivot_[k];
      for (Eigen::Index i = 0; i < k; ++i) b[i] -= bk * a[i + k * n];
    }
  }
  G.noalias() += Cc_ * X_;
}

ComplexMatrix FrequencyResponse::operator()(double w) const {
  ComplexMatrix G = Dc_;
  eval(w, G);
  return G;
}

void FrequencyResponse::evaluate(double w, ComplexMatrix& G) const {
  G = Dc_;
  eval(w, G);
}

std::complex<double> FrequencyResponse::scalar(double w) const {
  if (sys_.outputs() != 1 || sys_.inputs() != 1)
    throw DesignError("FrequencyResponse::scalar: the system is " + std::to_string(sys_.outputs()) + " x " +
                      std::to_string(sys_.inputs()) + ", expected 1 x 1");
  Eigen::Matrix<std::complex<double>, 1, 1> G = Dc_.topLeftCorner(1, 1);
  eval(w, G);
  return G(0, 0);
}

}  // namespace adrc::design
