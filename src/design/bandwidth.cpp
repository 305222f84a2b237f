// Gao's bandwidth parameterization as gains and as LQ weights (design/bandwidth.hpp).
#include "adrc/design/bandwidth.hpp"

#include <cmath>
#include <string>

#include "adrc/design/error.hpp"
#include "adrc/design/text.hpp"

namespace adrc::design {
namespace {

void check(int n, double b0, double omega_c) {
  if (n < 1 || n > 20) throw DesignError("bandwidth: the order n must be 1..20, got " + std::to_string(n));
  if (!std::isfinite(b0) || b0 == 0) throw DesignError("bandwidth: b0 must be finite and nonzero, got " + text::precise(b0));
  if (!std::isfinite(omega_c) || !(omega_c > 0))
    throw DesignError("bandwidth: omega_c must be finite and > 0, got " + text::precise(omega_c));
}

double binomial(int n, int k) {
  double c = 1;
  for (int i = 1; i <= k; ++i) c = c * (n - k + i) / i;
  return c;
}

}  // namespace

BandwidthWeights bandwidth_weights(int n, double b0, double omega_c) {
  check(n, b0, omega_c);
  BandwidthWeights w{Matrix::Zero(n, n), Matrix::Identity(1, 1)};
  for (int i = 0; i < n; ++i) w.Q(i, i) = binomial(n, i) * std::pow(omega_c, 2 * (n - i)) / (b0 * b0);
  return w;
}

Matrix bandwidth_gains(int n, double b0, double omega_c) {
  check(n, b0, omega_c);
  Matrix K(1, n);
  for (int i = 0; i < n; ++i) K(0, i) = binomial(n, i) * std::pow(omega_c, n - i) / b0;
  return K;
}

PlantModel integrator_chain(int n, double b0) {
  check(n, b0, 1.0);
  PlantModel p;
  p.A = Matrix::Zero(n, n);
  for (int i = 0; i + 1 < n; ++i) p.A(i, i + 1) = 1;
  p.Bu = Matrix::Zero(n, 1);
  p.Bu(n - 1, 0) = b0;
  p.Bf = Matrix::Zero(n, 1);
  p.Bf(n - 1, 0) = 1;
  p.C = Matrix::Zero(1, n);
  p.C(0, 0) = 1;
  return p;
}

}  // namespace adrc::design
