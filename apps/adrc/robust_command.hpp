// `adrc robust FILE [--samples N] [--method M] [--seed S] [--case C]
// [--disturbance D] [--no-analysis] [--no-simulation] [-j N] [--shard K/N]
// [--csv F] [--table F] [--from TABLE] [--metrics LIST] [--worst-case COLUMN
// [--global-evals N] [--local-evals N]] [--out DIR] [--cache DIR] [--json] [-q]`:
// a Monte Carlo of the scenario's controllers over its [uncertainty]
// (studies/robust.hpp, docs/robustness.md).
#pragma once

#include <CLI/CLI.hpp>

#include <string>

#include "adrc/studies/robust.hpp"

struct RobustCommand {
  CLI::App* app = nullptr;
  std::string file, csv, table, from, metrics, shard, method, worst, out;
  std::size_t global_evals = 0, local_evals = 0;
  std::size_t samples = 0;
  std::uint64_t seed = 0;
  CLI::Option* seed_option = nullptr;
  bool json = false, quiet = false, no_analysis = false, no_simulation = false;
  adrc::studies::SweepOptions options;
};

// Registers the "robust" subcommand of app; the options live as long as the program.
RobustCommand& add_robust_command(CLI::App& app);
bool robust_parsed(const RobustCommand& c);
// Runs it and prints the report to stdout in one piece; returns the exit code
// (3 when every row failed, 130 when interrupted). Throws ScenarioError and
// TableError for bad input (main maps them to exit 2).
int run_robust_command(RobustCommand& c);
