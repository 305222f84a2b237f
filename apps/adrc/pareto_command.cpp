// `adrc pareto RESULTS --minimize A,B[,C] [--subject-to EXPR] [--where EXPR]
// [--json] [--out FIG.png] [--label COLS]`: the Pareto front of a result table
// (studies/pareto.hpp, docs/pareto.md); the text, figure and JSON are report/'s.
#include <string>

#include "adrc/report/pareto_report.hpp"
#include "adrc/report/pareto_text.hpp"
#include "adrc/scenario/text_file.hpp"
#include "adrc/studies/pareto.hpp"
#include "command.hpp"

namespace {

namespace st = adrc::studies;

class ParetoCommand : public cli::Command {
 public:
  void add(CLI::App& sub) override {
    app_ = &sub;
    sub.add_option("RESULTS", results_, "the result table (CSV or JSON, as adrc sweep writes it)")->required();
    sub.add_option("--minimize", minimize_,
                   "2 or 3 objective columns, comma-separated; max:COLUMN maximizes (e.g. iae,int_u2 or "
                   "iae,max:disk_margin)")
        ->required();
    sub.add_option("--subject-to", subject_to_,
                   "constraints every candidate must meet, e.g. \"disk_margin >= 0.5, Ms <= 2\"");
    sub.add_option("--where", where_, "a filter applied first, same grammar, e.g. \"disturbance == sin\"");
    sub.add_flag("--json", json_, "print one JSON object instead of text");
    sub.add_option("--out", out_, "write the figure (PNG, gnuplot) to this file, atomically");
    sub.add_option("--label", label_,
                   "columns that label the front points in the figure, comma-separated (default: the swept "
                   "parameters)");
  }

  void run() override {
    st::ParetoOptions opt;
    opt.objectives = st::parse_objectives(minimize_, "--minimize");
    if (app_->count("--where")) opt.where = st::parse_constraints(where_, "--where");
    if (app_->count("--subject-to")) opt.subject_to = st::parse_constraints(subject_to_, "--subject-to");
    const st::ResultTable t = st::read_table(adrc::scenario::read_text_file(results_, "result table"), results_);
    const st::ParetoResult r = st::pareto_front(t, std::move(opt));
    if (r.front.empty()) throw st::TableError(results_ + ": no candidate row: " + r.rejection_summary());
    if (!out_.empty()) adrc::report::write_pareto_figure(out_, adrc::report::pareto_plot(t, r, results_, label_));
    cli::print(json_ ? adrc::report::pareto_json(t, r, results_, out_).dump(2) + "\n"
                     : adrc::report::pareto_text(t, r, results_, out_));
  }

 private:
  CLI::App* app_ = nullptr;
  std::string results_, minimize_, subject_to_, where_, out_, label_;
  bool json_ = false;
};

[[maybe_unused]] const bool registered = cli::register_as<ParetoCommand>(
    "pareto", 80,
    "The Pareto front of a result table (adrc sweep --csv/--json) over 2 or 3 objectives, its knee, and the rows "
    "rejected by status, filter and constraints (docs/pareto.md)");

}  // namespace
