#include "adrc/scenario/true_model.hpp"

#include <string>

#include "adrc/sim/linearize_plant.hpp"

namespace adrc::scenario {
namespace {

std::string dims(const design::PlantModel& p) {
  return "n = " + std::to_string(p.A.rows()) + ", m = " + std::to_string(p.Bu.cols()) +
         ", r = " + std::to_string(p.C.rows());
}

design::Vector at(const design::Vector& v, unsigned size) {
  return v.size() == static_cast<Eigen::Index>(size) ? v : design::Vector::Zero(size);
}

}  // namespace

design::PlantModel true_model(const Scenario& s) {
  const design::PlantModel& model = s.spec.plant;
  if (!s.simulation) return model;
  const sim::PlantSpec& truth = s.simulation->plant;
  const sim::PlantInfo& info = truth.plant();
  const bool op = s.model.kind == ModelOrigin::Kind::linearized;
  design::Linearization lin;
  const std::string what = "the true plant \"" + info.name + "\"";
  try {
    lin = sim::linearize_plant(truth, at(op ? s.model.x : design::Vector(), info.n()),
                               at(op ? s.model.u : design::Vector(), info.m()),
                               at(op ? s.model.d : design::Vector(), info.p()));
  } catch (const std::exception& e) {
    throw ScenarioError(s.source + ": cannot linearize " + what + ": " + e.what());
  }
  if (const std::string why = sim::linearization_refusal(lin, what); !why.empty())
    throw ScenarioError(s.source + ": " + why);
  // B_f: the design model's channels for a truth of the same order; else the
  // truth's own disturbance inputs (or its input channels if it has none)
  const bool same_order = lin.A.rows() == model.Bf.rows();
  design::PlantModel p =
      sim::linearized_model(lin, same_order ? model.Bf : lin.Bd.cols() > 0 ? lin.Bd : design::Matrix());
  // A truth of another order: the map from its state to the measured one,
  // which a measured-state design (a G term) feeds back (same order: x itself).
  if (!same_order && info.measured_state) {
    const design::Linearization lm =
        sim::linearize_measured(truth, at(op ? s.model.x : design::Vector(), info.n()),
                                at(op ? s.model.u : design::Vector(), info.m()),
                                at(op ? s.model.d : design::Vector(), info.p()));
    if (const std::string why = sim::linearization_refusal(lm, what + "'s measured state"); !why.empty())
      throw ScenarioError(s.source + ": " + why);
    p.Cm = lm.C;
  }
  if (p.Bu.cols() != model.Bu.cols() || p.C.rows() != model.C.rows())
    throw ScenarioError(s.source + ": the true plant's linear model has " + dims(p) + ", the design model " +
                        dims(model) + ": the loop analysis needs the same inputs m and outputs r");
  return p;
}

}  // namespace adrc::scenario
