// adrc: the command-line tool. The commands are the registry's (command.hpp):
// each adds its subcommand, and the one that was parsed runs. Every error
// leaves here, with the exit codes command.hpp lists: 2 for bad input, 3 for a
// study where nothing is feasible or every row failed, 130 when interrupted,
// and 1 only for the unexpected.
#include <CLI/CLI.hpp>

#include <exception>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "adrc/design/error.hpp"
#include "adrc/ident/error.hpp"
#include "adrc/report/staged_dir.hpp"
#include "adrc/scenario/scenario.hpp"
#include "adrc/studies/result_table.hpp"
#include "command.hpp"

// ADRC_VERSION: the project version (apps/adrc/CMakeLists.txt); a CLI test
// checks that the two agree.

int main(int argc, char** argv) {
  CLI::App app{
      "adrc: Active Disturbance Rejection Control design, after Kang, Paek & Rim (2022),\n"
      "\"A Novel Design of Disturbance Compensator in ADRC\".",
      "adrc"};
  app.set_version_flag("--version", std::string("adrc ") + ADRC_VERSION);
  app.require_subcommand(1);
  std::vector<std::pair<CLI::App*, std::unique_ptr<cli::Command>>> commands;
  for (const cli::CommandInfo& info : cli::commands()) {
    CLI::App* sub = app.add_subcommand(info.name, info.description);
    commands.emplace_back(sub, info.make());
    commands.back().second->add(*sub);
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help, --help-all, --version
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return cli::error(std::string(e.what()) + "\nRun with --help for more information.", cli::kBadInput);
  }

  try {
    for (auto& [sub, command] : commands)
      if (sub->parsed()) {
        command->run();
        return 0;
      }
    return cli::error("no subcommand given", cli::kBadInput);
  } catch (const cli::Failure& e) {
    return cli::error(e.what(), e.code());
  } catch (const adrc::scenario::ScenarioError& e) {
    return cli::error(e.what(), cli::kBadInput);
  } catch (const adrc::design::DesignError& e) {
    return cli::error(e.what(), cli::kBadInput);
  } catch (const adrc::report::OutputError& e) {
    return cli::error(e.what(), cli::kBadInput);
  } catch (const adrc::studies::TableError& e) {
    return cli::error(e.what(), cli::kBadInput);
  } catch (const adrc::ident::DataError& e) {
    return cli::error(e.what(), cli::kBadInput);
  } catch (const std::exception& e) {
    return cli::error(std::string("unexpected: ") + e.what(), cli::kUnexpected);
  } catch (...) {
    return cli::error("unexpected exception", cli::kUnexpected);
  }
}
