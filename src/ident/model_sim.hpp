// The models of ident/model.hpp simulated on a measured, possibly
// non-uniform time grid, templated on the scalar (double, or Ceres' Jet for
// the exact Jacobian). The input is held between samples (zero-order hold,
// procest's InterSample 'zoh'), u(t) = u(t0) before t0; the dead time Td
// delays it, so the held input switches at t_j + Td, inside a sample
// interval. Each stretch between two events (a sample or a switch) is
// propagated exactly: x <- e^{A tau} x + (int_0^tau e^{A s} ds B) v, both
// from one exponential of [[A, B], [0, 0]] tau (Van Loan; Taylor series with
// scaling and squaring, to 1e-16). The output at the samples is continuous
// in Td and smooth except where a switch crosses a sample. Stretches of one
// length (to 1e-10 of the mean step) share their exponential.
#pragma once

#include <Eigen/Dense>
#include <ceres/jet.h>

#include <cmath>
#include <vector>

#include "adrc/ident/model.hpp"

namespace adrc::ident::detail {

inline double scalar(double v) { return v; }
template <int N>
double scalar(const ceres::Jet<double, N>& v) { return v.a; }
inline bool same(double a, double b, double tol) { return std::abs(a - b) <= tol; }
template <int N>
bool same(const ceres::Jet<double, N>& a, const ceres::Jet<double, N>& b, double tol) {
  return std::abs(a.a - b.a) <= tol && a.v == b.v;
}

constexpr int kMaxStates = 8;
template <class T>
using Mat = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxStates + 1, kMaxStates + 1>;
template <class T>
using Vec = Eigen::Matrix<T, Eigen::Dynamic, 1, 0, kMaxStates + 1, 1>;

template <class T>
struct Lti {
  Mat<T> A, B, C;  // n x n, n x 1, 1 x n
  T delay = T(0);
};

// theta in model_parameters' order.
template <class T>
Lti<T> build(const ModelSpec& m, const T* p) {
  Lti<T> s;
  if (m.kind == ModelSpec::Kind::chain) {
    const int n = m.order;
    s.A = Mat<T>::Zero(n, n);
    for (int i = 0; i + 1 < n; ++i) s.A(i, i + 1) = T(1);
    if (m.estimate_poles)
      for (int i = 0; i < n; ++i) s.A(n - 1, i) = -p[1 + i];
    else if (m.known_poles.size() == n) {
      // s^n + a_{n-1} s^{n-1} + ... + a_0 = prod (s - p_i)
      Eigen::VectorXcd c = Eigen::VectorXcd::Zero(n + 1);
      c(0) = 1;  // c(k): coefficient of s^k, built up
      for (int i = 0; i < n; ++i) {
        Eigen::VectorXcd next = Eigen::VectorXcd::Zero(n + 1);
        for (int k = 0; k <= i; ++k) {
          next(k + 1) += c(k);
          next(k) -= m.known_poles(i) * c(k);
        }
        c = next;
      }
      for (int i = 0; i < n; ++i) s.A(n - 1, i) = T(-c(i).real());
    }
    s.B = Mat<T>::Zero(n, 1);
    s.B(n - 1, 0) = T(1);  // the input is b0 u + f0
    s.C = Mat<T>::Zero(1, n);
    s.C(0, 0) = T(1);
    return s;
  }
  const T K = p[0];
  int k = 1;
  if (m.order == 1 && !m.integrating) {
    const T T1 = p[k++];
    s.A = Mat<T>::Constant(1, 1, -T(1) / T1);
    s.B = Mat<T>::Constant(1, 1, K / T1);
    s.C = Mat<T>::Constant(1, 1, T(1));
  } else {
    T a2, a1, a0 = T(1);  // denominator a2 s^2 + a1 s + a0
    if (m.integrating) {
      a2 = p[k++];
      a1 = T(1);
      a0 = T(0);
    } else if (m.underdamped) {
      const T Tw = p[k++], zeta = p[k++];
      a2 = Tw * Tw;
      a1 = T(2) * zeta * Tw;
    } else {
      const T T1 = p[k++], T2 = p[k++];
      a2 = T1 * T2;
      a1 = T1 + T2;
    }
    s.A = Mat<T>::Zero(2, 2);
    s.A(0, 1) = T(1);
    s.A(1, 0) = -a0 / a2;
    s.A(1, 1) = -a1 / a2;
    s.B = Mat<T>::Zero(2, 1);
    s.B(1, 0) = K / a2;
    s.C = Mat<T>::Zero(1, 2);
    s.C(0, 0) = T(1);
  }
  if (m.delay) s.delay = p[k++];
  if (m.zero) s.C(0, 1) = p[k++];
  return s;
}

// e^M by a Taylor series of degree 12 on M / 2^s, ||M / 2^s||_inf <= 1/4
// (truncation below 2.4e-16), squared s times.
template <class T>
Mat<T> expm(const Mat<T>& M) {
  double norm = 0;
  for (int i = 0; i < M.rows(); ++i) {
    double row = 0;
    for (int j = 0; j < M.cols(); ++j) row += std::abs(scalar(M(i, j)));
    norm = std::max(norm, row);
  }
  int squarings = 0;
  if (norm > 0.25) squarings = static_cast<int>(std::ceil(std::log2(norm / 0.25)));
  const Mat<T> X = M * T(std::ldexp(1.0, -squarings));
  Mat<T> E = Mat<T>::Identity(M.rows(), M.cols()), term = E;
  for (int k = 1; k <= 12; ++k) {
    term = (term * X) / T(k);
    E += term;
  }
  for (int i = 0; i < squarings; ++i) E = (E * E).eval();
  return E;
}

// y at every sample of (t, u); theta and eta in model_parameters' and
// experiment_parameters' order.
template <class T>
void simulate(const ModelSpec& m, const T* theta, const T* eta, const std::vector<double>& t,
              const std::vector<double>& u, T* yhat) {
  const Lti<T> s = build(m, theta);
  const int n = static_cast<int>(s.A.rows());
  const std::size_t N = t.size();
  const bool chain = m.kind == ModelSpec::Kind::chain;
  const auto w = [&](std::size_t k) { return chain ? theta[0] * u[k] + eta[n] : T(u[k] - u[0]); };
  Vec<T> x = Vec<T>::Zero(n);
  T offset = T(0);
  if (chain) {
    for (int i = 0; i < n; ++i) x(i) = eta[i];
  } else {
    offset = eta[0];
  }
  Mat<T> M = Mat<T>::Zero(n + 1, n + 1);
  const double tol = N > 1 ? 1e-10 * (t[N - 1] - t[0]) / static_cast<double>(N - 1) : 0.0;
  // The propagation on plain arrays: Eigen's fixed-capacity temporaries of
  // Jets would zero 81 of them per operation.
  struct Step {
    T tau;
    std::vector<T> Phi, Gamma;  // n x n row-major, n
  };
  std::vector<Step> cache;  // the last few lengths
  std::size_t next = 0;
  std::vector<T> xs(static_cast<std::size_t>(n)), tmp(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) xs[static_cast<std::size_t>(i)] = x(i);
  const auto advance = [&](const T& tau, const T& v) {
    const Step* hit = nullptr;
    for (const Step& c : cache)
      if (same(c.tau, tau, tol)) {
        hit = &c;
        break;
      }
    if (hit == nullptr) {
      M.topLeftCorner(n, n) = s.A * tau;
      M.topRightCorner(n, 1) = s.B * tau;
      const Mat<T> E = expm(M);
      Step st{tau, {}, {}};
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) st.Phi.push_back(E(i, j));
        st.Gamma.push_back(E(i, n));
      }
      if (cache.size() < 4) {
        cache.push_back(std::move(st));
        hit = &cache.back();
      } else {
        cache[next] = std::move(st);
        hit = &cache[next];
        next = (next + 1) % 4;
      }
    }
    const std::size_t nn = static_cast<std::size_t>(n);
    if (nn == 1) {
      xs[0] = hit->Phi[0] * xs[0] + hit->Gamma[0] * v;
      return;
    }
    for (std::size_t i = 0; i < nn; ++i) {
      T acc = hit->Gamma[i] * v;
      for (std::size_t j = 0; j < nn; ++j) acc += hit->Phi[i * nn + j] * xs[j];
      tmp[i] = acc;
    }
    xs.swap(tmp);
  };
  std::vector<T> c(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) c[static_cast<std::size_t>(i)] = s.C(0, i);
  const auto output = [&]() {
    T acc = offset;
    for (std::size_t i = 0; i < c.size(); ++i) acc += c[i] * xs[i];
    return acc;
  };

  yhat[0] = output();
  const T L = s.delay;
  T now = T(t[0]);
  T v = w(0);
  std::size_t j = 1;  // the next switch of the held input, at t[j] + L
  while (j < N && scalar(L) + t[j] <= t[0]) v = w(j++);
  for (std::size_t k = 1; k < N; ++k) {
    while (j < N && scalar(L) + t[j] < t[k]) {
      const T sw = T(t[j]) + L;
      advance(sw - now, v);
      now = sw;
      v = w(j++);
    }
    advance(T(t[k]) - now, v);
    now = T(t[k]);
    yhat[k] = output();
  }
}

}  // namespace adrc::ident::detail
