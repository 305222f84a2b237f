#include "adrc/sim/dynamic_plant.hpp"

#include "dynamic_dispatch.hpp"

namespace adrc::sim {

Result simulate_dynamic(const DynamicModel& model, const design::Design& d, const SimOptions& o) {
  const auto n = static_cast<unsigned>(d.lq.K.cols()), m = static_cast<unsigned>(d.lq.K.rows()),
             r = static_cast<unsigned>(d.aug.C.rows());
  const auto q = static_cast<unsigned>(d.aug.A.rows()) - n;
  if (model.n != n || model.m != m || model.r != r)
    throw SimError("simulation: the plant has n = " + std::to_string(model.n) + " states, m = " +
                   std::to_string(model.m) + " inputs, r = " + std::to_string(model.r) +
                   " outputs; the design has n = " + std::to_string(n) + ", m = " + std::to_string(m) +
                   ", r = " + std::to_string(r) + " (they must agree)");
  if (model.p > kDynamicMaxP)
    throw SimError("simulation: " + std::to_string(model.p) + " disturbance inputs not supported (at most " +
                   std::to_string(kDynamicMaxP) + ")");
  const detail::DynamicCall c{model, d, o, q, m, r};
  switch (n) {
    case 1: return detail::dynamic_n1(c);
    case 2: return detail::dynamic_n2(c);
    case 3: return detail::dynamic_n3(c);
    case 4: return detail::dynamic_n4(c);
    default: break;
  }
  throw SimError("simulation: n = " + std::to_string(n) + " plant states not supported (1 to " +
                 std::to_string(kDynamicMaxN) + ")");
}

PlantInfo dynamic_plant_info(std::shared_ptr<const DynamicModel> model, std::string name, std::string description) {
  PlantInfo info;
  info.name = std::move(name);
  info.description = std::move(description);
  const auto channels = [](const char* prefix, unsigned k) {
    std::vector<Channel> v;
    for (unsigned i = 0; i < k; ++i) v.push_back({prefix + std::to_string(i + 1), "", ""});
    return v;
  };
  info.states = channels("x", model->n);
  info.inputs = channels("u", model->m);
  info.outputs = channels("y", model->r);
  info.disturbances = channels("d", model->p);
  info.measured = info.states;
  info.simulate = [model](const ParameterValues&, const design::Design& d, const SimOptions& o) {
    return simulate_dynamic(*model, d, o);
  };
  info.f = [model](const ParameterValues&, double t, const double* x, const double* u, const double* d,
                   double* dx) { model->clone()->f(t, x, u, d, dx); };
  info.h = [model](const ParameterValues&, const double* x, double* y) { model->clone()->h(x, y); };
  return info;
}

}  // namespace adrc::sim
