// The builtins' dynamics f against the equations of each plant file's
// header comment written out independently: an Eigen mass-matrix solve,
// closed-form responses, and conserved energy and momentum integrated by an
// RK4 of this file. Each test names its tolerance and why.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "adrc/sim/plant_registry.hpp"
#include "plant_registry_test_util.hpp"

namespace {

using namespace adrc;
using sim_test::builtin_with;
using sim_test::CartParams;
using sim_test::kPi;
using sim_test::MotorParams;

std::vector<double> eval_f(const sim::PlantSpec& s, const std::vector<double>& x, const std::vector<double>& u,
                           const std::vector<double>& d, double t = 0) {
  std::vector<double> dx(s.plant().n(), std::numeric_limits<double>::quiet_NaN());
  s.plant().f(s.values, t, x.data(), u.data(), d.data(), dx.data());
  return dx;
}

// ---------------------------------------------------------------- dynamics

TEST(PlantDynamics, DcMotorMatchesItsEquationAtRandomPoints) {
  // J omega' = k_t (u - k_e omega)/R - b omega - T_c s(omega) + tau_d, written
  // out here; the same IEEE operations in a possibly different order: the
  // difference is a few ulp of the largest term, 1e-14 relative to the sum of
  // the terms' magnitudes (over J).
  std::mt19937 rng(20220611);
  std::uniform_real_distribution<double> xs(-5, 5), us(-12, 12), ds(-0.01, 0.01);
  for (const double omega_c : {0.0, 0.5}) {
    MotorParams q;
    q.omega_c = omega_c;
    const sim::PlantSpec s = builtin_with("dc_motor", {{"omega_c", omega_c}});
    for (int k = 0; k < 200; ++k) {
      const double theta = xs(rng), u = us(rng), d = ds(rng);
      const double omega = k == 0 ? 0.0 : xs(rng);  // sign(0) = 0 once
      const double fr =
          omega_c > 0 ? q.T_c * std::tanh(omega / omega_c) : (omega > 0 ? q.T_c : omega < 0 ? -q.T_c : 0.0);
      const double terms[] = {q.k_t * u / q.R, q.k_t * q.k_e * omega / q.R, q.b * omega, fr, d};
      const double ref = (terms[0] - terms[1] - terms[2] - terms[3] + terms[4]) / q.J;
      double mag = 0;
      for (double t : terms) mag += std::abs(t);
      const std::vector<double> dx = eval_f(s, {theta, omega}, {u}, {d});
      EXPECT_EQ(dx[0], omega);
      EXPECT_NEAR(dx[1], ref, 1e-14 * mag / q.J) << "omega_c = " << omega_c << ", omega = " << omega;
      double y = 0;
      const double x[2] = {theta, omega};
      s.plant().h(s.values, x, &y);
      EXPECT_EQ(y, theta);
    }
  }
}

// Classical RK4 of dx = f(t, x) from x over [0, T] in steps of h.
using Rhs = std::function<void(double, const std::vector<double>&, std::vector<double>&)>;
std::vector<double> rk4(const Rhs& f, std::vector<double> x, double T, double h,
                        const std::function<void(double, const std::vector<double>&)>& each = nullptr) {
  const std::size_t n = x.size();
  std::vector<double> k1(n), k2(n), k3(n), k4(n), tmp(n);
  const long steps = std::lround(T / h);
  for (long s = 0; s < steps; ++s) {
    const double t = s * h;
    f(t, x, k1);
    for (std::size_t i = 0; i < n; ++i) tmp[i] = x[i] + 0.5 * h * k1[i];
    f(t + 0.5 * h, tmp, k2);
    for (std::size_t i = 0; i < n; ++i) tmp[i] = x[i] + 0.5 * h * k2[i];
    f(t + 0.5 * h, tmp, k3);
    for (std::size_t i = 0; i < n; ++i) tmp[i] = x[i] + h * k3[i];
    f(t + h, tmp, k4);
    for (std::size_t i = 0; i < n; ++i) x[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    if (each) each(t + h, x);
  }
  return x;
}

TEST(PlantDynamics, DcMotorOpenLoopStepIsFirstOrder) {
  // T_c = 0, u = 6 V, tau_d = 0 from rest: omega' = -a omega + beta u with
  // a = (b + k_t k_e/R)/J = 25.2 1/s, beta = k_t/(R J) = 500, so
  //   omega(t) = w (1 - e^{-a t}),  theta(t) = w (t - (1 - e^{-a t})/a),  w = beta u / a.
  // info.f integrated by this file's RK4 at h = 1e-4 for 0.5 s (12.6 time
  // constants): RK4's global error for this linear mode is ~ t a (a h)^4 / 120
  // ~ 4e-12 relative, rounding over 5000 steps ~ 1e-12. 1e-9 relative.
  const MotorParams q;
  const sim::PlantSpec s = builtin_with("dc_motor", {{"T_c", 0.0}});
  const double u = 6, a = (q.b + q.k_t * q.k_e / q.R) / q.J, beta = q.k_t / (q.R * q.J), w = beta * u / a;
  const Rhs f = [&](double t, const std::vector<double>& x, std::vector<double>& dx) {
    const double uu = u, dd = 0;
    s.plant().f(s.values, t, x.data(), &uu, &dd, dx.data());
  };
  double worst = 0;
  const std::vector<double> x = rk4(f, {0, 0}, 0.5, 1e-4, [&](double t, const std::vector<double>& xs) {
    const double om = w * (1 - std::exp(-a * t));
    worst = std::max(worst, std::abs(xs[1] - om) / w);
  });
  EXPECT_LT(worst, 1e-9);
  const double T = 0.5, theta = w * (T - (1 - std::exp(-a * T)) / a);
  EXPECT_NEAR(x[0], theta, 1e-9 * theta);
  EXPECT_NEAR(x[1], w * (1 - std::exp(-a * T)), 1e-9 * w);
}

// The cart-pendulum's accelerations from the mass matrix of the header
// comment, by an Eigen 2x2 LU solve:
//   [M+m, m l cos phi; m l cos phi, I + m l^2] [p''; phi'']
//     = [F + d - b p' + m l sin(phi) phi'^2;  m g l sin(phi) - c phi'].
Eigen::Vector2d cart_accelerations(const CartParams& q, const double (&x)[4], double F, double d) {
  const double s = std::sin(x[2]), c = std::cos(x[2]);
  Eigen::Matrix2d Mass;
  Mass << q.M + q.m, q.m * q.l * c, q.m * q.l * c, q.I + q.m * q.l * q.l;
  const Eigen::Vector2d rhs(F + d - q.b * x[1] + q.m * q.l * s * x[3] * x[3], q.m * q.g * q.l * s - q.c * x[3]);
  return Mass.partialPivLu().solve(rhs);
}

TEST(PlantDynamics, CartPendulumMatchesMassMatrixSolve) {
  // Cramer's rule (the plant) against a pivoted LU (here): both backward
  // stable, so they agree to ~ cond(Mass) eps |acc|; cond <= ~40 for these
  // parameters (det is smallest upright, 0.0132, against entries ~ 0.7).
  // 1e-12 relative to max(1, |acc|) leaves a factor > 100.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(-2, 2), ang(-kPi, kPi), rate(-6, 6), force(-5, 5);
  for (const bool other : {false, true}) {
    CartParams q;
    std::vector<std::pair<std::string, double>> set;
    if (other) {
      q = {1.2, 0.35, 0.5, 0.01, 0.3, 0.02, 9.7};
      set = {{"M", q.M}, {"m", q.m}, {"l", q.l}, {"I", q.I}, {"b", q.b}, {"c", q.c}, {"g", q.g}};
    }
    const sim::PlantSpec s = builtin_with("cart_pendulum", set);
    for (int k = 0; k < 300; ++k) {
      const double x[4] = {pos(rng), rate(rng), ang(rng), rate(rng)};
      const double F = force(rng), d = force(rng);
      const Eigen::Vector2d acc = cart_accelerations(q, x, F, d);
      const std::vector<double> dx = eval_f(s, {x[0], x[1], x[2], x[3]}, {F}, {d});
      const double tol = 1e-12 * std::max(1.0, acc.cwiseAbs().maxCoeff());
      EXPECT_EQ(dx[0], x[1]);
      EXPECT_EQ(dx[2], x[3]);
      EXPECT_NEAR(dx[1], acc(0), tol) << "phi = " << x[2];
      EXPECT_NEAR(dx[3], acc(1), tol) << "phi = " << x[2];
      double y[2];
      s.plant().h(s.values, x, y);
      EXPECT_EQ(y[0], x[0]);
      EXPECT_EQ(y[1], x[2]);
    }
  }
}

TEST(PlantDynamics, CartPendulumConservesEnergyAndMomentumWithoutFriction) {
  // b = c = 0, F = d = 0: the Lagrangian of the header's equations conserves
  //   E = (M+m) p'^2/2 + m l cos(phi) p' phi' + (I + m l^2) phi'^2/2 + m g l cos(phi)
  // and, p being cyclic, the horizontal momentum P = (M+m) p' + m l cos(phi) phi'.
  // From phi = 0.3 rad (tipping, p' = 0.2 m/s) the pendulum falls through the
  // bottom and swings back (|phi'| up to 11 rad/s). This file's RK4 at
  // h = 1e-4 over 2 s: RK4 is not conservative, its drift is O(h^4), here
  // ~ (11 h)^4 ~ 1.5e-12 relative per unit time; observed 4e-14 of m g l
  // (0.59 J) and 2e-14 kg m/s, at the level of rounding. Tolerance 1e-10 of
  // m g l and of (M+m) * 1 m/s; a wrong sign or factor in f drifts at O(1).
  CartParams q;
  q.b = 0;
  q.c = 0;
  const sim::PlantSpec s = builtin_with("cart_pendulum", {{"b", 0.0}, {"c", 0.0}});
  const auto energy = [&](const std::vector<double>& x) {
    return 0.5 * (q.M + q.m) * x[1] * x[1] + q.m * q.l * std::cos(x[2]) * x[1] * x[3] +
           0.5 * (q.I + q.m * q.l * q.l) * x[3] * x[3] + q.m * q.g * q.l * std::cos(x[2]);
  };
  const auto momentum = [&](const std::vector<double>& x) {
    return (q.M + q.m) * x[1] + q.m * q.l * std::cos(x[2]) * x[3];
  };
  const Rhs f = [&](double t, const std::vector<double>& x, std::vector<double>& dx) {
    const double u = 0, d = 0;
    s.plant().f(s.values, t, x.data(), &u, &d, dx.data());
  };
  const std::vector<double> x0 = {0, 0.2, 0.3, 0};
  const double E0 = energy(x0), P0 = momentum(x0);
  double dE = 0, dP = 0, max_rate = 0, max_phi = 0;
  rk4(f, x0, 2.0, 1e-4, [&](double, const std::vector<double>& x) {
    dE = std::max(dE, std::abs(energy(x) - E0));
    dP = std::max(dP, std::abs(momentum(x) - P0));
    max_rate = std::max(max_rate, std::abs(x[3]));
    max_phi = std::max(max_phi, std::abs(x[2]));
  });
  EXPECT_GT(max_phi, kPi);  // it did swing through the bottom: the whole nonlinear range was used
  EXPECT_LT(max_rate, 20.0);
  EXPECT_LT(dE, 1e-10 * q.m * q.g * q.l) << "E0 = " << E0;
  EXPECT_LT(dP, 1e-10 * (q.M + q.m)) << "P0 = " << P0;
}

}  // namespace
