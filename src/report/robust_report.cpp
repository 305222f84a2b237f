#include "adrc/design/text.hpp"
#include "adrc/report/robust_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "adrc/studies/constraints.hpp"
#include "adrc/report/study_kinds.hpp"
#include "adrc/studies/pareto.hpp"

namespace adrc::report {
namespace {

using json = nlohmann::ordered_json;

std::string base_name(const std::string& c) { return c.substr(0, c.find('[')); }

const studies::ColumnStats* find_stats(const studies::RobustGroup& g, const std::string& column) {
  for (const studies::ColumnStats& c : g.columns)
    if (c.column == column) return &c;
  return nullptr;
}

std::string probability(double p) { return std::isnan(p) ? "-" : fmt::format("{:.4g}", p); }

}  // namespace

std::vector<std::string> default_robust_columns(const studies::ResultTable& t) {
  std::vector<std::string> out;
  for (const studies::Column& c : t.all())
    if (c.kind == studies::Column::Kind::number)
      if (studies::column_traits(c.name).summary) out.push_back(c.name);
  return out;
}

std::vector<std::string> robust_columns(const studies::ResultTable& t, const std::string& list) {
  std::vector<std::string> out;
  for (const std::string& name : studies::split_column_list(list)) {
    std::vector<std::string> channels;
    for (const studies::Column& c : t.all())
      if (c.kind == studies::Column::Kind::number && c.name != name && base_name(c.name) == name) channels.push_back(c.name);
    if (!channels.empty() && !t.find(name)) {
      out.insert(out.end(), channels.begin(), channels.end());
      continue;
    }
    const studies::Column* c = studies::lookup_column(t, name);
    if (!c || c->kind != studies::Column::Kind::number)
      throw studies::TableError("--metrics: \"" + name + "\" is not a numeric column of the table; the numeric columns are " +
                       studies::column_list(t, studies::Column::Kind::number));
    out.push_back(c->name);
  }
  return out;
}

std::string most_influential(const studies::RobustSummary& s, const studies::ColumnStats& c, double* rho) {
  std::string best;
  double r = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t k = 0; k < c.rank_correlation.size() && k < s.parameters.size(); ++k) {
    const double v = c.rank_correlation[k];
    if (!std::isnan(v) && (std::isnan(r) || std::abs(v) > std::abs(r))) {
      r = v;
      best = s.parameters[k];
    }
  }
  if (rho) *rho = r;
  return best;
}

json robust_json(const studies::ResultTable& t, const studies::RobustSummary& s) {
  json j;
  j["adrc_version"] = ADRC_VERSION;
  const json& m = t.meta;
  for (const char* k : {"scenario", "source"}) j[k] = m.contains(k) ? m[k] : json(nullptr);
  j["samples"] = m.contains("points") ? m["points"] : json(nullptr);
  for (const char* k : {"first", "last", "method", "seed", "uncertainty"}) j[k] = m.contains(k) ? m[k] : json(nullptr);
  if (m.contains("analysis")) j["analysis"] = m["analysis"];
  json cases = json::array();
  for (const studies::RobustGroup& g : s.groups) {
    json c = {{"case", g.case_name},          {"disturbance", g.disturbance},
              {"samples", g.samples},         {"invalid", g.invalid},
              {"analysed", g.analysed},       {"sampled", g.sampled},
              {"p_unstable", studies::json_number(g.p_unstable)},
              {"p_unstable_continuous", studies::json_number(g.p_unstable_continuous)},
              {"simulated", g.simulated},     {"p_diverged", studies::json_number(g.p_diverged)},
              {"p_saturated", studies::json_number(g.p_saturated)}};
    json cols = json::object();
    for (const studies::ColumnStats& st : g.columns) {
      json rc = json::object();
      for (std::size_t k = 0; k < st.rank_correlation.size() && k < s.parameters.size(); ++k)
        rc[s.parameters[k]] = studies::json_number(st.rank_correlation[k]);
      const std::string inf = most_influential(s, st);
      cols[st.column] = {{"n", st.n},
                         {"mean", studies::json_number(st.mean)},
                         {"p5", studies::json_number(st.p5)},
                         {"p50", studies::json_number(st.p50)},
                         {"p95", studies::json_number(st.p95)},
                         {"worst", studies::json_number(st.worst)},
                         {"worst_sample", st.worst_sample < 0 ? json(nullptr) : json(st.worst_sample)},
                         {"rank_correlation", rc},
                         {"most_influential", inf.empty() ? json(nullptr) : json(inf)}};
    }
    c["columns"] = cols;
    cases.push_back(std::move(c));
  }
  j["cases"] = cases;
  return j;
}

std::string robust_text(const studies::ResultTable& t, const studies::RobustSummary& s, const std::vector<std::string>& columns) {
  const json& m = t.meta;
  const auto meta = [&](const char* k) { return m.contains(k) ? m[k].dump() : std::string("?"); };
  std::string out = fmt::format("{}: {} samples", m.contains("scenario") ? m["scenario"].get<std::string>() : "?",
                                meta("points"));
  if (m.contains("method")) out += fmt::format(" ({}, seed {})", m["method"].get<std::string>(), meta("seed"));
  if (m.contains("first") && m.contains("last") && m.contains("points") && m["last"] != m["points"])
    out += fmt::format(", of which [{}, {}) here", meta("first"), meta("last"));
  out += fmt::format(", {} uncertain parameter{}\n", s.parameters.size(), s.parameters.size() == 1 ? "" : "s");
  if (m.contains("uncertainty"))
    for (const json& p : m["uncertainty"]) {
      json d = p;
      d.erase("key");
      out += fmt::format("  {}: {}\n", p["key"].get<std::string>(), d.dump());
    }
  if (m.contains("analysis") && m["analysis"].is_string()) out += "  " + m["analysis"].get<std::string>() + "\n";
  std::size_t width = 6;
  for (const std::string& c : columns) width = std::max(width, c.size());
  for (const studies::RobustGroup& g : s.groups) {
    out += fmt::format("\ncase \"{}\"", g.case_name);
    if (!g.disturbance.empty()) out += fmt::format(", disturbance \"{}\"", g.disturbance);
    out += fmt::format(": {} samples", g.samples);
    if (g.invalid) out += fmt::format(", {} refused (invalid)", g.invalid);
    out += "\n";
    if (g.analysed) {
      out += fmt::format("  P(unstable) = {} of {} analysed", probability(g.p_unstable), g.analysed);
      if (g.sampled) out += fmt::format(" (the sampled loop; the continuous-time loop: {})",
                                        probability(g.p_unstable_continuous));
      out += "\n";
    }
    if (g.simulated)
      out += fmt::format("  P(diverged) = {}, P(saturated) = {} of {} runs\n", probability(g.p_diverged),
                         probability(g.p_saturated), g.simulated);
    std::string head = fmt::format("  {:<{}}  {:>10} {:>10} {:>10} {:>10} {:>10} {:>7}  {}\n", "column", width,
                                   "mean", "p5", "p50", "p95", "worst", "sample", "most influential (rank corr.)");
    std::string body;
    for (const std::string& c : columns) {
      const studies::ColumnStats* st = find_stats(g, c);
      if (!st || st->n == 0) continue;
      double rho = 0;
      const std::string inf = most_influential(s, *st, &rho);
      body += fmt::format("  {:<{}}  {:>10} {:>10} {:>10} {:>10} {:>10} {:>7}  {}\n", c, width, text::or_dash(st->mean, 4),
                          text::or_dash(st->p5, 4), text::or_dash(st->p50, 4), text::or_dash(st->p95, 4), text::or_dash(st->worst, 4),
                          st->worst_sample < 0 ? "-" : fmt::format("{}", st->worst_sample),
                          inf.empty() ? "-" : fmt::format("{} ({:+.2f})", inf, rho));
    }
    if (!body.empty()) out += head + body;
  }
  return out;
}

namespace {

const char* sense_name(studies::Sense s) {
  return s == studies::Sense::higher ? "smallest" : s == studies::Sense::magnitude ? "largest |value|" : "largest";
}

}  // namespace

json worst_case_json(const studies::WorstCaseResult& w, const scenario::UncertaintySpec& spec) {
  json params = json::object();
  for (std::size_t d = 0; d < w.x.size() && d < spec.parameters.size(); ++d)
    params[spec.parameters[d].key] = studies::json_number(w.x[d]);
  json unit = json::array();
  for (double u : w.unit) unit.push_back(studies::json_number(u));
  json j = {{"column", w.column}, {"case", w.case_name},   {"disturbance", w.disturbance},
            {"sense", sense_name(w.sense)}, {"status", w.status}, {"reason", w.reason},
            {"value", studies::json_number(w.value)}, {"parameters", params}, {"unit", unit}};
  j["monte_carlo"] = w.mc_sample < 0 ? json(nullptr)
                                     : json{{"sample", w.mc_sample},
                                            {"worst", studies::json_number(w.mc_worst)},
                                            {"worse_by", studies::json_number(w.worse_by)},
                                            {"worse_by_relative", studies::json_number(w.worse_by_relative)}};
  j["evaluations"] = {{"total", w.evaluations},
                      {"global", w.global_evaluations},
                      {"local", w.local_evaluations},
                      {"failed", w.failed_evaluations}};
  j["stop"] = {{"global", w.global_stop}, {"local", w.local_stop}};
  return j;
}

std::string worst_case_text(const studies::WorstCaseResult& w, const scenario::UncertaintySpec& spec) {
  std::string out = fmt::format("\nworst case of {} ({}), case \"{}\"", w.column, sense_name(w.sense), w.case_name);
  if (!w.disturbance.empty()) out += fmt::format(", disturbance \"{}\"", w.disturbance);
  out += ":\n";
  if (w.status == "failed") return out + "  every evaluated point failed\n";
  for (std::size_t d = 0; d < w.x.size() && d < spec.parameters.size(); ++d)
    out += fmt::format("  {} = {:.8g}\n", spec.parameters[d].key, w.x[d]);
  if (w.status == "unstable" || w.status == "simulation")
    out += fmt::format("  the loop breaks there ({}): {}\n", w.status, w.reason);
  else
    out += fmt::format("  {} = {:.6g}\n", w.column, w.value);
  if (w.mc_sample >= 0) {
    out += fmt::format("  the Monte Carlo's worst: {:.6g} at sample {}; the search's is worse by {:.4g}", w.mc_worst,
                       w.mc_sample, w.worse_by);
    if (std::isfinite(w.worse_by_relative)) out += fmt::format(" ({:+.3g}%)", 100 * w.worse_by_relative);
    out += "\n";
  }
  out += fmt::format("  evaluations: {} (global DIRECT-L {}: {}; local BOBYQA {}: {}); {} failed\n", w.evaluations,
                     w.global_evaluations, w.global_stop, w.local_evaluations, w.local_stop, w.failed_evaluations);
  return out;
}

}  // namespace adrc::report

namespace adrc::report {

StudyReport robust_report(const studies::ResultTable& t, const studies::StudyArgs& args) {
  const studies::RobustSummary s = studies::summarize(t);
  const std::string metrics = args.text("metrics");
  const std::vector<std::string> columns = metrics.empty() ? default_robust_columns(t) : robust_columns(t, metrics);
  return {robust_text(t, s, columns), robust_json(t, s)};
}

}  // namespace adrc::report
