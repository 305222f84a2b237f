// `adrc robust FILE [--samples N] [--method M] [--seed S] [--metrics LIST]
// [--case C] [--disturbance D] [--no-analysis] [--no-simulation] [-j N]
// [--shard K/N] [--csv F] [--table F] [--from TABLE] [--worst-case COLUMN
// [--global-evals N] [--local-evals N]] [--out DIR] [--cache DIR] [--json] [-q]`:
// the robust study (a Monte Carlo of the scenario's controllers over its
// [uncertainty]: studies/robust.hpp, docs/robustness.md) with what the
// generic study command (study_command.hpp) does not have: a report on a
// table already run (--from), the worst-case search, the figures and the
// report as JSON. Every sample failed: the report, then exit 3.
#include <optional>
#include <string>

#include "adrc/report/robust_figures.hpp"
#include "adrc/report/robust_report.hpp"
#include "adrc/report/staged_dir.hpp"
#include "adrc/scenario/text_file.hpp"
#include "adrc/studies/robust.hpp"
#include "adrc/studies/worst_case.hpp"
#include "cli_common.hpp"
#include "study_command.hpp"

namespace {

class RobustCommand : public cli::StudyCommand {
 public:
  RobustCommand() : StudyCommand(adrc::report::study_kind("robust")) {}

  void add(CLI::App& sub) override {
    add_study(sub, "scenario file with an [uncertainty] table (TOML, see docs/scenarios.md)");
    sub.add_option("--csv", csv_, "write the samples' table as CSV to this file (- for stdout)");
    sub.add_option("--table", table_, "write the samples' table as JSON to this file (- for stdout)");
    sub.add_option("--from", from_,
                   "report on this table (CSV or JSON, e.g. merged shards) instead of running the samples");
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
  }

  void run() override {
    namespace st = adrc::studies;
    namespace rp = adrc::report;
    const std::string text = adrc::scenario::read_text_file(file_, "scenario");
    std::optional<rp::StagedDir> dir;  // checked before the runs
    if (!out_.empty()) dir.emplace(out_);
    const st::StudyArgs a = args();
    const adrc::scenario::UncertaintySpec spec = st::robust_spec(text, file_, st::robust_overrides(a));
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
      t = run_table(text, a);
    }
    std::optional<st::WorstCaseResult> worst;  // before any output is written
    if (!worst_.empty()) worst = st::worst_case(text, file_, spec, wo, &t);
    const rp::StudyReport r = kind_.report(t, a);
    if (dir) {
      const std::string metrics = a.text("metrics");
      const std::vector<std::string> columns =
          metrics.empty() ? rp::default_robust_columns(t) : rp::robust_columns(t, metrics);
      rp::write_robust_figures(*dir, rp::robust_figure_set(t, st::summarize(t), columns));
      dir->write("samples.csv", st::to_csv(t));
      dir->commit();
    }
    const std::string out = cli::write_table(t, csv_, table_);
    std::string report;
    if (json_) {
      nlohmann::ordered_json j = r.json;
      if (worst) j["worst_case"] = rp::worst_case_json(*worst, spec);
      report = j.dump(2) + "\n";
    } else {
      report = r.text;
      if (worst) report += rp::worst_case_text(*worst, spec);
      for (const std::string* p : {&csv_, &table_})
        if (!p->empty() && *p != "-") report += "wrote " + *p + "\n";
      if (!out_.empty()) report += "figures and samples.csv written to " + out_ + "\n";
    }
    finish(out, report, csv_ == "-" || table_ == "-", t);
  }

 private:
  std::string csv_, table_, from_, worst_, out_;
  std::size_t global_evals_ = 0, local_evals_ = 0;
  bool json_ = false;
};

[[maybe_unused]] const bool registered = cli::register_as<RobustCommand>(
    "robust", 100, std::string(adrc::report::study_kind("robust").kernel.description));

}  // namespace
