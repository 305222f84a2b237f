#include <string>
#include <type_traits>
#include <vector>

#include "adrc/scenario/scenario.hpp"

namespace adrc::scenario {

const GammaCase& find_case(const Scenario& s, const std::string& name) {
  std::string names;
  for (const GammaCase& c : s.cases) names += (names.empty() ? "\"" : ", \"") + c.name + "\"";
  if (name.empty()) {
    if (s.cases.size() == 1) return s.cases[0];
    throw ScenarioError(s.source + ": --emit-header writes one Gamma case and the scenario has " +
                        std::to_string(s.cases.size()) + ": choose one with --case NAME, one of " + names);
  }
  for (const GammaCase& c : s.cases)
    if (c.name == name) return c;
  throw ScenarioError(s.source + ": --case \"" + name + "\": no such Gamma case; expected one of " + names);
}

Scenario select_cases(const Scenario& s, const std::vector<std::string>& gamma,
                      const std::vector<std::string>& disturbance) {
  Scenario out = s;
  const auto pick = [&s](const auto& all, const std::vector<std::string>& names, const char* what) {
    std::decay_t<decltype(all)> kept;
    for (const std::string& name : names) {
      bool found = false;
      for (const auto& c : all)
        if (c.name == name) {
          kept.push_back(c);
          found = true;
        }
      if (!found) {
        std::string there;
        for (const auto& c : all) there += (there.empty() ? "" : ", ") + ("\"" + c.name + "\"");
        throw ScenarioError(s.source + ": no " + what + " case \"" + name + "\"; the scenario has " + there);
      }
    }
    return kept;
  };
  if (!gamma.empty()) out.cases = pick(s.cases, gamma, "Gamma");
  if (!disturbance.empty()) {
    if (!s.simulation) throw ScenarioError(s.source + ": no [simulation] table");
    out.simulation->disturbances = pick(s.simulation->disturbances, disturbance, "disturbance");
  }
  return out;
}

}  // namespace adrc::scenario
