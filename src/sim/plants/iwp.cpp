// The paper's inertia wheel pendulum (section 3), its actuator chain (Fig. 4,
// eq. 24) and its design model, eq. (20). The struct: sim/plants/iwp.hpp.
#include "adrc/sim/plants/iwp.hpp"

#include <stdexcept>
#include <string>

#include "adrc/design/paper_plants.hpp"
#include "adrc/sim/declare_plant.hpp"

namespace {

using adrc::sim::IwpActuator;
using adrc::sim::IwpPlantParameters;
using adrc::sim::ParameterValues;

// The mechanical parameters of Table 2, in IwpParameters' order.
constexpr const char* kTable2[] = {"m_b", "m_w", "l_b", "l", "C_b", "C_w", "I_b", "I_w", "g"};

IwpPlantParameters parameters(const ParameterValues& v) {
  IwpPlantParameters p;
  double* table2[] = {&p.m_b, &p.m_w, &p.l_b, &p.l, &p.C_b, &p.C_w, &p.I_b, &p.I_w, &p.g};
  for (std::size_t i = 0; i < std::size(kTable2); ++i) *table2[i] = v[kTable2[i]];
  p.k_p = v["k_p"];
  p.k_i = v["k_i"];
  p.k_ii = v["k_ii"];
  p.k_t = v["k_t"];
  p.actuator = v["actuator"] == 0 ? IwpActuator::pi2_motor : IwpActuator::ideal;
  p.body_locked = v["body_locked"] != 0;
  return p;
}

}  // namespace

ADRC_REGISTER_PLANT(iwp) {
  using namespace adrc::sim;
  const IwpPlantParameters d;
  const double inf = std::numeric_limits<double>::infinity();
  PlantInfo info;
  info.name = "iwp";
  info.description = "Inertia wheel pendulum with a PI^2 wheel-speed loop; u is the wheel's acceleration";
  info.reference = "Kang, Paek & Rim (2022), section 3, Table 2, eqs. (20) and (24); docs/iwp_model.md";
  info.parameters = {
      {"m_b", "kg", "mass of the pendulum", d.m_b, 0, inf},
      {"m_w", "kg", "mass of the wheel", d.m_w, 0, inf},
      {"l_b", "m", "pivot to the body's centre of mass", d.l_b, 0, inf},
      {"l", "m", "pivot to the motor axis", d.l, 0, inf},
      {"C_b", "kg m^2/s", "friction coefficient of the body", d.C_b, 0, inf},
      {"C_w", "kg m^2/s", "friction coefficient of the wheel", d.C_w, 0, inf},
      {"I_b", "kg m^2", "inertia of the body", d.I_b, 0, inf},
      {"I_w", "kg m^2", "inertia of the wheel", d.I_w, 0, inf, true},
      {"g", "m/s^2", "gravity", d.g, 0, inf},
      {"k_p", "A s/rad", "PI^2 speed loop, eq. (24)", d.k_p, 0, inf},
      {"k_i", "A/rad", "PI^2 speed loop, eq. (24)", d.k_i, 0, inf},
      {"k_ii", "A/(rad s)", "PI^2 speed loop, eq. (24)", d.k_ii, 0, inf},
      {"k_t", "N m/A", "motor torque constant; calibrated to speed_bandwidth unless given", d.k_t, 0, inf, true},
      {"speed_bandwidth", "rad/s", "the speed loop's bandwidth that k_t is calibrated to (body held)", 30.0, 0,
       inf, true},
      Parameter::choice("actuator", "pi2_motor: the speed loop and motor of Fig. 4; ideal: wheel acceleration = u",
                        {"pi2_motor", "ideal"}),
      Parameter::choice("body_locked", "bench test: the body clamped, only the wheel moves", {"false", "true"}),
  };
  info.parameters[12].derived = true;
  info.states = {{"theta", "rad", "body tilt from upright"},       {"theta_dot", "rad/s", "tilt rate"},
                 {"omega", "rad/s", "wheel speed relative to the body"}, {"omega_ref", "rad/s", "speed reference"},
                 {"z1", "rad", "PI^2 integral"},                     {"z2", "rad s", "PI^2 double integral"}};
  info.inputs = {{"u", "rad/s^2", "commanded wheel acceleration"}};
  info.outputs = {{"theta", "rad", "body tilt"}};
  info.disturbances = {{"tau_d", "N m", "torque on the body"}};
  info.measured = {{"theta", "rad", "tilt sensor"}, {"theta_dot", "rad/s", "gyro"}};
  info.prepare = [](ParameterValues& v) {
    IwpPlantParameters p = parameters(v);
    validate(p);
    if (v.given("k_t") && v.given("speed_bandwidth"))
      throw std::invalid_argument(
          "give either k_t or speed_bandwidth (k_t is then calibrated to it), not both");
    if (!v.given("k_t") && p.actuator == IwpActuator::pi2_motor) {
      try {
        v.set("k_t", iwp_calibrated_torque_constant(p, v["speed_bandwidth"]));
      } catch (const std::exception& e) {
        throw std::invalid_argument("cannot calibrate the motor's torque constant k_t to a speed-loop bandwidth "
                                    "of " + std::to_string(v["speed_bandwidth"]) + " rad/s: " + e.what());
      }
      v.clear_given("k_t");
    }
  };
  info.design_model = [](const ParameterValues& v) {
    return adrc::design::iwp_model(parameters(v));
  };
  return declare<IwpPlant>(std::move(info), [](const ParameterValues& v) { return IwpPlant{parameters(v)}; });
}
