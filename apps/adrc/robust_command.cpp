// `adrc robust FILE [--samples N] [--method M] [--seed S] [--case C]
// [--disturbance D] [--no-analysis] [--no-simulation] [-j N] [--shard K/N]
// [--csv F] [--table F] [--from TABLE] [--metrics LIST] [--worst-case COLUMN
// [--global-evals N] [--local-evals N]] [--out DIR] [--cache DIR] [--json] [-q]`:
// a Monte Carlo of the scenario's controllers over its [uncertainty]
// (studies/robust.hpp, docs/robustness.md). Every sample failed: the report,
// then exit 3.
#include <fmt/format.h>

#include <cstdint>
#include <iostream>
#include <optional>
#include <string>

#include "adrc/report/robust_figures.hpp"
#include "adrc/report/robust_report.hpp"
#include "adrc/report/staged_dir.hpp"
#include "adrc/scenario/scenario.hpp"
#include "adrc/scenario/text_file.hpp"
#include "adrc/studies/robust.hpp"
#include "adrc/studies/worst_case.hpp"
#include "adrc/studies/kinds.hpp"
#include "cli_common.hpp"
#include "command.hpp"

namespace {

class RobustCommand : public cli::Command {
 public:
  void add(CLI::App& sub) override {
    sub.add_option("FILE", file_, "scenario file with an [uncertainty] table (TOML, see docs/scenarios.md)")
        ->required();
    sub.add_option("--samples", samples_, "the number of samples (default: the file's)")
        ->check(CLI::Range(std::size_t{1}, adrc::scenario::kMaxSweepPoints));
    sub.add_option("--method", method_, "random, lhs or sobol (default: the file's)");
    seed_option_ = sub.add_option("--seed", seed_, "the seed (default: the file's)");
    sub.add_option("--case", opt_.case_name, "only this Gamma case");
    sub.add_option("--disturbance", opt_.disturbance, "only this disturbance case");
    sub.add_flag("--no-analysis", no_analysis_, "skip the loop analysis (margins, peaks, noise gains)");
    sub.add_flag("--no-simulation", no_simulation_, "skip the simulation (time-domain metrics)");
    sub.add_option("--jobs,-j", opt_.jobs, "threads (default: all cores)");
    sub.add_option("--shard", shard_,
                      "K/N: run only shard K (from 0) of N of the samples; join the --table files with adrc merge "
                      "and report on them with --from");
    sub.add_option("--csv", csv_, "write the samples' table as CSV to this file (- for stdout)");
    sub.add_option("--table", table_, "write the samples' table as JSON to this file (- for stdout)");
    sub.add_option("--from", from_,
                      "report on this table (CSV or JSON, e.g. merged shards) instead of running the samples");
    sub.add_option("--metrics", metrics_,
                      "the columns of the text report, e.g. \"iae, max_abs_u, disk_margin\" (default: IAE, peak "
                      "error, effort, saturation, margins, Ms)");
    sub.add_option("--worst-case", worst_,
                      "then search the uncertainty box for the plant that makes this column worst (NLopt DIRECT-L, "
                      "then BOBYQA from the worse of its best and the worst sample), for one --case and --disturbance");
    sub.add_option("--global-evals", global_evals_,
                      "--worst-case: evaluations of the global phase (default: 40 per parameter, at least 60)");
    sub.add_option("--local-evals", local_evals_,
                      "--worst-case: evaluations of the local phase (default: 30 per parameter, at least 40)");
    sub.add_option("--out", out_,
                      "write, per --metrics column and disturbance case, the empirical CDF of each Gamma case and a "
                      "scatter against the most influential parameter (PNG, gnuplot), and samples.csv, into DIR, "
                      "atomically");
    sub.add_flag("--json", json_, "print the report as one JSON object instead of text");
    sub.add_flag("--quiet,-q", quiet_, "no progress on stderr");
    sub.add_option("--cache", opt_.cache,
                      "keep each finished sample's rows in this folder, keyed by a hash of its resolved scenario; a "
                      "re-run (after a crash, or sharing samples) reads them instead of computing them again");
  }

  void run() override {
    namespace st = adrc::studies;
    const std::string text = adrc::scenario::read_text_file(file_, "scenario");
    std::optional<adrc::report::StagedDir> dir;  // checked before the runs
    if (!out_.empty()) dir.emplace(out_);
    st::RobustOverrides ov;
    ov.samples = samples_;
    ov.method = method_;
    ov.seed_given = seed_option_->count() > 0;
    ov.seed = seed_;
    const adrc::scenario::UncertaintySpec spec = st::robust_spec(text, file_, ov);
    st::WorstCaseOptions wo;  // checked before the Monte Carlo
    if (!worst_.empty()) {
      wo.column = worst_;
      wo.case_name = opt_.case_name;
      wo.disturbance = opt_.disturbance;
      wo.analysis = !no_analysis_;
      wo.simulation = !no_simulation_;
      wo.global_evaluations = global_evals_;
      wo.local_evaluations = local_evals_;
      st::check_worst_case(text, file_, spec, wo);
    }
    st::ResultTable t;
    if (!from_.empty()) {
      t = st::read_table(adrc::scenario::read_text_file(from_, "result table"), from_);
      st::check_robust_table(t, spec, from_);
    } else {
      const cli::StudyRun how{adrc::studies::study_kind("robust"), shard_, !no_analysis_, !no_simulation_, quiet_};
      t = cli::run_study(how, spec.samples, opt_,
                         [&](const st::StudyOptions& o) { return st::run_robust(text, file_, spec, o); });
    }
    std::optional<st::WorstCaseResult> worst;  // before any output is written
    if (!worst_.empty()) worst = st::worst_case(text, file_, spec, wo, &t);
    const st::RobustSummary s = st::summarize(t);
    const std::vector<std::string> columns =
        metrics_.empty() ? adrc::report::default_robust_columns(t) : adrc::report::robust_columns(t, metrics_);
    if (dir) {
      adrc::report::write_robust_figures(*dir, adrc::report::robust_figure_set(t, s, columns));
      dir->write("samples.csv", st::to_csv(t));
      dir->commit();
    }
    std::string out = cli::write_table(t, csv_, table_);
    const bool table_on_stdout = csv_ == "-" || table_ == "-";
    std::string report;
    if (json_) {
      nlohmann::ordered_json j = adrc::report::robust_json(t, s);
      if (worst) j["worst_case"] = adrc::report::worst_case_json(*worst, spec);
      report = j.dump(2) + "\n";
    } else {
      report = adrc::report::robust_text(t, s, columns);
      if (worst) report += adrc::report::worst_case_text(*worst, spec);
    }
    if (!json_)
      for (const std::string* p : {&csv_, &table_})
        if (!p->empty() && *p != "-") report += "wrote " + *p + "\n";
    if (!json_ && !out_.empty()) report += "figures and samples.csv written to " + out_ + "\n";
    if (table_on_stdout)
      std::cerr << report;
    else
      out += report;
    cli::print(out);
    // An unstable or diverged sample is a result; a sample nothing was computed for is not.
    std::size_t failed = 0;
    std::string why;
    for (const auto& f : st::failures(t))
      if (f.status == "invalid" || f.status == "design" || f.status == "analysis") {
        failed += f.rows;
        why += fmt::format("; {}: {} rows, e.g. {}", f.status, f.rows, f.first_reason);
      }
    if (t.rows() > 0 && failed == t.rows())
      throw cli::Failure("no sample of the Monte Carlo could be evaluated" + why, cli::kAllFailed);
  }

 private:
  std::string file_, csv_, table_, from_, metrics_, shard_, method_, worst_, out_;
  std::size_t global_evals_ = 0, local_evals_ = 0, samples_ = 0;
  std::uint64_t seed_ = 0;
  CLI::Option* seed_option_ = nullptr;
  bool json_ = false, quiet_ = false, no_analysis_ = false, no_simulation_ = false;
  adrc::studies::StudyOptions opt_;
};

[[maybe_unused]] const bool registered = cli::register_as<RobustCommand>(
    "robust", 100,
    "Monte Carlo over plant uncertainty ([uncertainty]): each Gamma case's controller, designed for the nominal "
    "plant, analysed and simulated on every sampled plant; statistics, probabilities of instability, divergence "
    "and saturation (docs/robustness.md)");

}  // namespace
