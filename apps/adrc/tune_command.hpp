// `adrc tune FILE --minimize METRIC | --maximize METRIC --vary KEY=LO..HI[:log] ...
// [--subject-to EXPR] [--case C] [--disturbance D] [--global-evals N]
// [--local-evals N] [--out TUNED.toml] [--history F.csv] [--json]`: the best
// point of the box under the constraints (studies/tune.hpp, docs/tuning.md).
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "adrc/studies/tune.hpp"

struct TuneCommand {
  CLI::App* app = nullptr;
  std::string file, minimize, maximize, out, history;
  std::vector<std::string> vary;
  bool json = false;
  adrc::studies::TuneOptions options;
};

// Registers the "tune" subcommand of app; the options live as long as the program.
TuneCommand& add_tune_command(CLI::App& app);
bool tune_parsed(const TuneCommand& c);
// Runs it and prints the report to stdout in one piece; returns the exit code
// (3 when no evaluated point is feasible). Throws adrc::scenario::ScenarioError and
// adrc::studies::TableError for bad input (main maps them to exit 2).
int run_tune_command(TuneCommand& c);
