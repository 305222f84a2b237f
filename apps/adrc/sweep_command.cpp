// `adrc sweep FILE [--vary KEY=SPEC ...] [--combine zip] [--case C] [--disturbance D]
// [--no-analysis] [--no-simulation] [--jobs N] [--csv F] [--json F] [--cache DIR]
// [--shard K/N] [--quiet]`: the scenario at every point of --vary (or of its
// [sweep] table; studies/sweep.hpp, docs/sweeps.md); the result table goes to F
// atomically ("-": stdout). SIGINT/SIGTERM stop the sweep and nothing is written.
#include <iostream>
#include <string>
#include <vector>

#include "adrc/scenario/sweep_spec.hpp"
#include "adrc/scenario/text_file.hpp"
#include "adrc/studies/sweep.hpp"
#include "adrc/studies/kinds.hpp"
#include "cli_common.hpp"
#include "command.hpp"

namespace {

class SweepCommand : public cli::Command {
 public:
  void add(CLI::App& sub) override {
    sub.add_option("FILE", file_, "scenario file (TOML, see docs/scenarios.md)")->required();
    sub.add_option("--vary", vary_,
                   "KEY=SPEC: a numeric path of the file and its values, LO..HI:N[:log] or v1,v2,... "
                   "(repeatable; replaces the file's [sweep] table)");
    sub.add_option("--combine", combine_, "how the --vary axes combine: product or zip")->capture_default_str();
    sub.add_option("--case", opt_.case_name, "only this Gamma case");
    sub.add_option("--disturbance", opt_.disturbance, "only this disturbance case");
    sub.add_flag("--no-analysis", no_analysis_, "skip the loop analysis (margins, peaks, noise gains)");
    sub.add_flag("--no-simulation", no_simulation_, "skip the simulation (time-domain metrics)");
    sub.add_option("--jobs,-j", opt_.jobs, "threads (default: all cores)");
    sub.add_option("--csv", csv_, "write the result table as CSV to this file (- for stdout)");
    sub.add_option("--json", json_, "write the result table as JSON to this file (- for stdout)");
    sub.add_flag("--quiet,-q", quiet_, "no progress on stderr");
    sub.add_option("--cache", opt_.cache,
                   "keep each finished point's rows in this folder, keyed by a hash of its resolved scenario; a "
                   "re-run (after a crash, or sharing points) reads them instead of computing them again");
    sub.add_option("--shard", shard_,
                   "K/N: run only shard K (from 0) of N, points [K P / N, (K + 1) P / N); `adrc merge` joins the "
                   "shards' tables (docs/scaling.md)");
  }

  void run() override {
    namespace sc = adrc::scenario;
    const std::string text = sc::read_text_file(file_);
    sc::SweepSpec spec;
    if (vary_.empty()) {
      spec = sc::parse_sweep_table(text, file_);
    } else {
      for (const std::string& v : vary_) spec.axes.push_back(sc::parse_vary(v));
    }
    if (combine_ != "product" && combine_ != "zip")
      throw cli::Failure("--combine \"" + combine_ + "\": expected \"product\" or \"zip\"", cli::kBadInput);
    if (!vary_.empty())
      spec.combine = combine_ == "zip" ? sc::SweepSpec::Combine::zip : sc::SweepSpec::Combine::product;
    const cli::StudyRun how{adrc::studies::study_kind("sweep"), shard_, !no_analysis_, !no_simulation_, quiet_};
    const adrc::studies::ResultTable t =
        cli::run_study(how, sc::point_count(spec), opt_, [&](const adrc::studies::StudyOptions& o) {
          return adrc::studies::run_sweep(text, file_, spec, o);
        });
    std::string out = cli::write_table(t, csv_, json_);
    const auto fails = adrc::studies::failures(t);
    std::size_t failed = 0;
    for (const auto& f : fails) failed += f.rows;
    std::string summary = t.meta["scenario"].get<std::string>() + ": " +
                          std::to_string(t.meta["last"].get<std::size_t>() - t.meta["first"].get<std::size_t>()) +
                          " points, " + std::to_string(t.rows()) + " rows: " + std::to_string(t.rows() - failed) +
                          " ok, " + std::to_string(failed) + " failed\n";
    for (const auto& f : fails)
      summary += "  " + f.status + ": " + std::to_string(f.rows) + " rows, e.g. " + f.first_reason + "\n";
    for (const std::string* p : {&csv_, &json_})
      if (!p->empty() && *p != "-") summary += "wrote " + *p + "\n";
    if (csv_ == "-" || json_ == "-")
      std::cerr << summary;  // stdout is the table
    else
      out += summary;
    cli::print(out);
    if (t.rows() > 0 && failed == t.rows())
      throw cli::Failure("every row of the sweep failed (reasons above)", cli::kAllFailed);
  }

 private:
  std::string file_, combine_ = "product", csv_, json_, shard_;
  std::vector<std::string> vary_;
  bool no_analysis_ = false, no_simulation_ = false, quiet_ = false;
  adrc::studies::StudyOptions opt_;
};

[[maybe_unused]] const bool registered = cli::register_as<SweepCommand>(
    "sweep", 60,
    "Run the scenario at every point of a parameter sweep (--vary, or its [sweep] table): design, loop analysis "
    "and simulation of each point, one row per point, Gamma case and disturbance case (docs/sweeps.md)");

}  // namespace
