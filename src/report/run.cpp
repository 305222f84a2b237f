#include "adrc/report/run.hpp"

#include "adrc/sim/error.hpp"
#include "adrc/sim/simulate.hpp"

namespace adrc::report {

std::size_t simulation_count(const io::Scenario& s) {
  return s.simulation ? s.cases.size() * s.simulation->disturbances.size() : 0;
}

ScenarioRun run_scenario(const io::Scenario& s, bool record, const Progress& progress) {
  if (!s.simulation)
    throw io::ScenarioError(s.source + ": no [simulation] table: nothing to run (see docs/scenarios.md)");
  ScenarioRun run;
  run.scenario = s;
  run.designs = io::design_all(s);
  const io::SimulationSpec& sp = *s.simulation;
  const std::size_t total = simulation_count(s);
  for (std::size_t g = 0; g < s.cases.size(); ++g) {
    for (std::size_t k = 0; k < sp.disturbances.size(); ++k) {
      const std::string what = s.name + ": Gamma " + s.cases[g].name + ", d = " + sp.disturbances[k].name;
      if (progress) progress(run.cells.size(), total, what);
      sim::SimOptions o = sp.options;
      o.disturbance = sp.disturbances[k].d;
      if (!record) o.record_every = 0;
      Cell c;
      c.gamma = g;
      c.disturbance = k;
      try {
        c.result = sim::simulate(sp.plant, run.designs[g], o);
      } catch (const sim::SimError& e) {
        throw io::ScenarioError(s.source + ": Gamma case \"" + s.cases[g].name + "\", disturbance \"" +
                                sp.disturbances[k].name + "\": " + e.what());
      }
      run.cells.push_back(std::move(c));
    }
  }
  return run;
}

}  // namespace adrc::report
