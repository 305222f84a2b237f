// `adrc reproduce`: the paper's Tables 1 and 3 and Figs. 1, 2 and 5 from the
// shipped scenarios (scenarios/paper_case_study.toml, paper_iwp.toml), side by
// side with the published values (their [reference] tables).
#pragma once

#include <nlohmann/json.hpp>

#include <string>

#include "adrc/studies/run.hpp"

namespace adrc::report {

struct ReproduceOptions {
  std::string scenario_dir;  // read <dir>/paper_*.toml; empty: the compiled-in copies
  std::string out;           // report folder; empty: write nothing
  bool figures = true;       // render the PNGs (needs gnuplot) when writing
  studies::Progress progress;
};

struct Reproduction {
  studies::ScenarioRun case_study, iwp;
  nlohmann::json json;  // {"table1": {"sin": {...}, "pulse": {...}}, "table3": {...}}
  std::string text;     // the tables as printed
  std::string markdown; // the report's README.md
};

// Runs the 11 simulations and, if options.out is set, writes the report
// folder atomically: README.md (tables), tables.json, traces/*.csv, fig1.png,
// fig2.png, fig5.png and figures.gp.
Reproduction reproduce(const ReproduceOptions& options);

}  // namespace adrc::report
