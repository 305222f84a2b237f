// Initial guesses of theta from a first-order ARX fit of the estimation data,
// y_k = a y_{k-1} + b w_{k-1-d} + c (w = u - u(t0), a mean step h), for each
// delay d of 0..min(N/4, 200) samples; the best d gives Kp = b/(1 - a),
// Tp1 = -h / ln a and Td = d h. An integrating model fits the same to the
// output's slope. Second-order models start from that first-order guess
// (Tp1 + Tp2/2 = T, Td - Tp2/2: the half rule read backwards; Tw = T/(2 Zeta)).
// The multi-start varies Td by half a sample either side and, for two poles,
// the ratio Tp2/Tp1 or Zeta.
#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "internal.hpp"

namespace adrc::ident::detail {
namespace {

struct FirstOrder {
  double K = 1, T = 1, L = 0;
};

FirstOrder arx(const std::vector<Experiment>& data, const std::vector<std::vector<bool>>& masks, double h,
               bool slope) {
  std::size_t shortest = std::numeric_limits<std::size_t>::max();
  for (std::size_t i = 0; i < data.size(); ++i)
    if (!masks[i].empty()) shortest = std::min(shortest, data[i].t.size());
  const std::size_t dmax = std::min<std::size_t>(shortest / 4, 200);
  FirstOrder best;
  double best_cost = std::numeric_limits<double>::infinity();
  for (std::size_t d = 0; d <= dmax; ++d) {
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
    double yy = 0;
    for (std::size_t i = 0; i < data.size(); ++i) {
      const Experiment& e = data[i];
      if (masks[i].empty()) continue;
      std::vector<double> z(e.y.size());
      for (std::size_t k = 0; k < z.size(); ++k)
        z[k] = slope ? (k == 0 ? 0.0 : (e.y[k] - e.y[k - 1]) / (e.t[k] - e.t[k - 1])) : e.y[k] - e.y[0];
      for (std::size_t k = d + 2; k < z.size(); ++k) {
        if (!masks[i][k]) continue;
        const Eigen::Vector3d phi(z[k - 1], e.u[k - 1 - d] - e.u[0], 1.0);
        A.noalias() += phi * phi.transpose();
        rhs += phi * z[k];
        yy += z[k] * z[k];
      }
    }
    const Eigen::Vector3d th = A.ldlt().solve(rhs);
    const double cost = yy - th.dot(rhs);
    if (!th.allFinite() || !(cost < best_cost)) continue;
    best_cost = cost;
    const double a = th(0), b = th(1);
    FirstOrder f;
    if (a > 1e-9 && a < 1 - 1e-9) {
      f.T = -h / std::log(a);
      f.K = b / (1 - a);
    } else {
      f.T = 10 * h;
      f.K = b * 10;
    }
    if (!std::isfinite(f.K) || f.K == 0) f.K = 1;
    f.L = static_cast<double>(d) * h;
    best = f;
  }
  return best;
}

}  // namespace

std::vector<std::vector<double>> initial_guesses(const std::vector<Experiment>& data,
                                                 const std::vector<std::vector<bool>>& masks, const ModelSpec& m,
                                                 double h, bool multi_start) {
  if (m.kind == ModelSpec::Kind::chain) {
    std::vector<double> theta(model_parameters(m).size(), 0.0);
    theta[0] = 1;
    return {theta};
  }
  const FirstOrder f = arx(data, masks, h, m.integrating);
  std::vector<double> delays{f.L + 0.5 * h};
  if (multi_start) {
    delays.push_back(f.L);
    delays.push_back(f.L + h);
    if (f.L > 2 * h) {
      delays.push_back(0.5 * f.L);
      delays.push_back(1.5 * f.L);
    }
  }
  if (!m.delay) delays = {0.0};
  std::vector<std::vector<double>> shapes;  // the time constants, without K, Td, Tz
  if (m.order == 1 || m.integrating) {
    shapes.push_back({f.T});
  } else if (m.underdamped) {
    for (const double zeta : multi_start ? std::vector<double>{0.7, 0.3} : std::vector<double>{0.7})
      shapes.push_back({f.T / (2 * zeta), zeta});
  } else {
    for (const double r : multi_start ? std::vector<double>{0.25, 0.05} : std::vector<double>{0.25}) {
      const double T2 = r * f.T;
      shapes.push_back({std::max(f.T - T2 / 2, T2), T2});
    }
  }
  std::vector<std::vector<double>> out;
  for (const auto& shape : shapes)
    for (const double L : delays) {
      std::vector<double> theta{f.K};
      theta.insert(theta.end(), shape.begin(), shape.end());
      const double lag = (m.order == 2 && !m.underdamped) ? shape[1] / 2 : 0.0;
      if (m.delay) theta.push_back(std::max(0.0, L - lag));
      if (m.zero) theta.push_back(0.0);
      out.push_back(theta);
    }
  return out;
}

std::vector<double> initial_eta(const Experiment& e, const ModelSpec& m) {
  if (m.kind == ModelSpec::Kind::process) return {e.y.front()};
  std::vector<double> eta(experiment_parameters(m).size(), 0.0);
  eta[0] = e.y.front();
  return eta;
}

}  // namespace adrc::ident::detail
