// The paper's case study, eq. (15), and its design model, eqs. (16)-(17).
#include "adrc/sim/plants/case_study.hpp"

#include "adrc/design/paper_plants.hpp"
#include "adrc/sim/declare_plant.hpp"

ADRC_REGISTER_PLANT(case_study) {
  using namespace adrc::sim;
  PlantInfo info;
  info.name = "case_study";
  info.description = "The paper's nonlinear second-order plant";
  info.reference = "Kang, Paek & Rim (2022), eq. (15); design model eqs. (16)-(17)";
  info.parameters = {
      {"b", "", "the true input gain of eq. (15)", 10.5},
      {"b0", "", "the nominal input gain of the design model, eq. (16)", 10.0},
  };
  info.states = {{"x1", "", "the output"}, {"x2", "", "its derivative"}};
  info.inputs = {{"u", "", "the control input, |u| <= 10 in the paper"}};
  info.outputs = {{"y", "", "x1"}};
  info.disturbances = {{"d", "", "on the input side (x2')"}};
  info.measured = info.states;
  info.design_model = [](const ParameterValues& v) {
    adrc::design::PlantModel p = adrc::design::case_study_model();
    p.Bu(1, 0) = v["b0"];
    return p;
  };
  return declare<plants::CaseStudy>(std::move(info), [](const ParameterValues& v) {
    plants::CaseStudy p;
    p.b = v["b"];
    return p;
  });
}
