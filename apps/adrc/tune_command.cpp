#include "tune_command.hpp"

#include <fmt/format.h>

#include <iostream>
#include <list>

#include "adrc/scenario/scenario.hpp"
#include "adrc/scenario/text_file.hpp"
#include "adrc/studies/constraints.hpp"
#include "adrc/report/tune_report.hpp"

TuneCommand& add_tune_command(CLI::App& app) {
  static std::list<TuneCommand> commands;  // stable addresses for CLI11's bindings
  TuneCommand& c = commands.emplace_back();
  c.app = app.add_subcommand(
      "tune",
      "Find the point of a box of scenario numbers that minimizes (or maximizes) a column of the sweep table under "
      "constraints: NLopt's DIRECT-L, then COBYLA (BOBYQA without constraints); writes the tuned scenario");
  c.app->add_option("FILE", c.file, "scenario file (TOML, see docs/scenarios.md)")->required();
  auto* mn = c.app->add_option("--minimize", c.minimize, "the column to minimize (iae, int_u2, noise_to_u, ...)");
  auto* mx = c.app->add_option("--maximize", c.maximize, "the column to maximize (disk_margin, ...)");
  mn->excludes(mx);
  c.app->add_option("--vary", c.vary, "KEY=LO..HI or KEY=LO..HI:log: a numeric path of the file and its box (repeatable)")
      ->required();
  c.app->add_option("--subject-to", c.options.constraints,
                    "constraints, e.g. \"disk_margin >= 0.5, Ms <= 2, max_abs_u <= 10\" (docs/pareto.md)");
  c.app->add_option("--case", c.options.case_name, "the Gamma case (needed if the file has several)");
  c.app->add_option("--disturbance", c.options.disturbance, "the disturbance case (needed if several)");
  c.app->add_option("--global-evals", c.options.global_evaluations,
                    "evaluations of the global phase (default: 40 per variable, at least 60)");
  c.app->add_option("--local-evals", c.options.local_evaluations,
                    "evaluations of the local phase (default: 30 per variable, at least 40)");
  c.app->add_option("--out", c.out, "write the tuned scenario (the file with the best point set) here, atomically");
  c.app->add_option("--history", c.history, "write every evaluation's row as CSV (or JSON for *.json), atomically");
  c.app->add_flag("--json", c.json, "print one JSON object instead of text");
  return c;
}

bool tune_parsed(const TuneCommand& c) { return c.app->parsed(); }

int run_tune_command(TuneCommand& c) {
  namespace st = adrc::studies;
  if (c.minimize.empty() && c.maximize.empty())
    throw adrc::scenario::ScenarioError("tune: give the objective: --minimize METRIC or --maximize METRIC");
  st::TuneOptions& o = c.options;
  o.objective = c.minimize.empty() ? c.maximize : c.minimize;
  o.maximize = !c.maximize.empty();
  o.variables.clear();
  for (const std::string& v : c.vary) o.variables.push_back(st::parse_tune_variable(v));
  const std::string text = adrc::scenario::read_text_file(c.file, "scenario");
  const st::TuneResult r = st::tune(text, c.file, o);
  if (!c.history.empty()) {
    const bool js = c.history.size() > 5 && c.history.substr(c.history.size() - 5) == ".json";
    adrc::scenario::write_text_file(c.history, js ? st::to_json(r.history).dump(2) + "\n" : st::to_csv(r.history));
  }
  if (r.feasible && !c.out.empty()) adrc::scenario::write_text_file(c.out, r.tuned_toml);
  const std::string method = adrc::report::tune_local_method(o);
  std::string out;
  if (c.json) {
    out = adrc::report::tune_json(o, r, r.feasible ? c.out : "").dump(2) + "\n";
  } else {
    out += fmt::format("{}: {} {} over {} parameter{}{}\n", r.history.meta.value("scenario", c.file),
                       o.maximize ? "maximize" : "minimize", r.objective_column, o.variables.size(),
                       o.variables.size() == 1 ? "" : "s",
                       o.constraints.empty() ? "" : ", subject to " + o.constraints);
    for (std::size_t i = 0; i < o.variables.size(); ++i) {
      const st::TuneVariable& v = o.variables[i];
      out += fmt::format("  {} = {} in [{:g}, {:g}]{}\n", v.key, r.x.empty() ? "-" : fmt::format("{:.8g}", r.x[i]),
                         v.lo, v.hi, v.log ? " (log)" : "");
    }
    if (r.feasible) {
      out += fmt::format("  {} = {:.6g}\n", r.objective_column, r.objective);
      if (!o.constraints.empty()) {
        st::Constraints cs = st::parse_constraints(o.constraints, "--subject-to");
        st::check_columns(cs, r.row);
        for (const st::Comparison& cmp : cs.items)
          for (const st::Operand* op : {&cmp.lhs, &cmp.rhs})
            if (op->kind == st::Operand::Kind::column)
              out += fmt::format("  {} = {:.6g}  ({})\n", op->text, r.row.at(op->text).numbers[0], cmp.source);
      }
    }
    out += fmt::format("evaluations: {} (global DIRECT-L {}: {}; local {} {}: {}); {} failed, {} infeasible\n",
                       r.evaluations, r.global_evaluations, r.global_stop, method, r.local_evaluations, r.local_stop,
                       r.failed_evaluations, r.infeasible_evaluations);
    if (r.feasible && !c.out.empty()) out += "wrote " + c.out + "\n";
    if (!c.history.empty()) out += "wrote " + c.history + "\n";
  }
  std::cout << out << std::flush;
  if (!r.feasible) {
    std::cerr << "adrc: error: no feasible point in " << r.evaluations << " evaluations (" << r.failed_evaluations
              << " failed, " << r.infeasible_evaluations << " violate the constraints)"
              << (c.out.empty() ? "" : "; no tuned scenario written") << "\n";
    return 3;
  }
  return std::cout ? 0 : 1;
}
