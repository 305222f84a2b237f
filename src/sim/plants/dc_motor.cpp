// A DC-motor position servo with Coulomb friction: armature inductance
// neglected (the electrical time constant is far below the mechanical one),
// voltage input, load torque disturbance.
//
//   theta' = omega
//   J omega' = k_t (u - k_e omega) / R - b omega - T_c s(omega) + tau_d
//   y = theta,  s(omega) = sign(omega), or tanh(omega / omega_c) if omega_c > 0
//
// The analytic design model drops the Coulomb term (it is part of the total
// disturbance the ESO estimates): A = [[0, 1], [0, -(b + k_t k_e / R) / J]],
// B_u = [0; k_t / (R J)], B_f = [0; 1], C = [1, 0]. With omega_c = 0 the
// dynamics are not differentiable at omega = 0, so model = "linearized" there
// needs omega_c > 0 (its slope is T_c / (omega_c J)).
#include <cmath>
#include <limits>

#include "adrc/sim/declare_plant.hpp"

namespace {

using adrc::sim::ParameterValues;

struct DcMotor {
  static constexpr unsigned N = 2, NU = 1, NY = 1, ND = 1, NM = 2;
  double J, b, k_t, k_e, R, T_c, omega_c;

  double friction(double omega) const {
    if (omega_c > 0) return T_c * std::tanh(omega / omega_c);
    return omega > 0 ? T_c : (omega < 0 ? -T_c : 0.0);
  }
  void operator()(double /*t*/, const double (&x)[2], const double (&u)[1], const double (&d)[1],
                  double (&dx)[2]) const {
    dx[0] = x[1];
    dx[1] = (k_t * (u[0] - k_e * x[1]) / R - b * x[1] - friction(x[1]) + d[0]) / J;
  }
  void output(const double (&x)[2], double (&y)[1]) const { y[0] = x[0]; }
  void measured_state(const double (&x)[2], double (&xm)[2]) const {
    xm[0] = x[0];
    xm[1] = x[1];
  }
};

DcMotor make(const ParameterValues& v) {
  return {v["J"], v["b"], v["k_t"], v["k_e"], v["R"], v["T_c"], v["omega_c"]};
}

}  // namespace

ADRC_REGISTER_PLANT(dc_motor) {
  using namespace adrc::sim;
  const double inf = std::numeric_limits<double>::infinity();
  PlantInfo info;
  info.name = "dc_motor";
  info.description = "DC-motor position servo with Coulomb friction; u is the armature voltage";
  info.reference = "the permanent-magnet DC motor with L = 0 (e.g. Franklin, Powell & Emami-Naeini, ch. 2)";
  info.parameters = {
      {"J", "kg m^2", "rotor and load inertia", 5e-5, 0, inf, true},
      {"b", "N m s/rad", "viscous friction", 1e-5, 0, inf},
      {"k_t", "N m/A", "torque constant", 0.05, 0, inf, true},
      {"k_e", "V s/rad", "back-EMF constant", 0.05, 0, inf},
      {"R", "ohm", "armature resistance", 2.0, 0, inf, true},
      {"T_c", "N m", "Coulomb friction torque", 2e-3, 0, inf},
      {"omega_c", "rad/s", "0: ideal sign(omega); > 0: tanh(omega / omega_c)", 0.0, 0, inf},
  };
  info.states = {{"theta", "rad", "shaft angle"}, {"omega", "rad/s", "shaft speed"}};
  info.inputs = {{"u", "V", "armature voltage"}};
  info.outputs = {{"theta", "rad", "shaft angle"}};
  info.disturbances = {{"tau_d", "N m", "load torque on the shaft"}};
  info.measured = info.states;
  info.design_model = [](const ParameterValues& v) {
    const DcMotor m = make(v);
    adrc::design::PlantModel p;
    p.A = (adrc::design::Matrix(2, 2) << 0.0, 1.0, 0.0, -(m.b + m.k_t * m.k_e / m.R) / m.J).finished();
    p.Bu = (adrc::design::Matrix(2, 1) << 0.0, m.k_t / (m.R * m.J)).finished();
    p.Bf = (adrc::design::Matrix(2, 1) << 0.0, 1.0).finished();
    p.C = (adrc::design::Matrix(1, 2) << 1.0, 0.0).finished();
    return p;
  };
  return declare<DcMotor>(std::move(info), make);
}
