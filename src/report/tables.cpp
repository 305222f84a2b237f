#include "adrc/report/tables.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace adrc::report {
namespace {

// A table of strings, rendered aligned (text) or as GitHub Markdown; the
// first column is left-aligned, the others right-aligned.
struct TextTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;

  std::string text() const {
    std::vector<std::size_t> w(header.size());
    for (std::size_t j = 0; j < header.size(); ++j) w[j] = header[j].size();
    for (const auto& r : rows)
      for (std::size_t j = 0; j < r.size(); ++j) w[j] = std::max(w[j], r[j].size());
    const auto line = [&](const std::vector<std::string>& r) {
      std::string s;
      for (std::size_t j = 0; j < r.size(); ++j)
        s += j == 0 ? fmt::format("{:<{}}", r[j], w[j]) : fmt::format("  {:>{}}", r[j], w[j]);
      return s + "\n";
    };
    std::string s = line(header);
    for (const auto& r : rows) s += line(r);
    return s;
  }

  std::string markdown() const {
    const auto line = [](const std::vector<std::string>& r) {
      std::string s = "|";
      for (const auto& c : r) s += " " + c + " |";
      return s + "\n";
    };
    std::string s = line(header) + "|";
    for (std::size_t j = 0; j < header.size(); ++j) s += j == 0 ? " :--- |" : " ---: |";
    s += "\n";
    for (const auto& r : rows) s += line(r);
    return s;
  }
};

std::string sci(double v) { return fmt::format("{:.4e}", v); }
std::string pct(double v) { return fmt::format("{:+.1f}%", v); }
std::string fixed(double v, int digits) { return fmt::format("{:.{}f}", v, digits); }

const design::LoopPoles& loop(const design::Design& d) { return d.sampled ? *d.sampled : d.continuous; }

std::size_t find_gamma(const studies::ScenarioRun& run, const std::string& name) {
  for (std::size_t g = 0; g < run.scenario.cases.size(); ++g)
    if (run.scenario.cases[g].name == name) return g;
  return run.scenario.cases.size();
}

std::size_t find_disturbance(const studies::ScenarioRun& run, const std::string& name) {
  const auto& ds = run.scenario.simulation->disturbances;
  for (std::size_t k = 0; k < ds.size(); ++k)
    if (ds[k].name == name) return k;
  return ds.size();
}

double ours_value(const studies::ScenarioRun& run, const std::string& metric, const std::string& dist,
                  const std::string& gamma) {
  return scenario::metric_value(run.cell(find_gamma(run, gamma), find_disturbance(run, dist)).result.metrics, metric);
}

// The disturbance columns of a metric, in the scenario's order.
std::vector<std::string> columns(const studies::ScenarioRun& run, const std::string& metric) {
  std::vector<std::string> out;
  const auto it = run.scenario.reference.values.find(metric);
  if (it == run.scenario.reference.values.end()) return out;
  for (const auto& d : run.scenario.simulation->disturbances)
    if (it->second.count(d.name)) out.push_back(d.name);
  return out;
}

const Comparison* find(const std::vector<Comparison>& cs, const std::string& metric, const std::string& dist,
                       const std::string& gamma) {
  for (const auto& c : cs)
    if (c.metric == metric && c.disturbance == dist && c.gamma == gamma) return &c;
  return nullptr;
}

TextTable comparison_grid(const studies::ScenarioRun& run, const std::string& metric) {
  const std::vector<Comparison> cs = compare(run);
  const std::vector<std::string> cols = columns(run, metric);
  TextTable g;
  g.header.push_back("Gamma");
  for (const auto& d : cols)
    for (const char* h : {"paper", "ours", "diff"}) g.header.push_back("d=" + d + " " + h);
  for (const auto& d : cols)
    for (const char* h : {"paper", "ours"}) g.header.push_back("d=" + d + " ratio " + h);
  for (const auto& gc : run.scenario.cases) {
    std::vector<std::string> row{gc.name};
    bool any = false;
    for (const auto& d : cols) {
      if (const Comparison* c = find(cs, metric, d, gc.name)) {
        row.insert(row.end(), {(c->approximate ? "~" : "") + sci(c->paper), sci(c->ours), pct(c->diff_percent)});
        any = true;
      } else {
        row.insert(row.end(), {"-", "-", "-"});
      }
    }
    for (const auto& d : cols) {
      const Comparison* c = find(cs, metric, d, gc.name);
      row.push_back(c && c->paper_ratio ? fixed(*c->paper_ratio, 3) : "-");
      row.push_back(c && c->ours_ratio ? fixed(*c->ours_ratio, 3) : "-");
    }
    if (any) g.rows.push_back(std::move(row));
  }
  return g;
}

TextTable tradeoff_grid(const studies::ScenarioRun& run) {
  TextTable g;
  g.header = {"Gamma", "slowest mode, design model [1/s]"};
  const auto& ds = run.scenario.simulation->disturbances;
  for (const auto& d : ds)
    for (const char* h : {"IAE", "int u^2", "max|u|"}) g.header.push_back("d=" + d.name + " " + h);
  for (std::size_t gi = 0; gi < run.scenario.cases.size(); ++gi) {
    std::vector<std::string> row{run.scenario.cases[gi].name, fixed(loop(run.designs[gi]).slowest_rate, 4)};
    for (std::size_t k = 0; k < ds.size(); ++k) {
      const sim::Metrics& m = run.cell(gi, k).result.metrics;
      row.insert(row.end(), {sci(m["iae"][0]), sci(m["int_u2"][0]), sci(m["max_abs_u"][0])});
    }
    g.rows.push_back(std::move(row));
  }
  return g;
}

}  // namespace

std::vector<Comparison> compare(const studies::ScenarioRun& run) {
  std::vector<Comparison> out;
  const scenario::Reference& ref = run.scenario.reference;
  if (!run.scenario.simulation) return out;
  const std::string first = run.scenario.cases.empty() ? "" : run.scenario.cases.front().name;
  for (const std::string& metric : scenario::metric_names()) {
    const auto mit = ref.values.find(metric);
    if (mit == ref.values.end()) continue;
    const bool approx = std::find(ref.approximate.begin(), ref.approximate.end(), metric) != ref.approximate.end();
    for (const std::string& dist : columns(run, metric)) {
      const auto& by_gamma = mit->second.at(dist);
      const auto base = by_gamma.find(first);
      for (const auto& gc : run.scenario.cases) {
        const auto it = by_gamma.find(gc.name);
        if (it == by_gamma.end()) continue;
        Comparison c;
        c.metric = metric;
        c.disturbance = dist;
        c.gamma = gc.name;
        c.paper = it->second;
        c.ours = ours_value(run, metric, dist, gc.name);
        c.diff_percent = 100.0 * (c.ours - c.paper) / c.paper;
        if (base != by_gamma.end()) {
          c.paper_ratio = c.paper / base->second;
          c.ours_ratio = c.ours / ours_value(run, metric, dist, first);
        }
        c.approximate = approx;
        out.push_back(c);
      }
    }
  }
  return out;
}

namespace {
// One cell of a metric's column in the text table (output/input 0).
std::string metric_cell(const sim::Metrics& m, std::size_t k) {
  const sim::MetricInfo& info = sim::kMetrics[k];
  const double v = m.value[k].at(0);
  if (std::isnan(v)) return "-";  // a step metric without a step
  switch (info.format) {
    case sim::MetricFormat::seconds:  // '>' when not settled by T
      return (info.method == sim::MetricMethod::settling_time && m["settled"].at(0) == 0 ? ">" : "") + fixed(v, 3);
    case sim::MetricFormat::percent: return fixed(100 * v, 2);
    default: return sci(v);
  }
}
}  // namespace

std::string metrics_text(const studies::ScenarioRun& run) {
  const auto& ds = run.scenario.simulation->disturbances;
  // The columns: every metric but the flags, and the step metrics only where
  // some run defines them (a reference that settles, a non-zero change).
  std::vector<bool> shown(sim::kMetricCount, false);
  for (std::size_t j = 0; j < sim::kMetricCount; ++j) {
    if (sim::kMetrics[j].format == sim::MetricFormat::flag) continue;
    for (std::size_t gi = 0; gi < run.scenario.cases.size(); ++gi)
      for (std::size_t k = 0; k < ds.size(); ++k)
        shown[j] = shown[j] || !std::isnan(run.cell(gi, k).result.metrics.value[j].at(0));
  }
  TextTable g;
  g.header = {"Gamma", "d"};
  for (std::size_t j = 0; j < sim::kMetricCount; ++j)
    if (shown[j]) g.header.emplace_back(sim::kMetrics[j].label);
  g.header.push_back("slowest (model) [1/s]");
  for (std::size_t gi = 0; gi < run.scenario.cases.size(); ++gi)
    for (std::size_t k = 0; k < ds.size(); ++k) {
      const sim::Metrics& m = run.cell(gi, k).result.metrics;
      std::vector<std::string> row{run.scenario.cases[gi].name, ds[k].name};
      for (std::size_t j = 0; j < sim::kMetricCount; ++j)
        if (shown[j]) row.push_back(metric_cell(m, j));
      row.push_back(fixed(loop(run.designs[gi]).slowest_rate, 4));
      g.rows.push_back(std::move(row));
    }
  const auto& o = run.scenario.simulation->options;
  const bool sampled = !run.cells.empty() && run.cells.front().result.sampled;
  std::string head = fmt::format("{} ({}): T = {} s, h = {} s, {}, controller {}\n", run.scenario.name,
                                 run.scenario.source, o.T, o.h,
                                 o.integrator == sim::Integrator::rk4 ? "RK4" : "Dormand-Prince",
                                 sampled ? fmt::format("sampled at Ts = {} s", run.cells.front().result.Ts)
                                         : std::string("continuous"));
  return head + g.text() +
         "(metrics of output 0 and input 0; settle: 2% band of the peak unless set; '>' not settled by T)\n";
}

nlohmann::json metrics_json(const studies::ScenarioRun& run) {
  nlohmann::json j;
  j["adrc_version"] = ADRC_VERSION;
  j["scenario"] = run.scenario.name;
  j["source"] = run.scenario.source;
  nlohmann::json cases = nlohmann::json::array();
  const auto& ds = run.scenario.simulation->disturbances;
  for (std::size_t gi = 0; gi < run.scenario.cases.size(); ++gi)
    for (std::size_t k = 0; k < ds.size(); ++k) {
      const sim::Result& r = run.cell(gi, k).result;
      const sim::Metrics& m = r.metrics;
      nlohmann::json c = {{"Gamma", run.scenario.cases[gi].name}, {"disturbance", ds[k].name}};
      for (std::size_t mi = 0; mi < sim::kMetricCount; ++mi) {  // the metric table, in its order
        const sim::MetricInfo& info = sim::kMetrics[mi];
        const std::string name(info.name);
        if (info.method == sim::MetricMethod::settled) {
          std::vector<bool> flags;
          for (double v : m.value[mi]) flags.push_back(v != 0);
          c[name] = flags;
        } else if (info.of == sim::MetricOf::run) {
          c[name] = m.value[mi].at(0);
        } else {
          c[name] = m.value[mi];
        }
      }
      c["steps"] = m.steps;
      c["sampled"] = r.sampled;
      c["slowest_rate"] = loop(run.designs[gi]).slowest_rate;
      cases.push_back(std::move(c));
    }
  j["cases"] = cases;
  return j;
}

std::string comparison_text(const studies::ScenarioRun& run, const std::string& metric, const std::string& title) {
  return title + "\n" + comparison_grid(run, metric).text();
}

std::string comparison_markdown(const studies::ScenarioRun& run, const std::string& metric, const std::string& title) {
  return "### " + title + "\n\n" + comparison_grid(run, metric).markdown();
}

nlohmann::json comparison_json(const studies::ScenarioRun& run, const std::string& metric) {
  nlohmann::json j = nlohmann::json::object();
  for (const Comparison& c : compare(run)) {
    if (c.metric != metric) continue;
    nlohmann::json e = {{"paper", c.paper}, {"ours", c.ours}, {"diff_percent", c.diff_percent}};
    if (c.paper_ratio) e["paper_ratio"] = *c.paper_ratio;
    if (c.ours_ratio) e["ours_ratio"] = *c.ours_ratio;
    if (c.approximate) e["approximate"] = true;
    j[c.disturbance][c.gamma] = e;
  }
  return j;
}

std::string tradeoff_text(const studies::ScenarioRun& run) { return tradeoff_grid(run).text(); }
std::string tradeoff_markdown(const studies::ScenarioRun& run) { return tradeoff_grid(run).markdown(); }

}  // namespace adrc::report
