#include "adrc/report/pareto_text.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <set>

#include "adrc/studies/constraints.hpp"

namespace adrc::report {
namespace {

using studies::Column;
using studies::ParetoResult;
using studies::Rejection;
using studies::ResultTable;

std::string cell(const Column& c, std::size_t row) {
  return c.kind == Column::Kind::text ? c.texts[row] : fmt::format("{:g}", c.numbers[row]);
}

// The columns --label names, or the sweep's parameters (the point number if
// there are none), with case and disturbance when they vary along the front.
std::vector<const Column*> label_columns(const ResultTable& t, const ParetoResult& r, const std::string& option) {
  std::vector<const Column*> cols;
  if (!option.empty()) {
    for (const std::string& name : studies::split_column_list(option)) {
      const Column* c = studies::lookup_column(t, name);
      if (!c)
        throw studies::TableError("--label \"" + option + "\": no column \"" + name + "\"; the columns are: " +
                                        studies::column_list(t, Column::Kind::number) + ", " +
                                        studies::column_list(t, Column::Kind::text));
      cols.push_back(c);
    }
    return cols;
  }
  for (const std::string& name : studies::parameter_columns(t)) cols.push_back(&t.at(name));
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

// The columns of the front table: point, the parameters, case, disturbance, the objectives.
std::vector<const Column*> shown_columns(const ResultTable& t, const ParetoResult& r) {
  std::vector<std::string> names = {"point"};
  for (const std::string& p : studies::parameter_columns(t)) names.push_back(p);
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
      parts += fmt::format("{}{} {}", parts.empty() ? "" : ", ", n, studies::rejection_text(why));
  if (!parts.empty()) s += " (" + parts + ")";
  s += "\n";
  for (const Rejection why : {Rejection::where, Rejection::subject_to}) {
    const auto& c = why == Rejection::where ? r.where : r.subject_to;
    if (c.empty()) continue;
    const auto by = r.count_by_comparison(why);
    s += fmt::format("  {} \"{}\":", studies::rejection_text(why), c.expr);
    for (std::size_t k = 0; k < by.size(); ++k) s += fmt::format("{} {} failed {}", k ? ";" : "", c.items[k].source, by[k]);
    s += "\n";
  }
  return s;
}

}  // namespace

ParetoPlot pareto_plot(const ResultTable& t, const ParetoResult& r, const std::string& source, const std::string& label_option) {
  ParetoPlot p;
  const std::string name = t.meta.contains("scenario") ? t.meta["scenario"].get<std::string>() : source;
  p.title = fmt::format("{}: Pareto front, {} of {} candidates", name, r.front.size(), r.candidates.size());
  if (!r.subject_to.empty()) p.title += ", subject to " + r.subject_to.expr;
  for (const auto& o : r.objectives) p.axes.push_back(o.column + (o.maximize ? " (maximized)" : ""));
  const auto cols = label_columns(t, r, label_option);
  std::string names;
  for (const Column* col : cols) names += (names.empty() ? "" : ", ") + col->name;
  if (!cols.empty()) p.label_note = "labels: " + (cols.size() > 1 ? "(" + names + ")" : names);
  const auto point = [&](std::size_t row, bool labelled) {
    ParetoPlot::Point pt;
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

std::string pareto_text(const ResultTable& t, const ParetoResult& r, const std::string& source, const std::string& figure) {
  std::string s = "result table: " + source;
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
  if (!figure.empty()) s += "\nfigure written to " + figure + "\n";
  return s;
}

}  // namespace adrc::report
