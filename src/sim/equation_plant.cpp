#include "adrc/sim/equation_plant.hpp"

#include <cmath>

namespace adrc::sim {

EquationModel::EquationModel(EquationSystem e) : eq(std::move(e)) {
  n = eq.n();
  m = eq.m();
  r = eq.r();
  p = eq.p();
}

namespace {

// The system with the parameter values v (in the spec's order).
EquationSystem with_values(const EquationSystem& base, const ParameterValues& v) {
  EquationSystem e = base;
  const auto& decl = v.declaration();
  for (std::size_t i = 0; i < decl.size(); ++i) e.set_parameter(decl[i].name, v.values()[i]);
  return e;
}

std::vector<Channel> named(const std::vector<std::string>& names) {
  std::vector<Channel> out;
  for (const std::string& s : names) out.push_back({s, "", ""});
  return out;
}

}  // namespace

std::shared_ptr<const PlantInfo> equation_plant_info(const EquationSpec& spec) {
  auto base = std::make_shared<const EquationSystem>(spec);  // compiles: every text error is thrown here
  auto model = std::make_shared<const EquationModel>(*base);
  PlantInfo info = dynamic_plant_info(model, "equations", "a plant given as equations " + spec.where);
  info.reference = spec.where;
  for (const auto& [name, value] : spec.parameters) info.parameters.emplace_back(name, "", "", value);
  info.states = named(spec.states);
  info.inputs = named(spec.inputs);
  info.disturbances = named(spec.disturbances);
  info.measured = info.states;
  for (std::size_t j = 0; j < spec.outputs.size(); ++j) info.outputs[j].description = spec.outputs[j];
  info.simulate = [base](const ParameterValues& v, const design::Design& d, const SimOptions& o) {
    return simulate_dynamic(EquationModel(with_values(*base, v)), d, o);
  };
  info.f = [base](const ParameterValues& v, double t, const double* x, const double* u, const double* d,
                  double* dx) { with_values(*base, v).derivative(t, x, u, d, dx); };
  info.h = [base](const ParameterValues& v, const double* x, double* y) { with_values(*base, v).output(x, y); };
  return std::make_shared<const PlantInfo>(std::move(info));
}

PlantSpec equation_plant(const EquationSpec& spec) { return PlantSpec(equation_plant_info(spec)); }

}  // namespace adrc::sim
