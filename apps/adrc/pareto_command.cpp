#include "pareto_command.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <iostream>
#include <list>
#include <set>

#include "adrc/scenario/text_file.hpp"
#include "adrc/report/pareto_figure.hpp"
#include "adrc/studies/pareto.hpp"
#include "adrc/report/pareto_report.hpp"

namespace {

using adrc::studies::Column;
using adrc::studies::ParetoResult;
using adrc::studies::Rejection;
using adrc::studies::ResultTable;

std::string cell(const Column& c, std::size_t row) {
  return c.kind == Column::Kind::text ? c.texts[row] : fmt::format("{:g}", c.numbers[row]);
}

// The columns --label names, or the sweep's parameters (the point number if
// there are none), with case and disturbance when they vary along the front.
std::vector<const Column*> label_columns(const ResultTable& t, const ParetoResult& r, const std::string& option) {
  std::vector<const Column*> cols;
  if (!option.empty()) {
    for (const std::string& name : adrc::studies::split_column_list(option)) {
      const Column* c = adrc::studies::lookup_column(t, name);
      if (!c)
        throw adrc::studies::TableError("--label \"" + option + "\": no column \"" + name + "\"; the columns are: " +
                                        adrc::studies::column_list(t, Column::Kind::number) + ", " +
                                        adrc::studies::column_list(t, Column::Kind::text));
      cols.push_back(c);
    }
    return cols;
  }
  for (const std::string& name : adrc::studies::parameter_columns(t)) cols.push_back(&t.at(name));
  if (cols.empty())
    if (const Column* p = t.find("point")) cols.push_back(p);
  for (const char* name : {"case", "disturbance"}) {
    const Column* c = t.find(name);
    if (!c) continue;
    std::set<std::string> seen;
    for (const std::size_t row : r.front) seen.insert(cell(*c, row));
    if (seen.size() > 1) cols.push_back(c);
  }
  return cols;
}

std::string label(const std::vector<const Column*>& cols, std::size_t row) {
  std::string s;
  for (const Column* c : cols) s += (s.empty() ? "" : ", ") + cell(*c, row);
  return cols.size() > 1 ? "(" + s + ")" : s;
}

adrc::report::ParetoPlot plot(const ResultTable& t, const ParetoResult& r, const ParetoCommand& c) {
  adrc::report::ParetoPlot p;
  const std::string name = t.meta.contains("scenario") ? t.meta["scenario"].get<std::string>() : c.results;
  p.title = fmt::format("{}: Pareto front, {} of {} candidates", name, r.front.size(), r.candidates.size());
  if (!r.subject_to.empty()) p.title += ", subject to " + r.subject_to.expr;
  for (const auto& o : r.objectives) p.axes.push_back(o.column + (o.maximize ? " (maximized)" : ""));
  const auto cols = label_columns(t, r, c.label);
  std::string names;
  for (const Column* col : cols) names += (names.empty() ? "" : ", ") + col->name;
  if (!cols.empty()) p.label_note = "labels: " + (cols.size() > 1 ? "(" + names + ")" : names);
  const auto point = [&](std::size_t row, bool labelled) {
    adrc::report::ParetoPlot::Point pt;
    for (const auto& o : r.objectives) pt.f.push_back(t.at(o.column).numbers[row]);
    if (labelled) pt.label = label(cols, row);
    return pt;
  };
  for (const std::size_t row : r.front) p.front.push_back(point(row, true));
  p.knee = r.knee;
  for (const std::size_t row : r.dominated) p.dominated.push_back(point(row, false));
  for (const auto& x : r.rejected)
    if (x.reason == Rejection::subject_to) p.infeasible.push_back(point(x.row, false));
  return p;
}

// The columns of the front table: point, the parameters, case, disturbance, the objectives.
std::vector<const Column*> shown_columns(const ResultTable& t, const ParetoResult& r) {
  std::vector<std::string> names = {"point"};
  for (const std::string& p : adrc::studies::parameter_columns(t)) names.push_back(p);
  names.insert(names.end(), {"case", "disturbance"});
  for (const auto& o : r.objectives) names.push_back(o.column);
  std::vector<const Column*> cols;
  for (const std::string& n : names)
    if (const Column* c = t.find(n); c && std::find(cols.begin(), cols.end(), c) == cols.end()) cols.push_back(c);
  return cols;
}

std::string rejected_text(const ParetoResult& r) {
  std::string s = fmt::format("rejected: {}", r.rejected.size());
  std::string parts;
  for (const Rejection why : {Rejection::status, Rejection::where, Rejection::subject_to, Rejection::objective})
    if (const std::size_t n = r.count(why))
      parts += fmt::format("{}{} {}", parts.empty() ? "" : ", ", n, adrc::studies::rejection_text(why));
  if (!parts.empty()) s += " (" + parts + ")";
  s += "\n";
  for (const Rejection why : {Rejection::where, Rejection::subject_to}) {
    const auto& c = why == Rejection::where ? r.where : r.subject_to;
    if (c.empty()) continue;
    const auto by = r.count_by_comparison(why);
    s += fmt::format("  {} \"{}\":", adrc::studies::rejection_text(why), c.expr);
    for (std::size_t k = 0; k < by.size(); ++k) s += fmt::format("{} {} failed {}", k ? ";" : "", c.items[k].source, by[k]);
    s += "\n";
  }
  return s;
}

std::string text_report(const ResultTable& t, const ParetoResult& r, const ParetoCommand& c) {
  std::string s = "result table: " + c.results;
  if (t.meta.contains("scenario")) s += " (" + t.meta["scenario"].get<std::string>() + ")";
  s += "\nobjectives:";
  for (std::size_t j = 0; j < r.objectives.size(); ++j)
    s += fmt::format("{} {} {}", j ? "," : "", r.objectives[j].maximize ? "maximize" : "minimize",
                     r.objectives[j].column);
  s += fmt::format("\nrows: {}, candidates: {}, ", r.rows, r.candidates.size()) + rejected_text(r);
  s += fmt::format("front: {} point{}, {} dominated; the knee is marked *\n\n", r.front.size(),
                   r.front.size() == 1 ? "" : "s", r.dominated.size());

  const auto cols = shown_columns(t, r);
  std::vector<std::vector<std::string>> cells(1);
  for (const Column* col : cols) cells[0].push_back(col->name);
  for (const std::size_t row : r.front) {
    cells.emplace_back();
    for (const Column* col : cols) cells.back().push_back(col->kind == Column::Kind::text ? col->texts[row]
                                                                                          : fmt::format("{:.6g}", col->numbers[row]));
  }
  std::vector<std::size_t> width(cols.size(), 0);
  for (const auto& line : cells)
    for (std::size_t j = 0; j < line.size(); ++j) width[j] = std::max(width[j], line[j].size());
  for (std::size_t i = 0; i < cells.size(); ++i) {
    std::string line = i > 0 && i - 1 == r.knee ? "*" : " ";
    for (std::size_t j = 0; j < cells[i].size(); ++j) {
      const bool numeric = cols[j]->kind == Column::Kind::number;
      line += "  " + (numeric ? fmt::format("{:>{}}", cells[i][j], width[j]) : fmt::format("{:<{}}", cells[i][j], width[j]));
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    s += line + "\n";
  }
  if (!c.out.empty()) s += "\nfigure written to " + c.out + "\n";
  return s;
}

}  // namespace

ParetoCommand& add_pareto_command(CLI::App& app) {
  static std::list<ParetoCommand> commands;  // one per app; they outlive the parse
  ParetoCommand& c = commands.emplace_back();
  c.app = app.add_subcommand(
      "pareto",
      "The Pareto front of a result table (adrc sweep --csv/--json) over 2 or 3 objectives, its knee, and the rows "
      "rejected by status, filter and constraints (docs/pareto.md)");
  c.app->add_option("RESULTS", c.results, "the result table (CSV or JSON, as adrc sweep writes it)")->required();
  c.app->add_option("--minimize", c.minimize,
                    "2 or 3 objective columns, comma-separated; max:COLUMN maximizes (e.g. iae,int_u2 or "
                    "iae,max:disk_margin)")
      ->required();
  c.app->add_option("--subject-to", c.subject_to,
                    "constraints every candidate must meet, e.g. \"disk_margin >= 0.5, Ms <= 2\"");
  c.app->add_option("--where", c.where, "a filter applied first, same grammar, e.g. \"disturbance == sin\"");
  c.app->add_flag("--json", c.json, "print one JSON object instead of text");
  c.app->add_option("--out", c.out, "write the figure (PNG, gnuplot) to this file, atomically");
  c.app->add_option("--label", c.label,
                    "columns that label the front points in the figure, comma-separated (default: the swept "
                    "parameters)");
  return c;
}

bool pareto_parsed(const ParetoCommand& c) { return c.app && c.app->parsed(); }

int run_pareto_command(ParetoCommand& c) {
  adrc::studies::ParetoOptions opt;
  opt.objectives = adrc::studies::parse_objectives(c.minimize, "--minimize");
  if (c.app->count("--where")) opt.where = adrc::studies::parse_constraints(c.where, "--where");
  if (c.app->count("--subject-to")) opt.subject_to = adrc::studies::parse_constraints(c.subject_to, "--subject-to");
  const ResultTable t = adrc::studies::read_table(adrc::scenario::read_text_file(c.results, "result table"), c.results);
  const ParetoResult r = adrc::studies::pareto_front(t, std::move(opt));
  if (r.front.empty()) throw adrc::studies::TableError(c.results + ": no candidate row: " + r.rejection_summary());
  if (!c.out.empty()) adrc::report::write_pareto_figure(c.out, plot(t, r, c));
  const std::string out = c.json ? adrc::report::pareto_json(t, r, c.results, c.out).dump(2) + "\n" : text_report(t, r, c);
  std::cout << out << std::flush;
  if (!std::cout) throw std::runtime_error("cannot write to stdout");
  return 0;
}
