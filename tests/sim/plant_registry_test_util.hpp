// Shared by the plant-registry tests (test_plant_*.cpp): builtins with
// parameters changed, the builtins' default parameters for the closed forms
// the tests write out, and the DC-motor and cart-pendulum designs the closed
// loops and the size errors run under.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "adrc/design/design.hpp"
#include "adrc/sim/plant_registry.hpp"

namespace adrc::sim_test {

inline constexpr double kPi = 3.14159265358979323846;

// The choice parameter's index of `choice`, from its declaration.
inline double choice_index(const sim::PlantInfo& info, const std::string& name, const std::string& choice) {
  const sim::Parameter& p = info.parameter(name);
  const auto it = std::find(p.choices.begin(), p.choices.end(), choice);
  EXPECT_NE(it, p.choices.end()) << name << " has no choice " << choice;
  return static_cast<double>(it - p.choices.begin());
}

// A builtin with some parameters changed, prepared.
inline sim::PlantSpec builtin_with(const std::string& name, const std::vector<std::pair<std::string, double>>& set) {
  sim::PlantSpec s = sim::builtin_plant(name);
  for (const auto& [k, v] : set) s.values.set(k, v);
  if (s.plant().prepare) s.plant().prepare(s.values);
  return s;
}

// The cart-pendulum's parameters.
struct CartParams {
  double M = 0.5, m = 0.2, l = 0.3, I = 6e-3, b = 0.1, c = 1e-3, g = 9.81;  // the header's defaults
};

// The DC motor's parameters.
struct MotorParams {
  double J = 5e-5, b = 1e-5, k_t = 0.05, k_e = 0.05, R = 2.0, T_c = 2e-3, omega_c = 0;  // the header's defaults
};

inline design::Design motor_design(double g22, bool sampled) {
  // The analytic model A = [[0, 1], [0, -25.2]], B_u = [0; 500]. Q = diag(10,
  // 0.01), R = 1: the CARE in closed form gives K = [3.162, 0.1083], closed
  // loop s^2 + 79.4 s + 1581 (omega_n = 39.8 rad/s, zeta = 1.0). ESO
  // bandwidth 200 rad/s (3 poles; 0.2 rad per sample at Ts = 1 ms).
  const sim::PlantSpec p = sim::builtin_plant("dc_motor");
  design::DesignSpec s;
  s.plant = p.plant().design_model(p.values);
  s.Q = (design::Matrix(2, 2) << 10, 0, 0, 0.01).finished();
  s.R = design::Matrix::Constant(1, 1, 1);
  s.observer.bandwidth = 200;
  s.Gamma = (design::Matrix(2, 2) << 0, 0, 0, g22).finished();
  s.u_min = design::Vector::Constant(1, -24);
  s.u_max = design::Vector::Constant(1, 24);
  if (sampled) s.Ts = 1e-3;
  return design::design(s);
}

inline design::Design cart_design(double gamma, bool sampled) {
  // The analytic model at the upright rest, q = 2 extended states (B_f on the
  // p'' and phi'' channels) and r = 2 outputs, so n + q = 6 observer poles,
  // placed by the MIMO method (place.hpp): -40, -45, ..., -65 (distinct, well
  // above the LQ loop's -7 and -1.2 pairs); Q = diag(10, 1, 100, 1), R = 1;
  // Gamma = gamma I_4, |F| <= 20 N.
  const sim::PlantSpec p = sim::builtin_plant("cart_pendulum");
  design::DesignSpec s;
  s.plant = p.plant().design_model(p.values);
  s.Q = (design::Vector(4) << 10, 1, 100, 1).finished().asDiagonal();
  s.R = design::Matrix::Constant(1, 1, 1);
  design::ComplexVector poles(6);
  for (int i = 0; i < 6; ++i) poles(i) = -40.0 - 5.0 * i;
  s.observer.poles = poles;
  s.Gamma = gamma * design::Matrix::Identity(4, 4);
  s.u_min = design::Vector::Constant(1, -20);
  s.u_max = design::Vector::Constant(1, 20);
  if (sampled) s.Ts = 1e-3;
  return design::design(s);
}

}  // namespace adrc::sim_test
