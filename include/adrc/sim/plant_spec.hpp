// The true plant of a simulation, chosen at run time (scenario files, CLI):
// the paper's case study (eq. 15), the inertia wheel pendulum (section 3,
// sim/plants/iwp.hpp), or an LTI plant given by matrices. It may differ from
// the design model: the case study's true input gain is 10.5 against the
// model's 10, the IWP adds sin(theta) and the PI^2 speed loop.
#pragma once

#include "adrc/design/augment.hpp"
#include "adrc/sim/plants/iwp.hpp"

namespace adrc::sim {

enum class PlantKind { case_study, iwp, lti };

struct PlantSpec {
  PlantKind kind = PlantKind::case_study;
  double case_study_b = 10.5;    // case_study: the true input gain
  IwpPlantParameters iwp;        // iwp (sim/plants/iwp.hpp)
  design::PlantModel lti;        // lti: the true plant
  design::Matrix lti_Bd;         // lti: disturbance input matrix (empty: lti.Bf)
};

// The number of continuous plant states (SimOptions::x0), of disturbance
// inputs (SimOptions::disturbance) and of measured states (state_noise).
inline unsigned plant_states(const PlantSpec& p) {
  switch (p.kind) {
    case PlantKind::case_study: return 2;
    case PlantKind::iwp: return IwpPlant::N;
    case PlantKind::lti: return static_cast<unsigned>(p.lti.A.rows());
  }
  return 0;
}
inline unsigned plant_disturbances(const PlantSpec& p) {
  if (p.kind == PlantKind::lti) return static_cast<unsigned>(p.lti_Bd.cols() > 0 ? p.lti_Bd.cols() : p.lti.Bf.cols());
  return 1;
}
inline unsigned plant_measured_states(const PlantSpec& p) {
  if (p.kind == PlantKind::iwp) return IwpPlant::NM;
  return plant_states(p);
}

}  // namespace adrc::sim
