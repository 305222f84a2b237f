#include "adrc/studies/run.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

#include "adrc/sim/error.hpp"
#include "adrc/sim/simulate.hpp"

namespace adrc::studies {

std::size_t simulation_count(const scenario::Scenario& s) {
  return s.simulation ? s.cases.size() * s.simulation->disturbances.size() : 0;
}

// The cells are independent and each run is deterministic, so they run on
// up to hardware_concurrency threads: the results are the same as in order.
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
  std::vector<std::exception_ptr> errors(total);
  std::atomic<std::size_t> next{0};
  std::mutex progress_mutex;
  std::size_t started = 0;
  const auto worker = [&] {
    for (std::size_t i; (i = next.fetch_add(1)) < total;) {
      const std::size_t g = i / nd, k = i % nd;
      Cell& c = run.cells[i];
      c.gamma = g;
      c.disturbance = k;
      try {
        if (progress) {
          const std::lock_guard<std::mutex> lock(progress_mutex);
          progress(started++, total, s.name + ": Gamma " + s.cases[g].name + ", d = " + sp.disturbances[k].name);
        }
        sim::SimOptions o = scenario::simulation_options(s, k);
        if (!record) o.record_every = 0;
        c.result = sim::simulate(sp.plant, run.designs[g], o);
      } catch (const sim::SimError& e) {
        errors[i] = std::make_exception_ptr(
            scenario::ScenarioError(s.source + ": Gamma case \"" + s.cases[g].name + "\", disturbance \"" +
                              sp.disturbances[k].name + "\": " + e.what()));
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  const std::size_t n_threads = std::min<std::size_t>(total, std::max(1u, std::thread::hardware_concurrency()));
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < n_threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
  return run;
}

}  // namespace adrc::studies
