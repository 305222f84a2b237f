#include "adrc/studies/run.hpp"

#include <mutex>

#include "adrc/sim/error.hpp"
#include "adrc/sim/simulate.hpp"
#include "adrc/studies/pool.hpp"

namespace adrc::studies {

std::size_t simulation_count(const scenario::Scenario& s) {
  return s.simulation ? s.cases.size() * s.simulation->disturbances.size() : 0;
}

// The cells are independent and each run is deterministic, so they run on
// the study engine's pool (pool.hpp): the results are the same as in order.
// Progress calls are serialized; the error of the first failing cell (in
// cell order) is the one rethrown.
ScenarioRun run_scenario(const scenario::Scenario& s, bool record, const Progress& progress) {
  if (!s.simulation)
    throw scenario::ScenarioError(s.source + ": no [simulation] table: nothing to run (see docs/scenarios.md)");
  ScenarioRun run;
  run.scenario = s;
  run.designs = scenario::design_all(s);
  const scenario::SimulationSpec& sp = *s.simulation;
  const std::size_t total = simulation_count(s), nd = sp.disturbances.size();
  run.cells.resize(total);
  std::mutex progress_mutex;
  std::size_t started = 0;
  parallel_for(total, [&](std::size_t i) {
    const std::size_t g = i / nd, k = i % nd;
    Cell& c = run.cells[i];
    c.gamma = g;
    c.disturbance = k;
    if (progress) {
      const std::lock_guard<std::mutex> lock(progress_mutex);
      progress(started++, total, s.name + ": Gamma " + s.cases[g].name + ", d = " + sp.disturbances[k].name);
    }
    try {
      sim::SimOptions o = scenario::simulation_options(s, k);
      if (!record) o.record_every = 0;
      c.result = sim::simulate(sp.plant, run.designs[g], o);
    } catch (const sim::SimError& e) {
      throw scenario::ScenarioError(s.source + ": Gamma case \"" + s.cases[g].name + "\", disturbance \"" +
                                    sp.disturbances[k].name + "\": " + e.what());
    }
  });
  return run;
}

}  // namespace adrc::studies
