#include "adrc/design/state_space.hpp"

#include <Eigen/Eigenvalues>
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

bool is_stable(const StateSpace& s) {
  const ComplexVector p = poles(s);
  for (Eigen::Index i = 0; i < p.size(); ++i)
    if (s.discrete() ? !(std::abs(p[i]) < 1) : !(p[i].real() < 0)) return false;
  return true;
}

std::complex<double> s_equivalent(std::complex<double> pole, double Ts) {
  return Ts > 0 ? std::log(pole) / Ts : pole;
}

FrequencyResponse::FrequencyResponse(const StateSpace& sys) : sys_(sys) {
  validate(sys_);
  if (sys_.order() == 0) return;
  const Eigen::HessenbergDecomposition<Matrix> hd(sys_.A);
  const Matrix Q = hd.matrixQ();
  H_ = hd.matrixH();
  QtB_ = Q.transpose() * sys_.B;
  CQ_ = sys_.C * Q;
}

std::complex<double> FrequencyResponse::variable(double w) const {
  return sys_.discrete() ? std::polar(1.0, w * sys_.Ts) : std::complex<double>(0.0, w);
}

// (sI - H) X = Q'B by Gaussian elimination with partial pivoting: H is upper
// Hessenberg, so column k has one entry below the diagonal and each pivot
// choice is between rows k and k+1.
ComplexMatrix FrequencyResponse::operator()(double w) const {
  const auto n = sys_.order();
  ComplexMatrix G = sys_.D.cast<std::complex<double>>();
  if (n == 0) return G;
  const std::complex<double> s = variable(w);
  ComplexMatrix M = (-H_).cast<std::complex<double>>();
  M.diagonal().array() += s;
  ComplexMatrix X = QtB_.cast<std::complex<double>>();
  for (Eigen::Index k = 0; k + 1 < n; ++k) {
    if (std::abs(M(k + 1, k)) > std::abs(M(k, k))) {
      M.row(k).tail(n - k).swap(M.row(k + 1).tail(n - k));
      X.row(k).swap(X.row(k + 1));
    }
    if (M(k, k) == 0.0) continue;  // the whole column is zero: singular, caught below
    const std::complex<double> f = M(k + 1, k) / M(k, k);
    M.row(k + 1).tail(n - k - 1) -= f * M.row(k).tail(n - k - 1);
    X.row(k + 1) -= f * X.row(k);
  }
  for (Eigen::Index k = n - 1; k >= 0; --k) {
    if (M(k, k) == 0.0) {
      G.setConstant(std::numeric_limits<double>::infinity());
      return G;
    }
    for (Eigen::Index j = k + 1; j < n; ++j) X.row(k) -= M(k, j) * X.row(j);
    X.row(k) /= M(k, k);
  }
  G.noalias() += CQ_.cast<std::complex<double>>() * X;
  return G;
}

}  // namespace adrc::design
