// `adrc reproduce [--json] [--out DIR] [--no-figures] [--no-write] [--scenarios DIR]`:
// the paper's Tables 1 and 3 and Figs. 1, 2 and 5 (report/reproduce.hpp).
#include <string>

#include "adrc/report/reproduce.hpp"
#include "cli_common.hpp"
#include "command.hpp"

namespace {

class ReproduceCommand : public cli::Command {
 public:
  void add(CLI::App& sub) override {
    o_.out = "adrc-report";
    o_.progress = cli::simulation_progress;
    sub.add_flag("--json", json_,
                 "print {\"table1\": {\"sin\": ..., \"pulse\": ...}, \"table3\": ...} instead of the tables");
    sub.add_option("--out", o_.out, "the report folder (written atomically)")->capture_default_str();
    sub.add_flag("--no-figures", no_figures_, "do not render the PNGs (no gnuplot needed)");
    sub.add_flag("--no-write", no_write_, "print only; write no report folder");
    sub.add_option("--scenarios", o_.scenario_dir,
                   "read paper_case_study.toml and paper_iwp.toml from DIR instead of the built-in copies");
  }

  void run() override {
    o_.figures = !no_figures_;
    if (no_write_) o_.out.clear();
    const adrc::report::Reproduction r = adrc::report::reproduce(o_);
    std::string out = json_ ? r.json.dump(2) + "\n" : r.text;
    if (!json_ && !o_.out.empty())
      out += "Report written to " + o_.out + "/ (README.md, tables.json, traces/, " +
             (o_.figures ? "fig1.png, fig2.png, fig5.png)\n" : "no figures)\n");
    cli::print(out);
  }

 private:
  adrc::report::ReproduceOptions o_;
  bool json_ = false, no_figures_ = false, no_write_ = false;
};

[[maybe_unused]] const bool registered = cli::register_as<ReproduceCommand>(
    "reproduce", 30,
    "Reproduce the paper's Tables 1 and 3 and Figs. 1, 2 and 5: print the tables (paper, ours, difference) and "
    "write a report folder");

}  // namespace
