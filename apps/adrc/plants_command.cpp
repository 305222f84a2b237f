// `adrc plants [--json]`: the builtin plants of the registry (docs/scenarios.md
// holds the same text; report/plant_table.hpp).
#include <string>

#include "adrc/report/plant_table.hpp"
#include "command.hpp"

namespace {

class PlantsCommand : public cli::Command {
 public:
  void add(CLI::App& sub) override { sub.add_flag("--json", json_, "print one JSON array instead"); }
  void run() override {
    cli::print(json_ ? adrc::report::plants_json().dump(2) + "\n" : adrc::report::plants_markdown());
  }

 private:
  bool json_ = false;
};

[[maybe_unused]] const bool registered = cli::register_as<PlantsCommand>(
    "plants", 50,
    "List the builtin plants ([plant] builtin = ...): channels, parameters with units, defaults and ranges "
    "(Markdown)");

}  // namespace
