// `adrc tune FILE --minimize METRIC | --maximize METRIC --vary KEY=LO..HI[:log] ...
// [--subject-to EXPR] [--case C] [--disturbance D] [--global-evals N]
// [--local-evals N] [--out TUNED.toml] [--history F.csv] [--json]`: the best
// point of the box under the constraints (studies/tune.hpp, docs/tuning.md).
// No feasible point: the report, then exit 3.
#include <string>
#include <vector>

#include "adrc/report/tune_report.hpp"
#include "adrc/scenario/scenario.hpp"
#include "adrc/scenario/text_file.hpp"
#include "adrc/studies/tune.hpp"
#include "command.hpp"

namespace {

namespace st = adrc::studies;

class TuneCommand : public cli::Command {
 public:
  void add(CLI::App& sub) override {
    sub.add_option("FILE", file_, "scenario file (TOML, see docs/scenarios.md)")->required();
    auto* mn = sub.add_option("--minimize", minimize_, "the column to minimize (iae, int_u2, noise_to_u, ...)");
    auto* mx = sub.add_option("--maximize", maximize_, "the column to maximize (disk_margin, ...)");
    mn->excludes(mx);
    sub.add_option("--vary", vary_, "KEY=LO..HI or KEY=LO..HI:log: a numeric path of the file and its box (repeatable)")
        ->required();
    sub.add_option("--subject-to", o_.constraints,
                   "constraints, e.g. \"disk_margin >= 0.5, Ms <= 2, max_abs_u <= 10\" (docs/pareto.md)");
    sub.add_option("--case", o_.case_name, "the Gamma case (needed if the file has several)");
    sub.add_option("--disturbance", o_.disturbance, "the disturbance case (needed if several)");
    sub.add_option("--global-evals", o_.global_evaluations,
                   "evaluations of the global phase (default: 40 per variable, at least 60)");
    sub.add_option("--local-evals", o_.local_evaluations,
                   "evaluations of the local phase (default: 30 per variable, at least 40)");
    sub.add_option("--out", out_, "write the tuned scenario (the file with the best point set) here, atomically");
    sub.add_option("--history", history_, "write every evaluation's row as CSV (or JSON for *.json), atomically");
    sub.add_flag("--json", json_, "print one JSON object instead of text");
  }

  void run() override {
    if (minimize_.empty() && maximize_.empty())
      throw adrc::scenario::ScenarioError("tune: give the objective: --minimize METRIC or --maximize METRIC");
    o_.objective = minimize_.empty() ? maximize_ : minimize_;
    o_.maximize = !maximize_.empty();
    o_.variables.clear();
    for (const std::string& v : vary_) o_.variables.push_back(st::parse_tune_variable(v));
    const std::string text = adrc::scenario::read_text_file(file_, "scenario");
    const st::TuneResult r = st::tune(text, file_, o_);
    if (!history_.empty()) {
      const bool js = history_.size() > 5 && history_.substr(history_.size() - 5) == ".json";
      adrc::scenario::write_text_file(history_, js ? st::to_json(r.history).dump(2) + "\n" : st::to_csv(r.history));
    }
    if (r.feasible && !out_.empty()) adrc::scenario::write_text_file(out_, r.tuned_toml);
    cli::print(json_ ? adrc::report::tune_json(o_, r, r.feasible ? out_ : "").dump(2) + "\n"
                     : adrc::report::tune_text(o_, r, file_, out_, history_));
    if (!r.feasible)
      throw cli::Failure("no feasible point in " + std::to_string(r.evaluations) + " evaluations (" +
                             std::to_string(r.failed_evaluations) + " failed, " +
                             std::to_string(r.infeasible_evaluations) + " violate the constraints)" +
                             (out_.empty() ? "" : "; no tuned scenario written"),
                         cli::kAllFailed);
  }

 private:
  std::string file_, minimize_, maximize_, out_, history_;
  std::vector<std::string> vary_;
  bool json_ = false;
  st::TuneOptions o_;
};

[[maybe_unused]] const bool registered = cli::register_as<TuneCommand>(
    "tune", 90,
    "Find the point of a box of scenario numbers that minimizes (or maximizes) a column of the sweep table under "
    "constraints: NLopt's DIRECT-L, then COBYLA (BOBYQA without constraints); writes the tuned scenario");

}  // namespace
