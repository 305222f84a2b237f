#include "adrc/studies/analyze.hpp"

#include "adrc/scenario/loop_options.hpp"

namespace adrc::studies {

std::vector<CaseAnalysis> analyze_scenario(const scenario::Scenario& s, const std::string& case_name) {
  std::vector<const scenario::GammaCase*> cases;
  if (case_name.empty())
    for (const scenario::GammaCase& c : s.cases) cases.push_back(&c);
  else
    cases.push_back(&scenario::find_case(s, case_name));
  std::vector<CaseAnalysis> out;
  for (const scenario::GammaCase* c : cases) {
    const design::Design d = scenario::design_case(s, *c);
    CaseAnalysis a{c->name, design::analyze_loop(s.spec.plant, d, scenario::loop_options(s, d, false)), std::nullopt};
    if (d.eso) a.sampled = design::analyze_loop(s.spec.plant, d, scenario::loop_options(s, d, true));
    out.push_back(std::move(a));
  }
  return out;
}

}  // namespace adrc::studies
