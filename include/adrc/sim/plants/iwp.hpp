// The inertia wheel pendulum of Kang, Paek & Rim (2022), section 3, as a
// nonlinear 2-DOF plant with its actuator chain (Fig. 4), in the plant concept
// of adrc/sim/plant.hpp. Derivation and modelling choices: docs/iwp_model.md.
//
// Mechanics (theta body tilt from upright, omega wheel speed relative to the body):
//   J theta'' + I_w omega' = M g sin(theta) - C_b theta' + tau_d       M = m_b l_b + m_w l
//   I_w (theta'' + omega') = T_m - C_w omega                            J = I_b + I_w + m_w l^2
// solved with J0 = J - I_w = I_b + m_w l^2 (det of the mass matrix = I_w J0):
//   theta'' = (r1 - r2) / J0,   omega' = (J r2 - I_w r1) / (I_w J0),
//   r1 = M g sin(theta) - C_b theta' + tau_d,   r2 = T_m - C_w omega.
//
// Actuator (the ADRC's u is the commanded wheel acceleration):
//   ideal:      omega' = u exactly (then theta'' = (r1 - I_w u) / J, eq. 20).
//   pi2_motor:  omega_ref' = u; the PI^2 speed controller of eq. (24),
//               i* = k_p e + k_i z1 + k_ii z2, e = omega_ref - omega, z1' = e, z2' = z1,
//               commands the current of a current-controlled DC motor, T_m = k_t i*.
//
// State x = [theta, theta', omega, omega_ref, z1, z2]; u = [wheel acceleration
// command, rad/s^2]; d = [tau_d, N m, on the body]; y = theta; measured state
// [theta, theta'] (tilt sensor and gyro) for the G term of eq. (23).
#pragma once

#include <Eigen/Dense>

#include <cmath>
#include <complex>
#include <stdexcept>
#include <string>
#include <utility>

#include "adrc/design/paper_plants.hpp"

namespace adrc::sim {

enum class IwpActuator {
  ideal,      // wheel acceleration = u exactly; omega_ref follows, z1 = z2 frozen
  pi2_motor,  // omega_ref' = u, PI^2 speed loop (eq. 24), current-controlled DC motor
};

// Table 2 (the base, shared with design::iwp_model) + the actuator chain.
struct IwpPlantParameters : design::IwpParameters {
  // Eq. (24) / section 3.2.1; the controller's output is the current command [A].
  double k_p = 1.797;   // A s/rad
  double k_i = 31.399;  // A/rad
  double k_ii = 0.5;    // A/(rad s)
  // Motor torque constant [N m/A]: the value of iwp_calibrated_torque_constant() for
  // these defaults (speed-loop bandwidth 30 rad/s, body held fixed). Tests check the
  // two agree; recalibrate with iwp_calibrated_torque_constant() after changing any
  // of I_w, C_w, k_p, k_i, k_ii.
  double k_t = 4.441607532451101e-3;
  IwpActuator actuator = IwpActuator::pi2_motor;
  // Bench configuration: theta'' = 0 and theta' = 0 (body clamped upright or at
  // x[0]); only the wheel and its speed loop move. The bandwidth is defined here.
  bool body_locked = false;

  double J0() const { return I_b + m_w * l * l; }          // J - I_w, body + wheel mass about the pivot
  double gravity_moment() const { return (m_b * l_b + m_w * l) * g; }  // M g [N m/rad]
};

// Throws std::invalid_argument naming the offending field.
inline void validate(const IwpPlantParameters& p) {
  const std::pair<const char*, double> nonneg[] = {
      {"m_b", p.m_b}, {"m_w", p.m_w}, {"l_b", p.l_b}, {"l", p.l},     {"C_b", p.C_b},
      {"C_w", p.C_w}, {"I_b", p.I_b}, {"I_w", p.I_w}, {"g", p.g},     {"k_p", p.k_p},
      {"k_i", p.k_i}, {"k_ii", p.k_ii}, {"k_t", p.k_t}};
  for (const auto& [name, v] : nonneg)
    if (!std::isfinite(v) || v < 0)
      throw std::invalid_argument(std::string("IwpPlantParameters.") + name +
                                  " must be finite and >= 0, got " + std::to_string(v));
  if (!(p.I_w > 0) || !(p.J0() > 0))
    throw std::invalid_argument("IwpPlantParameters: I_w and J0 = I_b + m_w l^2 must be > 0");
}

struct IwpPlant {
  static constexpr unsigned N = 6, NU = 1, NY = 1, ND = 1, NM = 2;
  // State indices.
  static constexpr unsigned kTheta = 0, kThetaDot = 1, kOmega = 2, kOmegaRef = 3, kZ1 = 4, kZ2 = 5;

  IwpPlantParameters p{};

  // PI^2 output, eq. (24): the motor current command i* [A].
  double current_command(const double (&x)[N]) const {
    const double e = x[kOmegaRef] - x[kOmega];
    return p.k_p * e + p.k_i * x[kZ1] + p.k_ii * x[kZ2];
  }

  void operator()(double /*t*/, const double (&x)[N], const double (&u)[NU], const double (&d)[ND],
                  double (&dx)[N]) const {
    const double r1 = p.gravity_moment() * std::sin(x[kTheta]) - p.C_b * x[kThetaDot] + d[0];
    double theta_dd, omega_d;
    if (p.actuator == IwpActuator::ideal) {
      omega_d = u[0];
      theta_dd = p.body_locked ? 0.0 : (r1 - p.I_w * u[0]) / p.J();
      dx[kZ1] = 0.0;
      dx[kZ2] = 0.0;
    } else {
      const double r2 = p.k_t * current_command(x) - p.C_w * x[kOmega];
      if (p.body_locked) {
        theta_dd = 0.0;
        omega_d = r2 / p.I_w;
      } else {
        const double J0 = p.J0();
        theta_dd = (r1 - r2) / J0;
        omega_d = (p.J() * r2 - p.I_w * r1) / (p.I_w * J0);
      }
      dx[kZ1] = x[kOmegaRef] - x[kOmega];
      dx[kZ2] = x[kZ1];
    }
    dx[kTheta] = p.body_locked ? 0.0 : x[kThetaDot];
    dx[kThetaDot] = theta_dd;
    dx[kOmega] = omega_d;
    dx[kOmegaRef] = u[0];
  }

  void output(const double (&x)[N], double (&y)[NY]) const { y[0] = x[kTheta]; }

  void measured_state(const double (&x)[N], double (&xm)[NM]) const {
    xm[0] = x[kTheta];
    xm[1] = x[kThetaDot];
  }

  // The torque the motor applies between body and wheel [N m]; for the ideal
  // actuator, the torque that the imposed wheel acceleration implies.
  double motor_torque(double t, const double (&x)[N], const double (&u)[NU], const double (&d)[ND]) const {
    if (p.actuator == IwpActuator::pi2_motor) return p.k_t * current_command(x);
    double dx[N];
    (*this)(t, x, u, d, dx);
    return p.I_w * (dx[kThetaDot] + dx[kOmega]) + p.C_w * x[kOmega];
  }
};

// The speed loop with the body held fixed, linear: states [omega, z1, z2], input
// omega_ref, output omega. From I_w omega' = k_t i* - C_w omega and eq. (24).
struct IwpSpeedLoop {
  Eigen::Matrix3d A;
  Eigen::Vector3d B;
  Eigen::RowVector3d C;
};

inline IwpSpeedLoop iwp_speed_loop(const IwpPlantParameters& p) {
  validate(p);
  IwpSpeedLoop s;
  const double a = p.k_t / p.I_w;
  s.A << -(p.C_w + p.k_t * p.k_p) / p.I_w, a * p.k_i, a * p.k_ii,  //
      -1.0, 0.0, 0.0,                                             //
      0.0, 1.0, 0.0;
  s.B << a * p.k_p, 1.0, 0.0;
  s.C << 1.0, 0.0, 0.0;
  return s;
}

// T(j w) = omega / omega_ref = C (j w I - A)^{-1} B.
inline std::complex<double> iwp_speed_loop_response(const IwpSpeedLoop& s, double w) {
  const Eigen::Matrix3cd M = std::complex<double>(0.0, w) * Eigen::Matrix3cd::Identity() - s.A.cast<std::complex<double>>();
  const Eigen::Vector3cd v = M.partialPivLu().solve(s.B.cast<std::complex<double>>());
  return (s.C.cast<std::complex<double>>() * v)(0);
}

// Bandwidth [rad/s] of the closed speed loop with the body held fixed: the
// smallest w > 0 at which |T(j w)| falls to |T(0)| / sqrt(2) (-3 dB; T(0) = 1 by
// the integral action). Log-spaced scan (ratio 1.02) from 1e-4 rad/s for the
// first crossing, then bisection to a relative width of 1e-15. Throws
// std::domain_error if the loop is not asymptotically stable or no crossing
// exists below 1e8 rad/s.
inline double iwp_speed_loop_bandwidth(const IwpPlantParameters& p) {
  const IwpSpeedLoop s = iwp_speed_loop(p);
  const Eigen::Vector3cd eig = s.A.eigenvalues();
  for (int i = 0; i < 3; ++i)
    if (!(eig(i).real() < 0))
      throw std::domain_error("iwp_speed_loop_bandwidth: the speed loop is not asymptotically stable");
  const double dc = std::abs((s.C * s.A.partialPivLu().solve(s.B))(0));  // |T(0)| = |-C A^-1 B|
  const double level = dc / std::sqrt(2.0);
  auto below = [&](double w) { return std::abs(iwp_speed_loop_response(s, w)) < level; };
  double lo = 1e-4;
  if (below(lo)) throw std::domain_error("iwp_speed_loop_bandwidth: |T| below -3 dB at 1e-4 rad/s");
  double hi = lo * 1.02;
  while (!below(hi)) {
    lo = hi;
    hi *= 1.02;
    if (hi > 1e8) throw std::domain_error("iwp_speed_loop_bandwidth: no -3 dB crossing below 1e8 rad/s");
  }
  for (int it = 0; it < 200 && hi - lo > 1e-15 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (below(mid) ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

// The torque constant k_t [N m/A] that gives the speed loop (body held fixed) the
// bandwidth `target` [rad/s] with p's inertia, friction and PI^2 gains (p.k_t is
// ignored). The bandwidth grows with k_t (the loop gain): bracket by doubling
// from the high-gain estimate k_t k_p / I_w = target, then Illinois regula falsi
// on log(bandwidth / target) over log k_t, to a relative bracket width of 1e-14
// or |log(bandwidth / target)| < 1e-15. Section 3.2.1: 30 rad/s.
inline double iwp_calibrated_torque_constant(IwpPlantParameters p, double target = 30.0) {
  if (!(target > 0) || !std::isfinite(target))
    throw std::invalid_argument("iwp_calibrated_torque_constant: target must be > 0 and finite");
  validate(p);
  auto g = [&](double log_kt) {
    p.k_t = std::exp(log_kt);
    return std::log(iwp_speed_loop_bandwidth(p) / target);
  };
  const double guess = std::log(target * p.I_w / (p.k_p > 0 ? p.k_p : 1.0));
  double a = guess, b = guess, ga = g(a), gb = ga;
  for (int it = 0; ga >= 0; ++it, ga = g(a)) {
    if (it > 200) throw std::domain_error("iwp_calibrated_torque_constant: no lower bracket");
    b = a, gb = ga;
    a -= std::log(2.0);
  }
  for (int it = 0; gb < 0; ++it, gb = g(b)) {
    if (it > 200) throw std::domain_error("iwp_calibrated_torque_constant: no upper bracket");
    a = b, ga = gb;
    b += std::log(2.0);
  }
  // ga < 0 <= gb.
  int side = 0;
  for (int it = 0; it < 200 && b - a > 1e-14; ++it) {
    const double c = (a * gb - b * ga) / (gb - ga);
    const double gc = g(c);
    if (std::abs(gc) < 1e-15) return std::exp(c);
    if (gc < 0) {
      a = c, ga = gc;
      if (side == -1) gb *= 0.5;
      side = -1;
    } else {
      b = c, gb = gc;
      if (side == 1) ga *= 0.5;
      side = 1;
    }
  }
  return std::exp(0.5 * (a + b));
}

// p with k_t recalibrated to the bandwidth target.
inline IwpPlantParameters with_calibrated_motor(IwpPlantParameters p, double target = 30.0) {
  p.k_t = iwp_calibrated_torque_constant(p, target);
  return p;
}

}  // namespace adrc::sim
