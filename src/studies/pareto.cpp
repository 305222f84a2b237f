#include "adrc/studies/pareto.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <stdexcept>

namespace adrc::studies {
namespace {

constexpr double kKneeTolerance = 1e-9;  // normalized distance below which a point is on the extremes' line

std::string trim(std::string_view s) {
  const std::size_t a = s.find_first_not_of(" \t");
  if (a == std::string_view::npos) return "";
  return std::string(s.substr(a, s.find_last_not_of(" \t") - a + 1));
}

}  // namespace

std::vector<std::string> split_column_list(std::string_view list) {
  std::vector<std::string> out;
  std::size_t start = 0;
  int depth = 0;
  bool quoted = false;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const char c = list[i];
    if (quoted) {
      if (c == '\\') ++i;
      else if (c == '"') quoted = false;
    } else if (c == '"') {
      quoted = true;
    } else if (c == '[') {
      ++depth;
    } else if (c == ']') {
      depth = std::max(0, depth - 1);
    } else if (c == ',' && depth == 0) {
      out.push_back(trim(list.substr(start, i - start)));
      start = i + 1;
    }
  }
  out.push_back(trim(list.substr(start)));
  return out;
}

std::vector<Objective> parse_objectives(std::string_view list, const std::string& where) {
  const std::string head = fmt::format("{} \"{}\": ", where, list);
  std::vector<Objective> out;
  for (const std::string& item : split_column_list(list)) {
    Objective o;
    o.column = item;
    for (const auto& [prefix, max] : {std::pair{"max:", true}, std::pair{"min:", false}})
      if (item.rfind(prefix, 0) == 0) {
        o.column = trim(std::string_view(item).substr(4));
        o.maximize = max;
      }
    if (o.column.size() >= 2 && o.column.front() == '"' && o.column.back() == '"')
      o.column = o.column.substr(1, o.column.size() - 2);
    if (o.column.empty())
      throw TableError(head + "objective " + std::to_string(out.size() + 1) + " is empty; expected a column name");
    out.push_back(std::move(o));
  }
  if (out.size() < 2 || out.size() > 3)
    throw TableError(head + std::to_string(out.size()) + (out.size() == 1 ? " objective" : " objectives") +
                     "; expected 2 or 3, comma-separated (e.g. iae,int_u2 or iae,max:disk_margin)");
  return out;
}

void resolve_objectives(std::vector<Objective>& objectives, const ResultTable& t) {
  for (Objective& o : objectives) {
    const Column* c = lookup_column(t, o.column);
    if (!c || c->kind != Column::Kind::number)
      throw TableError("objective \"" + o.column + "\": " + (c ? "a text column" : "no such column") +
                       "; the numeric columns are: " + column_list(t, Column::Kind::number));
    o.column = c->name;
  }
}

std::vector<std::size_t> non_dominated(const std::vector<double>& values, std::size_t k) {
  if (k < 2 || k > 3) throw std::invalid_argument("non_dominated: 2 or 3 objectives, not " + std::to_string(k));
  const std::size_t n = values.size() / k;
  const auto at = [&](std::size_t i, std::size_t j) { return values[i * k + j]; };
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  const auto lex_less = [&](std::size_t a, std::size_t b) {
    for (std::size_t j = 0; j < k; ++j)
      if (at(a, j) != at(b, j)) return at(a, j) < at(b, j);
    return false;
  };
  std::stable_sort(order.begin(), order.end(), lex_less);
  // A point is dominated iff an earlier (lexicographically smaller, not equal)
  // point is <= in the other objectives; it suffices to look at the front so
  // far, kept as a staircase: second objective -> least third (0 for k = 2),
  // the third strictly decreasing as the second increases.
  const auto third = [&](std::size_t i) { return k == 3 ? at(i, 2) : 0.0; };
  std::map<double, double> stair;
  std::vector<std::size_t> front;
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i + 1;
    while (j < n && !lex_less(order[i], order[j])) ++j;  // exact duplicates share a verdict
    const double a = at(order[i], 1), b = third(order[i]);
    auto it = stair.upper_bound(a);
    const bool dominated = it != stair.begin() && std::prev(it)->second <= b;
    if (!dominated) {
      front.insert(front.end(), order.begin() + static_cast<std::ptrdiff_t>(i),
                   order.begin() + static_cast<std::ptrdiff_t>(j));
      for (it = stair.lower_bound(a); it != stair.end() && it->second >= b;) it = stair.erase(it);
      stair[a] = b;
    }
    i = j;
  }
  return front;
}

std::size_t knee_point(const std::vector<double>& front_values, std::size_t k) {
  if (k < 2 || k > 3 || front_values.size() < k)
    throw std::invalid_argument("knee_point: a non-empty front of 2 or 3 objectives");
  const std::size_t m = front_values.size() / k;
  std::vector<double> lo(k, std::numeric_limits<double>::infinity()), hi(k, -lo[0]);
  for (std::size_t i = 0; i < m; ++i)
    for (std::size_t j = 0; j < k; ++j) {
      lo[j] = std::min(lo[j], front_values[i * k + j]);
      hi[j] = std::max(hi[j], front_values[i * k + j]);
    }
  const auto norm = [&](std::size_t i, std::size_t j) {
    return hi[j] > lo[j] ? (front_values[i * k + j] - lo[j]) / (hi[j] - lo[j]) : 0.0;
  };
  // Largest score wins, the first of equals.
  const auto best = [&](auto score) {
    std::size_t b = 0;
    for (std::size_t i = 1; i < m; ++i)
      if (score(i) > score(b)) b = i;
    return b;
  };
  const auto utopia = [&](std::size_t i) {
    double d2 = 0;
    for (std::size_t j = 0; j < k; ++j) d2 += norm(i, j) * norm(i, j);
    return -d2;
  };
  if (k == 2) {
    // Signed distance from the line x + y = 1 through the extremes (0, 1) and (1, 0), toward (0, 0).
    const auto line = [&](std::size_t i) { return (1 - norm(i, 0) - norm(i, 1)) / std::sqrt(2.0); };
    const std::size_t b = best(line);
    if (line(b) > kKneeTolerance) return b;
  }
  return best(utopia);
}

const char* rejection_text(Rejection r) {
  switch (r) {
    case Rejection::status: return "not ok";
    case Rejection::where: return "--where";
    case Rejection::subject_to: return "--subject-to";
    case Rejection::objective: return "objective missing";
  }
  return "?";
}

std::size_t ParetoResult::count(Rejection r) const {
  return static_cast<std::size_t>(
      std::count_if(rejected.begin(), rejected.end(), [r](const RejectedRow& x) { return x.reason == r; }));
}

std::vector<std::size_t> ParetoResult::count_by_comparison(Rejection r) const {
  std::vector<std::size_t> n((r == Rejection::where ? where : subject_to).items.size(), 0);
  for (const RejectedRow& x : rejected)
    if (x.reason == r && x.comparison < n.size()) ++n[x.comparison];
  return n;
}

std::string ParetoResult::rejection_summary() const {
  std::string s = fmt::format("of {} rows, {} {} not ok (status)", rows, count(Rejection::status),
                              count(Rejection::status) == 1 ? "is" : "are");
  for (const Rejection r : {Rejection::where, Rejection::subject_to}) {
    const Constraints& c = r == Rejection::where ? where : subject_to;
    if (c.empty()) continue;
    s += fmt::format(", {} \"{}\" removed {}", rejection_text(r), c.expr, count(r));
    const auto by = count_by_comparison(r);
    if (by.size() > 1) {
      s += " (";
      for (std::size_t k = 0; k < by.size(); ++k) s += fmt::format("{}{}: {}", k ? ", " : "", c.items[k].source, by[k]);
      s += ")";
    }
  }
  return s + fmt::format(", {} had a missing (NaN) objective", count(Rejection::objective));
}

ParetoResult pareto_front(const ResultTable& t, ParetoOptions options) {
  ParetoResult r;
  resolve_objectives(options.objectives, t);
  if (!options.where.empty()) check_columns(options.where, t);
  if (!options.subject_to.empty()) check_columns(options.subject_to, t);
  r.objectives = std::move(options.objectives);
  r.where = std::move(options.where);
  r.subject_to = std::move(options.subject_to);
  r.rows = t.rows();
  const std::size_t k = r.objectives.size();
  std::vector<const Column*> cols;
  for (const Objective& o : r.objectives) cols.push_back(&t.at(o.column));
  const Column* status = t.find("status");
  if (status && status->kind != Column::Kind::text) status = nullptr;

  std::vector<double> values;  // of the candidates, minimized sense
  for (std::size_t row = 0; row < t.rows(); ++row) {
    if (status && status->texts[row] != "ok") {
      r.rejected.push_back({row, Rejection::status, 0});
      continue;
    }
    bool rejected = false;
    for (const Rejection why : {Rejection::where, Rejection::subject_to}) {
      const Constraints& c = why == Rejection::where ? r.where : r.subject_to;
      const std::size_t failed = first_failing(c, t, row);
      if (failed == c.items.size()) continue;
      r.rejected.push_back({row, why, failed});
      rejected = true;
      break;
    }
    if (rejected) continue;
    if (std::any_of(cols.begin(), cols.end(), [row](const Column* c) { return std::isnan(c->numbers[row]); })) {
      r.rejected.push_back({row, Rejection::objective, 0});
      continue;
    }
    r.candidates.push_back(row);
    for (std::size_t j = 0; j < k; ++j) values.push_back(r.objectives[j].maximize ? -cols[j]->numbers[row] : cols[j]->numbers[row]);
  }

  const std::vector<std::size_t> front = non_dominated(values, k);
  std::vector<bool> on_front(r.candidates.size(), false);
  std::vector<double> front_values;
  for (const std::size_t i : front) {
    r.front.push_back(r.candidates[i]);
    on_front[i] = true;
    front_values.insert(front_values.end(), values.begin() + static_cast<std::ptrdiff_t>(i * k),
                        values.begin() + static_cast<std::ptrdiff_t>(i * k + k));
  }
  for (std::size_t i = 0; i < r.candidates.size(); ++i)
    if (!on_front[i]) r.dominated.push_back(r.candidates[i]);
  if (!r.front.empty()) r.knee = knee_point(front_values, k);
  return r;
}

std::vector<std::string> parameter_columns(const ResultTable& t) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < t.columns() && t.column(i).name != "point") ++i;
  std::size_t j = i;
  while (j < t.columns() && t.column(j).name != "case") ++j;
  if (j == t.columns()) return out;
  for (std::size_t c = i + 1; c < j; ++c) out.push_back(t.column(c).name);
  return out;
}

}  // namespace adrc::studies
