// `adrc analyze FILE [--case NAME] [--json] [--out DIR]`: margins, sensitivity
// peaks, noise and disturbance gains of each Gamma case's linear loop
// (studies/analyze.hpp, report/loop_report.hpp); --out writes the frequency
// responses (CSV) and the Bode, Nyquist and sensitivity figures into DIR,
// atomically (report/loop_figures.hpp).
#include <optional>
#include <string>

#include "adrc/report/loop_figures.hpp"
#include "adrc/report/loop_report.hpp"
#include "adrc/report/staged_dir.hpp"
#include "adrc/scenario/scenario.hpp"
#include "adrc/studies/analyze.hpp"
#include "command.hpp"

namespace {

class AnalyzeCommand : public cli::Command {
 public:
  void add(CLI::App& sub) override {
    sub.add_option("FILE", file_, "scenario file (TOML, see docs/scenarios.md)")->required();
    sub.add_option("--case", case_, "only this Gamma case");
    sub.add_flag("--json", json_, "print one JSON object instead of text");
    sub.add_option("--out", out_,
                   "write the frequency responses (CSV) and the Bode, Nyquist and sensitivity figures (PNG, "
                   "gnuplot) of each loop into DIR, atomically");
  }

  void run() override {
    const adrc::scenario::Scenario s = adrc::scenario::load_scenario(file_);
    std::optional<adrc::report::StagedDir> dir;  // checked before the analysis
    if (!out_.empty()) dir.emplace(out_);
    const auto cases = adrc::studies::analyze_scenario(s, case_);
    if (dir) {
      adrc::report::write_loop_figures(*dir, s, cases);
      dir->commit();
    }
    std::string out = json_ ? adrc::report::analysis_json(s, cases).dump(2) + "\n" : adrc::report::analysis_text(s, cases);
    if (dir && !json_) out += "figures and data written to " + out_ + "\n";
    cli::print(out);
  }

 private:
  std::string file_, case_, out_;
  bool json_ = false;
};

[[maybe_unused]] const bool registered = cli::register_as<AnalyzeCommand>(
    "analyze", 40,
    "Analyse each Gamma case's linear loop in the frequency domain, continuous and sampled: gain, phase, delay "
    "and disk margins, Ms, Mt, the noise -> u and d -> y gains, the bandwidth");

}  // namespace
