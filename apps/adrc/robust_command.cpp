#include "robust_command.hpp"

#include <fmt/format.h>

#include <iostream>
#include <algorithm>
#include <cmath>
#include <limits>
#include <list>
#include <optional>

#include "adrc/scenario/scenario.hpp"
#include "adrc/scenario/text_file.hpp"
#include "adrc/report/robust_figures.hpp"
#include "adrc/report/traces.hpp"
#include "adrc/report/robust_report.hpp"
#include "adrc/studies/shard.hpp"
#include "cli_common.hpp"

RobustCommand& add_robust_command(CLI::App& app) {
  static std::list<RobustCommand> commands;  // stable addresses for CLI11's bindings
  RobustCommand& c = commands.emplace_back();
  c.app = app.add_subcommand(
      "robust",
      "Monte Carlo over plant uncertainty ([uncertainty]): each Gamma case's controller, designed for the nominal "
      "plant, analysed and simulated on every sampled plant; statistics, probabilities of instability, divergence "
      "and saturation (docs/robustness.md)");
  c.app->add_option("FILE", c.file, "scenario file with an [uncertainty] table (TOML, see docs/scenarios.md)")
      ->required();
  c.app->add_option("--samples", c.samples, "the number of samples (default: the file's)")
      ->check(CLI::Range(std::size_t{1}, adrc::scenario::kMaxSweepPoints));
  c.app->add_option("--method", c.method, "random, lhs or sobol (default: the file's)");
  c.seed_option = c.app->add_option("--seed", c.seed, "the seed (default: the file's)");
  c.app->add_option("--case", c.options.case_name, "only this Gamma case");
  c.app->add_option("--disturbance", c.options.disturbance, "only this disturbance case");
  c.app->add_flag("--no-analysis", c.no_analysis, "skip the loop analysis (margins, peaks, noise gains)");
  c.app->add_flag("--no-simulation", c.no_simulation, "skip the simulation (time-domain metrics)");
  c.app->add_option("--jobs,-j", c.options.jobs, "threads (default: all cores)");
  c.app->add_option("--shard", c.shard,
                    "K/N: run only shard K (from 0) of N of the samples; join the --table files with adrc merge "
                    "and report on them with --from");
  c.app->add_option("--csv", c.csv, "write the samples' table as CSV to this file (- for stdout)");
  c.app->add_option("--table", c.table, "write the samples' table as JSON to this file (- for stdout)");
  c.app->add_option("--from", c.from,
                    "report on this table (CSV or JSON, e.g. merged shards) instead of running the samples");
  c.app->add_option("--metrics", c.metrics,
                    "the columns of the text report, e.g. \"iae, max_abs_u, disk_margin\" (default: IAE, peak "
                    "error, effort, saturation, margins, Ms)");
  c.app->add_option("--worst-case", c.worst,
                    "then search the uncertainty box for the plant that makes this column worst (NLopt DIRECT-L, "
                    "then BOBYQA from the worse of its best and the worst sample), for one --case and --disturbance");
  c.app->add_option("--global-evals", c.global_evals,
                    "--worst-case: evaluations of the global phase (default: 40 per parameter, at least 60)");
  c.app->add_option("--local-evals", c.local_evals,
                    "--worst-case: evaluations of the local phase (default: 30 per parameter, at least 40)");
  c.app->add_option("--out", c.out,
                    "write, per --metrics column and disturbance case, the empirical CDF of each Gamma case and a "
                    "scatter against the most influential parameter (PNG, gnuplot), and samples.csv, into DIR, "
                    "atomically");
  c.app->add_flag("--json", c.json, "print the report as one JSON object instead of text");
  c.app->add_flag("--quiet,-q", c.quiet, "no progress on stderr");
  c.app->add_option("--cache", c.options.cache,
                    "keep each finished sample's rows in this folder, keyed by a hash of its resolved scenario; a "
                    "re-run (after a crash, or sharing samples) reads them instead of computing them again");
  return c;
}

bool robust_parsed(const RobustCommand& c) { return c.app->parsed(); }

namespace {

// One figure per (column, disturbance case): each Gamma case's samples, and
// the parameter of the largest mean |rank correlation| with the column over
// the cases (the title shows the mean correlation).
std::vector<adrc::report::RobustFigure> figures(const adrc::studies::ResultTable& t,
                                                const adrc::studies::RobustSummary& s,
                                                const std::vector<std::string>& columns) {
  namespace st = adrc::studies;
  std::vector<std::string> disturbances;
  for (const st::RobustGroup& g : s.groups)
    if (std::find(disturbances.begin(), disturbances.end(), g.disturbance) == disturbances.end())
      disturbances.push_back(g.disturbance);
  const st::Column& cs = t.at("case");
  const st::Column& ds = t.at("disturbance");
  const std::string scenario = t.meta.value("scenario", std::string("?"));
  std::vector<adrc::report::RobustFigure> out;
  for (const std::string& d : disturbances)
    for (const std::string& col : columns) {
      adrc::report::RobustFigure f;
      f.stem = adrc::report::slug(d.empty() ? col : col + "_" + d);
      f.title = scenario + ": " + col + (d.empty() ? "" : ", d = " + d);
      f.metric = col;
      // the parameter of the largest mean |rank correlation| over the cases; its mean correlation
      std::vector<double> sum_abs(s.parameters.size(), 0), sum(s.parameters.size(), 0);
      std::size_t cases = 0;
      for (const st::RobustGroup& g : s.groups) {
        if (g.disturbance != d) continue;
        ++cases;
        for (const st::ColumnStats& c : g.columns)
          if (c.column == col)
            for (std::size_t k = 0; k < c.rank_correlation.size() && k < sum.size(); ++k)
              if (!std::isnan(c.rank_correlation[k])) {
                sum_abs[k] += std::abs(c.rank_correlation[k]);
                sum[k] += c.rank_correlation[k];
              }
      }
      f.rank_correlation = std::numeric_limits<double>::quiet_NaN();
      double best = 0;
      for (std::size_t k = 0; k < sum.size(); ++k)
        if (sum_abs[k] > best) {
          best = sum_abs[k];
          f.parameter = s.parameters[k];
          f.rank_correlation = sum[k] / static_cast<double>(cases);
        }
      const st::Column& m = t.at(col);
      const st::Column* p = f.parameter.empty() ? nullptr : &t.at(f.parameter);
      for (const st::RobustGroup& g : s.groups) {
        if (g.disturbance != d) continue;
        adrc::report::RobustFigure::Series series;
        series.label = g.case_name;
        for (std::size_t r = 0; r < t.rows(); ++r)
          if (cs.texts[r] == g.case_name && ds.texts[r] == d) {
            series.metric.push_back(m.numbers[r]);
            if (p) series.parameter.push_back(p->numbers[r]);
          }
        f.series.push_back(std::move(series));
      }
      out.push_back(std::move(f));
    }
  return out;
}

}  // namespace

int run_robust_command(RobustCommand& c) {
  namespace st = adrc::studies;
  const std::string text = adrc::scenario::read_text_file(c.file, "scenario");
  std::optional<adrc::report::StagedDir> dir;  // checked before the runs
  if (!c.out.empty()) dir.emplace(c.out);
  st::RobustOverrides ov;
  ov.samples = c.samples;
  ov.method = c.method;
  ov.seed_given = c.seed_option->count() > 0;
  ov.seed = c.seed;
  const adrc::scenario::UncertaintySpec spec = st::robust_spec(text, c.file, ov);
  st::WorstCaseOptions wo;  // checked before the Monte Carlo
  if (!c.worst.empty()) {
    wo.column = c.worst;
    wo.case_name = c.options.case_name;
    wo.disturbance = c.options.disturbance;
    wo.analysis = !c.no_analysis;
    wo.simulation = !c.no_simulation;
    wo.global_evaluations = c.global_evals;
    wo.local_evaluations = c.local_evals;
    st::check_worst_case(text, c.file, spec, wo);
  }
  st::ResultTable t;
  if (!c.from.empty()) {
    t = st::read_table(adrc::scenario::read_text_file(c.from, "result table"), c.from);
    st::check_robust_table(t, spec, c.from);
  } else {
    int code = 0;
    const cli::StudyRun how{"robust", "samples", c.shard, !c.no_analysis, !c.no_simulation, c.quiet};
    if (!cli::run_study(how, spec.samples, c.options,
                        [&](const st::SweepOptions& o) { return st::run_robust(text, c.file, spec, o); }, t, code))
      return code;
  }
  std::optional<st::WorstCaseResult> worst;  // before any output is written
  if (!c.worst.empty()) worst = st::worst_case(text, c.file, spec, wo, &t);
  const st::RobustSummary s = st::summarize(t);
  const std::vector<std::string> columns =
      c.metrics.empty() ? adrc::report::default_robust_columns(t) : adrc::report::robust_columns(t, c.metrics);
  if (dir) {
    adrc::report::write_robust_figures(*dir, figures(t, s, columns));
    dir->write("samples.csv", st::to_csv(t));
    dir->commit();
  }
  std::string out = cli::write_table(t, c.csv, c.table);
  const bool table_on_stdout = c.csv == "-" || c.table == "-";
  std::string report;
  if (c.json) {
    nlohmann::ordered_json j = adrc::report::robust_json(t, s);
    if (worst) j["worst_case"] = adrc::report::worst_case_json(*worst, spec);
    report = j.dump(2) + "\n";
  } else {
    report = adrc::report::robust_text(t, s, columns);
    if (worst) report += adrc::report::worst_case_text(*worst, spec);
  }
  if (!c.json)
    for (const std::string* p : {&c.csv, &c.table})
      if (!p->empty() && *p != "-") report += "wrote " + *p + "\n";
  if (!c.json && !c.out.empty()) report += "figures and samples.csv written to " + c.out + "\n";
  if (table_on_stdout)
    std::cerr << report;
  else
    out += report;
  std::cout << out << std::flush;
  if (!std::cout) return cli::error("cannot write to stdout", cli::kUnexpected);
  // An unstable or diverged sample is a result; a sample nothing was computed for is not.
  std::size_t failed = 0;
  std::string why;
  for (const auto& f : st::failures(t))
    if (f.status == "invalid" || f.status == "design" || f.status == "analysis") {
      failed += f.rows;
      why += fmt::format("; {}: {} rows, e.g. {}", f.status, f.rows, f.first_reason);
    }
  if (t.rows() > 0 && failed == t.rows())
    return cli::error("no sample of the Monte Carlo could be evaluated" + why, cli::kAllFailed);
  return 0;
}
