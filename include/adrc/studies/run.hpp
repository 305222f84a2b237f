// Run a scenario: design every Gamma case, then simulate each one under each
// disturbance case of [simulation] (the cells of the paper's tables).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "adrc/design/design.hpp"
#include "adrc/scenario/scenario.hpp"
#include "adrc/sim/options.hpp"

namespace adrc::studies {

struct Cell {
  std::size_t gamma = 0;        // index into Scenario::cases
  std::size_t disturbance = 0;  // index into SimulationSpec::disturbances
  sim::Result result;
};

struct ScenarioRun {
  scenario::Scenario scenario;
  std::vector<design::Design> designs;  // one per Gamma case
  std::vector<Cell> cells;              // gamma-major: cells[g * nd + k]

  std::size_t disturbances() const { return scenario.simulation ? scenario.simulation->disturbances.size() : 0; }
  const Cell& cell(std::size_t gamma, std::size_t disturbance) const {
    return cells.at(gamma * disturbances() + disturbance);
  }
};

// Called before each simulation with (done, total, what).
using Progress = std::function<void(std::size_t, std::size_t, const std::string&)>;

// Throws scenario::ScenarioError if the scenario has no [simulation] table, and
// rethrows a design or simulation error as ScenarioError naming the file, the
// Gamma case and the disturbance case. record = false: no traces.
ScenarioRun run_scenario(const scenario::Scenario& s, bool record, const Progress& progress = {});

// The number of simulations run_scenario will run.
std::size_t simulation_count(const scenario::Scenario& s);

}  // namespace adrc::studies
