#include "adrc/studies/points.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>

#include "adrc/design/loop_analysis.hpp"
#include "adrc/design/loop_outputs.hpp"
#include "adrc/scenario/loop_options.hpp"
#include "adrc/scenario/scenario.hpp"
#include "adrc/scenario/scenario_paths.hpp"
#include "adrc/scenario/true_model.hpp"
#include "adrc/sim/error.hpp"
#include "adrc/sim/simulate.hpp"
#include "adrc/studies/point_cache.hpp"
#include "adrc/studies/pool.hpp"

namespace adrc::studies {
namespace {

using Kind = Column::Kind;

std::string indexed(const std::string& name, std::size_t i, std::size_t n) {
  return n == 1 ? name : name + "[" + std::to_string(i) + "]";
}

// The columns, and which cases and disturbances run, from the base scenario.
struct Layout {
  ResultTable empty;  // the columns
  std::vector<std::size_t> cases, disturbances;  // indices into the scenario's lists
  std::vector<std::string> case_names, disturbance_names;  // theirs (a point cannot change a name)
  std::size_t axes = 0, inputs = 0, outputs = 0, true_inputs = 0;
  bool analysis = false, simulation = false, fixed = false;
  std::string signature;  // what shapes a point's rows besides its scenario (the cache's key)
  std::size_t col_case = 0, col_disturbance = 0, col_status = 0, col_reason = 0, col_loop = 0, col_metric = 0;
};

// The columns of a metric: one per output, per input of the true plant, or one.
std::size_t channels(const sim::MetricInfo& m, const Layout& l) {
  return m.of == sim::MetricOf::output ? l.outputs : m.of == sim::MetricOf::input ? l.true_inputs : 1;
}

Layout make_layout(const scenario::Scenario& s, const PointSet& ps, const StudyOptions& o) {
  Layout l;
  l.analysis = o.analysis;
  l.simulation = o.simulation && s.simulation.has_value();
  if (!l.analysis && !l.simulation)
    throw scenario::ScenarioError(s.source + ": nothing to compute: the loop analysis is off and " +
                            (o.simulation ? "the scenario has no [simulation] table" : "so is the simulation"));
  if (o.case_name.empty()) {
    for (std::size_t i = 0; i < s.cases.size(); ++i) l.cases.push_back(i);
  } else {
    l.cases.push_back(static_cast<std::size_t>(&scenario::find_case(s, o.case_name) - s.cases.data()));
  }
  if (l.simulation) {
    const auto& ds = s.simulation->disturbances;
    for (std::size_t k = 0; k < ds.size(); ++k)
      if (o.disturbance.empty() || ds[k].name == o.disturbance) l.disturbances.push_back(k);
    if (l.disturbances.empty()) {
      std::string names;
      for (const auto& d : ds) names += (names.empty() ? "\"" : ", \"") + d.name + "\"";
      throw scenario::ScenarioError(s.source + ": no disturbance case \"" + o.disturbance + "\"; the cases are " + names);
    }
  } else if (!o.disturbance.empty()) {
    throw scenario::ScenarioError(s.source + ": --disturbance \"" + o.disturbance + "\" given, but " +
                            (s.simulation ? "the simulation is off" : "the scenario has no [simulation] table"));
  }
  for (std::size_t c : l.cases) l.case_names.push_back(s.cases[c].name);
  for (std::size_t k : l.disturbances) l.disturbance_names.push_back(s.simulation->disturbances[k].name);
  l.axes = ps.keys.size();
  l.fixed = !ps.designs.empty();
  l.inputs = static_cast<std::size_t>(s.spec.plant.Bu.cols());
  ResultTable& t = l.empty;
  t.add_column(ps.index, Kind::number);
  for (const std::string& k : ps.keys) t.add_column(k, Kind::number);
  l.col_case = t.columns();
  t.add_column("case", Kind::text);
  l.col_disturbance = t.columns();
  t.add_column("disturbance", Kind::text);
  l.col_status = t.columns();
  t.add_column("status", Kind::text);
  l.col_reason = t.columns();
  t.add_column("reason", Kind::text);
  l.col_loop = t.columns();
  if (l.analysis) {
    design::loop_output_columns(l.inputs, [&](const design::LoopOutputInfo& out, std::size_t i) {
      t.add_column(indexed(std::string(out.name), i, out.of == design::LoopOutputOf::input ? l.inputs : 1),
                   Kind::number);
      if (l.fixed && out.name == "stable") t.add_column("stable_continuous", Kind::number);
    });
  }
  l.col_metric = t.columns();
  if (l.simulation) {
    const sim::PlantInfo& truth = s.simulation->plant.plant();
    l.outputs = truth.outputs.size();
    l.true_inputs = truth.inputs.size();
    for (const sim::MetricInfo& m : sim::kMetrics) {
      const std::size_t n = channels(m, l);
      for (std::size_t i = 0; i < n; ++i) t.add_column(indexed(std::string(m.name), i, n), Kind::number);
    }
    t.add_column("steps", Kind::number);
  }
  t.meta["adrc_version"] = ADRC_VERSION;  // the adrc that computed the rows (shards must agree)
  t.meta["scenario"] = s.name;
  t.meta["source"] = s.source;
  l.signature = std::string("adrc ") + ADRC_VERSION + "\nindex " + ps.index + "\ncases";
  for (const std::string& c : l.case_names) l.signature += " \"" + c + "\"";
  l.signature += "\ndisturbances";
  for (const std::string& d : l.disturbance_names) l.signature += " \"" + d + "\"";
  l.signature += std::string("\nanalysis ") + (l.analysis ? "on" : "off") + "\nsimulation " +
                 (l.simulation ? "on" : "off") + "\ncontroller " + (l.fixed ? "fixed" : "designed") + "\n--\n";
  return l;
}

// stable_continuous: the continuous-time loop's verdict (fixed designs only).
void fill_loop(ResultTable& t, std::size_t row, const Layout& l, const design::LoopAnalysis& a,
               bool stable_continuous) {
  std::size_t c = l.col_loop;
  design::loop_output_columns(l.inputs, [&](const design::LoopOutputInfo& o, std::size_t i) {
    t.set(row, c++, o.value(a, i));
    if (l.fixed && o.name == "stable") t.set(row, c++, stable_continuous ? 1.0 : 0.0);
  });
}

void fill_metrics(ResultTable& t, std::size_t row, const Layout& l, const sim::Metrics& m) {
  std::size_t c = l.col_metric;
  for (std::size_t k = 0; k < sim::kMetricCount; ++k) {
    const std::size_t n = channels(sim::kMetrics[k], l);
    for (std::size_t i = 0; i < n; ++i, ++c)
      if (i < m.value[k].size()) t.set(row, c, m.value[k][i]);
  }
  t.set(row, c, static_cast<double>(m.steps));
}

std::string unstable_reason(const design::LoopAnalysis& a) {
  char buf[160];
  if (a.sampled)
    std::snprintf(buf, sizeof buf, "the sampled closed loop is unstable: spectral radius %.6g >= 1", a.spectral_radius);
  else
    std::snprintf(buf, sizeof buf, "the closed loop is unstable: slowest rate %.6g 1/s >= 0", a.slowest_rate);
  return buf;
}

std::size_t rows_per_point(const Layout& l) {
  return l.cases.size() * (l.simulation ? l.disturbances.size() : 1);
}

// The rows of one point, written into t's rows [row0, row0 + rows_per_point):
// each point has its own rows, so the threads write disjoint cells.
// resolved: the point's scenario text, or why it could not be written (invalid).
void run_rows(ResultTable& t, std::size_t row0, const std::string& source, const PointSet& ps,
              const scenario::SweepPoint& point, std::string_view resolved, const std::string& invalid,
              std::size_t index, const Layout& l);

// The rows of one point, from the cache when it has them.
void run_point(ResultTable& t, std::size_t row0, std::string_view base, const std::string& source,
               const PointSet& ps, std::size_t index, const Layout& l, const PointCache* cache) {
  const scenario::SweepPoint point = ps.at(index);
  std::string text, invalid;
  try {
    if (!point.empty()) text = scenario::set_numeric(base, point, source);
  } catch (const std::exception& e) {
    invalid = e.what();
  }
  const std::string_view resolved = point.empty() ? base : std::string_view(text);
  if (!cache || !invalid.empty()) return run_rows(t, row0, source, ps, point, resolved, invalid, index, l);
  const std::size_t n = rows_per_point(l);
  const std::string key = cache->key(l.signature + std::string(l.fixed ? base : std::string_view()) + "\n--\n" +
                                     std::string(resolved));
  ResultTable rows;
  if (cache->load(key, l.empty, n, rows)) {
    for (std::size_t r = 0; r < n; ++r)
      for (std::size_t c = 0; c < rows.columns(); ++c) {
        const Column& col = rows.column(c);
        if (col.kind == Kind::number)
          t.set(row0 + r, c, col.numbers[r]);
        else
          t.set(row0 + r, c, col.texts[r]);
      }
    for (std::size_t r = 0; r < n; ++r) {  // the identity columns are this run's
      t.set(row0 + r, 0, static_cast<double>(index));
      for (std::size_t a = 0; a < l.axes; ++a) t.set(row0 + r, 1 + a, point[a].second);
    }
    return;
  }
  run_rows(t, row0, source, ps, point, resolved, invalid, index, l);
  std::vector<std::size_t> mine(n);
  for (std::size_t r = 0; r < n; ++r) mine[r] = row0 + r;
  cache->store(key, t.select(mine));
}

// The rows of one point, computed.
void run_rows(ResultTable& t, std::size_t row0, const std::string& source, const PointSet& ps,
              const scenario::SweepPoint& point, std::string_view resolved, const std::string& invalid,
              std::size_t index, const Layout& l) {
  // The parameters first, so that every failure below still leaves them.
  const std::size_t nd = l.simulation ? l.disturbances.size() : 1;
  for (std::size_t r = 0; r < l.cases.size() * nd; ++r) {
    const std::size_t row = row0 + r;
    t.set(row, 0, static_cast<double>(index));
    for (std::size_t a = 0; a < l.axes; ++a) t.set(row, 1 + a, point[a].second);
    t.set(row, l.col_case, l.case_names[r / nd]);
    if (l.simulation) t.set(row, l.col_disturbance, l.disturbance_names[r % nd]);
    t.set(row, l.col_status, std::string("ok"));
  }
  const auto fail = [&](std::size_t first, std::size_t count, const char* status, const std::string& why) {
    for (std::size_t r = first; r < first + count; ++r) {
      t.set(r, l.col_status, std::string(status));
      t.set(r, l.col_reason, why);
    }
  };
  scenario::Scenario s;
  try {
    if (!invalid.empty()) throw scenario::ScenarioError(invalid);
    s = scenario::parse_scenario(resolved, source);
  } catch (const std::exception& e) {
    fail(row0, l.cases.size() * nd, "invalid", e.what());
    return;
  }
  design::PlantModel truth;  // fixed designs: the point's true plant, linear (once per point)
  for (std::size_t ci = 0; ci < l.cases.size(); ++ci) {
    const std::size_t first = row0 + ci * nd;
    design::Design designed;
    if (!l.fixed) {
      try {
        designed = scenario::design_case(s, s.cases.at(l.cases[ci]));
      } catch (const std::exception& e) {
        fail(first, nd, "design", e.what());
        continue;
      }
    }
    const design::Design& d = l.fixed ? ps.designs[l.cases[ci]] : designed;
    const bool sampled =
        d.eso.has_value() && !(s.simulation && s.simulation->options.mode == sim::ControllerMode::continuous);
    bool stable = true;
    std::string why_unstable;
    if (l.analysis) {
      try {
        const design::PlantModel& plant = l.fixed ? truth : s.spec.plant;
        if (l.fixed && truth.A.size() == 0) truth = scenario::true_model(s);
        const design::LoopAnalysis a = design::analyze_loop(plant, d, scenario::loop_options(s, d, sampled));
        const bool continuous = !l.fixed || !sampled ? a.stable : design::is_stable(design::loop_systems(plant, d, {}).closed);
        for (std::size_t k = 0; k < nd; ++k) fill_loop(t, first + k, l, a, continuous);
        stable = a.stable;
        if (!stable) why_unstable = unstable_reason(a);
      } catch (const std::exception& e) {
        fail(first, nd, "analysis", e.what());
        continue;
      }
    }
    for (std::size_t k = 0; k < nd && l.simulation; ++k) {
      try {
        const sim::Result r = sim::simulate(s.simulation->plant, d, scenario::simulation_options(s, l.disturbances[k]));
        fill_metrics(t, first + k, l, r.metrics);
        if (!stable) fail(first + k, 1, "unstable", why_unstable);
      } catch (const std::exception& e) {  // an unstable loop is the reason a run diverges
        if (stable)
          fail(first + k, 1, "simulation", e.what());
        else
          fail(first + k, 1, "unstable", why_unstable + "; the run: " + e.what());
      }
    }
    if (!stable && !l.simulation) fail(first, nd, "unstable", why_unstable);
  }
}

}  // namespace

ResultTable run_points(std::string_view text, const std::string& source, const scenario::Scenario& base,
                       const PointSet& ps, const StudyOptions& o) {
  const std::size_t n = ps.count;
  if (!ps.designs.empty() && ps.designs.size() != base.cases.size())
    throw std::invalid_argument("run_points: " + std::to_string(ps.designs.size()) + " designs for " +
                                std::to_string(base.cases.size()) + " Gamma cases");
  StudyOptions opt = o;
  if (!ps.no_analysis.empty()) opt.analysis = false;
  const Layout layout = make_layout(base, ps, opt);
  const std::size_t first = std::min(o.first, n), last = std::min(o.last, n);
  if (first > last)
    throw scenario::ScenarioError(source + ": point range [" + std::to_string(o.first) + ", " + std::to_string(o.last) +
                            ") is empty");
  const std::size_t total = last - first, per_point = rows_per_point(layout);
  std::optional<PointCache> cache;
  if (!o.cache.empty()) cache.emplace(o.cache);
  ResultTable t = layout.empty;
  for (std::size_t r = 0; r < total * per_point; ++r) t.add_row();
  PoolRun how;
  how.jobs = o.jobs;
  how.cancel = o.cancel;
  how.progress = o.progress;
  // A point's failures are its rows; what throws is not one of them (e.g. out of memory).
  const std::size_t done = parallel_for(
      total, [&](std::size_t i) { run_point(t, i * per_point, text, source, ps, first + i, layout, cache ? &*cache : nullptr); },
      how);
  if (done < total)
    throw StudyCancelled("interrupted after " + std::to_string(done) + " of " + std::to_string(total) + " " +
                         ps.unit);
  for (auto it = ps.meta.begin(); it != ps.meta.end(); ++it) t.meta[it.key()] = it.value();
  if (!ps.no_analysis.empty() && o.analysis) t.meta["analysis"] = ps.no_analysis;
  t.meta["points"] = n;
  t.meta["first"] = first;
  t.meta["last"] = last;
  if (o.shards) t.meta["shards"] = o.shards;
  return t;
}

ResultTable run_points(std::string_view text, const std::string& source, const PointSet& ps,
                       const StudyOptions& o) {
  return run_points(text, source, scenario::parse_scenario(text, source), ps, o);
}

std::vector<FailureCount> failures(const ResultTable& t) {
  std::vector<FailureCount> out;
  const Column* status = t.find("status");
  const Column* reason = t.find("reason");
  if (!status || status->kind != Kind::text) return out;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    const std::string& st = status->texts[r];
    if (st == "ok") continue;
    auto it = std::find_if(out.begin(), out.end(), [&](const FailureCount& f) { return f.status == st; });
    if (it == out.end()) {
      out.push_back({st, 0, reason && reason->kind == Kind::text ? reason->texts[r] : ""});
      it = out.end() - 1;
    }
    ++it->rows;
  }
  return out;
}

}  // namespace adrc::studies
