// adrc: the command-line tool. Thin: parse the arguments, call the library,
// print. The whole output is built in memory and printed at the end, so an
// error never leaves a partial report (or partial JSON) on stdout.
//
// Exit codes: 0 success; 2 bad input (scenario or design error, missing file,
// usage error); 1 anything unexpected.
#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>
#include <string>

#include "adrc/design/error.hpp"
#include "adrc/io/design_report.hpp"
#include "adrc/io/scenario.hpp"

// The project version (CMakeLists.txt project(VERSION)); a CLI test checks
// that the two agree.
// ADRC_VERSION comes from the project version (apps/adrc/CMakeLists.txt).

namespace {

constexpr int kBadInput = 2;
constexpr int kUnexpected = 1;

int error(const std::string& message, int code) {
  std::cout.flush();
  std::cerr << "adrc: error: " << message << "\n";
  return code;
}

int run_design(const std::string& file, bool json) {
  const adrc::io::Scenario s = adrc::io::load_scenario(file);
  const auto designs = adrc::io::design_all(s);
  const std::string out =
      json ? adrc::io::render_json(s, designs) + "\n" : adrc::io::render_text(s, designs);
  std::cout << out << std::flush;
  return std::cout ? 0 : error("cannot write to stdout", kUnexpected);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "adrc: Active Disturbance Rejection Control design, after Kang, Paek & Rim (2022),\n"
      "\"A Novel Design of Disturbance Compensator in ADRC\".",
      "adrc"};
  app.set_version_flag("--version", std::string("adrc ") + ADRC_VERSION);
  app.require_subcommand(1);

  std::string file;
  bool json = false;
  CLI::App* design = app.add_subcommand(
      "design",
      "Design every Gamma case of a scenario file: K_LQ, L, F (G), observer and closed-loop poles, checks "
      "and warnings");
  design->add_option("FILE", file, "scenario file (TOML, see docs/scenarios.md)")->required();
  design->add_flag("--json", json, "print one JSON object instead of text");

  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help, --help-all, --version
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return error(std::string(e.what()) + "\nRun with --help for more information.", kBadInput);
  }

  try {
    if (design->parsed()) return run_design(file, json);
    return error("no subcommand given", kBadInput);
  } catch (const adrc::io::ScenarioError& e) {
    return error(e.what(), kBadInput);
  } catch (const adrc::design::DesignError& e) {
    return error(e.what(), kBadInput);
  } catch (const std::exception& e) {
    return error(std::string("unexpected: ") + e.what(), kUnexpected);
  } catch (...) {
    return error("unexpected exception", kUnexpected);
  }
}
