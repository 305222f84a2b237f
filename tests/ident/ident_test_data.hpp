// Test data for the identification tests, simulated independently of the
// model's simulator (ident/model_sim.hpp): classical RK4 with 400 sub-steps
// between consecutive events (samples and the delayed input's switches).
#pragma once

#include <Eigen/Dense>

#include <algorithm>
#include <random>
#include <vector>

#include "adrc/ident/data.hpp"

namespace adrc::ident::testing {

inline Experiment experiment(const std::vector<double>& t, const std::vector<double>& u, const std::vector<double>& y,
                             const char* name = "test.csv") {
  Experiment e;
  e.name = e.source = name;
  e.input_name = "u";
  e.output_name = "y";
  e.t = t;
  e.u = u;
  e.y = y;
  for (std::size_t k = 0; k < t.size(); ++k) e.line.push_back(static_cast<int>(k) + 2);
  return e;
}

// y = C x at the samples, x' = A x + B u(t - L), u held from each sample
// (u(t0) before t0), x(t0) = x0.
inline std::vector<double> rk4_response(const Eigen::MatrixXd& A, const Eigen::VectorXd& B, const Eigen::RowVectorXd& C,
                                        double L, const std::vector<double>& t, const std::vector<double>& u,
                                        Eigen::VectorXd x) {
  std::vector<double> events(t.begin(), t.end());
  for (const double s : t) events.push_back(s + L);
  std::sort(events.begin(), events.end());
  const auto input = [&](double time) {  // the held input at time - L, from the right
    const double s = time - L;
    std::size_t j = 0;
    while (j + 1 < t.size() && t[j + 1] <= s) ++j;
    return u[j];
  };
  std::vector<double> y{C * x};
  std::size_t next = 1;
  double now = t.front();
  for (const double ev : events) {
    if (ev <= now) continue;
    const double v = input(0.5 * (now + std::min(ev, t.back())));
    const double end = std::min(ev, t.back());
    const double hs = (end - now) / 400;
    for (int i = 0; i < 400; ++i) {
      const Eigen::VectorXd k1 = A * x + B * v, k2 = A * (x + 0.5 * hs * k1) + B * v,
                            k3 = A * (x + 0.5 * hs * k2) + B * v, k4 = A * (x + hs * k3) + B * v;
      x += hs / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    now = end;
    while (next < t.size() && t[next] <= now + 1e-13 * std::abs(now)) {
      y.push_back(C * x);
      ++next;
    }
    if (now >= t.back()) break;
  }
  return y;
}

// Sample times from 0 with step h, jittered by up to +-jitter of h (seeded).
inline std::vector<double> times(int N, double h, double jitter, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> j(-jitter, jitter);
  std::vector<double> t;
  double now = 0;
  for (int k = 0; k < N; ++k) {
    t.push_back(now);
    now += h * (1 + j(rng));
  }
  return t;
}

// A random binary input between lo and hi, held 8..30 samples (seeded).
inline std::vector<double> binary_input(int N, double lo, double hi, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> hold(8, 30);
  std::vector<double> u;
  double level = lo;
  while (static_cast<int>(u.size()) < N) {
    const int n = hold(rng);
    for (int i = 0; i < n && static_cast<int>(u.size()) < N; ++i) u.push_back(level);
    level = level == lo ? hi : lo;
  }
  return u;
}

inline void add_noise(std::vector<double>& y, double std, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0, std);
  for (double& v : y) v += n(rng);
}

}  // namespace adrc::ident::testing
