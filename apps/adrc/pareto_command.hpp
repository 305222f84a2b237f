// `adrc pareto RESULTS --minimize A,B[,C] [--subject-to EXPR] [--where EXPR]
// [--json] [--out FILE.png] [--label COLS]`: the Pareto front of a result
// table (what `adrc sweep --csv/--json` writes), its knee, and what was
// rejected and why (docs/pareto.md).
#pragma once

#include <CLI/CLI.hpp>

#include <string>

struct ParetoCommand {
  CLI::App* app = nullptr;
  std::string results, minimize, subject_to, where, out, label;
  bool json = false;
};

// Registers the "pareto" subcommand of app; the options live as long as the program.
ParetoCommand& add_pareto_command(CLI::App& app);
// The subcommand was given.
bool pareto_parsed(const ParetoCommand& c);
// Runs it and prints the report to stdout in one piece; returns the exit code.
// Throws adrc::studies::TableError (bad table, objective, constraint; no
// candidate row), adrc::scenario::ScenarioError (the file cannot be read),
// adrc::report::OutputError (the figure).
int run_pareto_command(ParetoCommand& c);
