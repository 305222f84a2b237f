// `adrc run FILE [--csv DIR] [--out DIR] [--json]`: every Gamma case under every
// disturbance case (studies/run.hpp). --out writes the traces and one figure per
// disturbance case (output 0 and input 0, one curve per Gamma case).
#include <optional>
#include <string>
#include <vector>

#include "adrc/report/figures.hpp"
#include "adrc/report/staged_dir.hpp"
#include "adrc/report/tables.hpp"
#include "adrc/report/traces.hpp"
#include "adrc/scenario/scenario.hpp"
#include "adrc/studies/run.hpp"
#include "cli_common.hpp"
#include "command.hpp"

namespace {

namespace rp = adrc::report;

class RunCommand : public cli::Command {
 public:
  void add(CLI::App& sub) override {
    sub.add_option("FILE", file_, "scenario file with a [simulation] table (docs/scenarios.md)")->required();
    sub.add_option("--csv", csv_dir_, "write the traces (t, y, e, ehat, u, d, saturated) as CSV files into DIR");
    sub.add_option("--out", out_dir_,
                   "write the traces and one PNG per disturbance case (output and input, one curve per Gamma "
                   "case; gnuplot) into DIR, atomically");
    sub.add_flag("--json", json_, "print the metrics as one JSON object");
  }

  void run() override {
    adrc::scenario::Scenario s = adrc::scenario::load_scenario(file_);
    const bool record = !csv_dir_.empty() || !out_dir_.empty();
    if (record && s.simulation && s.simulation->options.record_every == 0) s.simulation->options.record_every = 1;
    std::optional<rp::StagedDir> csv, out;  // checked before the runs
    if (!csv_dir_.empty()) csv.emplace(csv_dir_);
    if (!out_dir_.empty()) out.emplace(out_dir_);
    const adrc::studies::ScenarioRun run = adrc::studies::run_scenario(s, record, cli::simulation_progress);
    for (auto* dir : {csv ? &*csv : nullptr, out ? &*out : nullptr})
      if (dir)
        for (const auto& c : run.cells) dir->write(rp::trace_path(run, c), rp::trace_csv(c.result.trace));
    if (out) {
      const adrc::sim::PlantInfo& truth = s.simulation->plant.plant();
      const auto label = [](const adrc::sim::Channel& c, const char* what) {
        return std::string(what) + " " + rp::plain_text(c.name + (c.unit.empty() ? "" : " [" + c.unit + "]"));
      };
      std::vector<rp::FigureSpec> figs;
      for (const auto& d : s.simulation->disturbances)
        figs.push_back({rp::slug(d.name) + ".png", rp::plain_text(s.name + ": d = " + d.name), &run, d.name, 0,
                        label(truth.outputs.at(0), "y ="), label(truth.inputs.at(0), "u =")});
      rp::render_figures(*out, figs);
    }
    if (csv) csv->commit();
    if (out) out->commit();
    std::string text = json_ ? rp::metrics_json(run).dump(2) + "\n" : rp::metrics_text(run);
    if (csv && !json_) text += "traces written to " + csv_dir_ + "\n";
    if (out && !json_) text += "traces and figures written to " + out_dir_ + "\n";
    cli::print(text);
  }

 private:
  std::string file_, csv_dir_, out_dir_;
  bool json_ = false;
};

[[maybe_unused]] const bool registered = cli::register_as<RunCommand>(
    "run", 20,
    "Simulate every Gamma case of a scenario under each disturbance of its [simulation] table and print the "
    "metrics (IAE, ISE, ITAE, peak |e|, settling time, int |u|, int u^2, max |u|, saturation)");

}  // namespace
