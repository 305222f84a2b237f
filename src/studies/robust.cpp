#include "adrc/studies/robust.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>
#include <type_traits>
#include <variant>

#include "adrc/design/loop_analysis.hpp"
#include "adrc/design/loop_outputs.hpp"
#include "adrc/scenario/option_names.hpp"
#include "adrc/scenario/scenario.hpp"
#include "adrc/scenario/scenario_paths.hpp"
#include "adrc/scenario/true_model.hpp"
#include "adrc/sim/metrics.hpp"
#include "adrc/studies/kernel.hpp"
#include "adrc/studies/points.hpp"
#include "adrc/studies/sampler.hpp"

namespace adrc::studies {
namespace {

using Kind = Column::Kind;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The sections that make the controller: a sample may not change them.
constexpr const char* kControllerSections[] = {"lq", "observer", "compensator", "limits", "sampling"};

std::string section_of(const std::string& key) { return key.substr(0, key.find_first_of(".[")); }

void check_plant_keys(const scenario::UncertaintySpec& spec, std::string_view text, const std::string& source) {
  const std::vector<std::string> paths = scenario::numeric_paths(text, source);
  for (const scenario::UncertainParameter& p : spec.parameters) {
    const std::string sec = section_of(p.key);
    for (const char* c : kControllerSections)
      if (sec == c)
        throw scenario::ScenarioError(source + ": [uncertainty] parameter \"" + p.key + "\" is in [" + sec +
                                "], a setting of the controller, which adrc robust designs once from the "
                                "nominal scenario; sample the plant or [simulation], and vary the controller "
                                "with adrc sweep");
    const std::string prefix = "plant.parameters.";
    if (p.key.rfind(prefix, 0) == 0) {
      const std::string shadow = "simulation.plant." + p.key.substr(prefix.size());
      if (std::find(paths.begin(), paths.end(), shadow) != paths.end())
        throw scenario::ScenarioError(source + ": [uncertainty] parameter \"" + p.key + "\" does not reach the true plant: " +
                                "[simulation.plant] sets it; sample \"" + shadow + "\" instead");
    }
  }
}

nlohmann::ordered_json distribution_json(const scenario::Distribution& d) {
  nlohmann::ordered_json j;
  std::visit(
      [&](const auto& x) {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, scenario::Uniform>) j["uniform"] = {x.lo, x.hi};
        if constexpr (std::is_same_v<T, scenario::Relative>) j["relative"] = x.r;
        if constexpr (std::is_same_v<T, scenario::LogUniform>) j["loguniform"] = {x.lo, x.hi};
        if constexpr (std::is_same_v<T, scenario::Discrete>) j["values"] = x.values;
        if constexpr (std::is_same_v<T, scenario::Normal>) {
          nlohmann::ordered_json n = {{"mean", x.mean}, {"std", x.std}};
          if (std::isfinite(x.min)) n["min"] = x.min;
          if (std::isfinite(x.max)) n["max"] = x.max;
          j["normal"] = n;
        }
      },
      d);
  return j;
}

// numpy.percentile's "linear": x[(n-1) p] interpolated; an infinite end wins.
double percentile(const std::vector<double>& sorted, double p) {
  const double at = p * static_cast<double>(sorted.size() - 1);
  const std::size_t k = static_cast<std::size_t>(std::floor(at));
  const double f = at - static_cast<double>(k);
  const double a = sorted[k];
  if (f == 0 || k + 1 >= sorted.size()) return a;
  const double b = sorted[k + 1];
  if (a == b || std::isinf(a)) return a == b || a < 0 ? a : b;
  if (std::isinf(b)) return b;
  return a + (b - a) * f;
}

// Average ranks (1-based), ties sharing their mean rank.
std::vector<double> ranks(const std::vector<double>& v) {
  std::vector<std::size_t> order(v.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
  std::vector<double> r(v.size());
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j + 1 < order.size() && v[order[j + 1]] == v[order[i]]) ++j;
    const double mean = 0.5 * static_cast<double>(i + j) + 1;
    for (std::size_t k = i; k <= j; ++k) r[order[k]] = mean;
    i = j + 1;
  }
  return r;
}

// Pearson's correlation of two rank vectors; NaN when either is constant.
double correlation(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  const double mx = std::accumulate(x.begin(), x.end(), 0.0) / n, my = std::accumulate(y.begin(), y.end(), 0.0) / n;
  double sxy = 0, sxx = 0, syy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
    syy += (y[i] - my) * (y[i] - my);
  }
  return sxx > 0 && syy > 0 ? sxy / std::sqrt(sxx * syy) : kNaN;
}

ColumnStats stats(const Column& c, const std::vector<std::size_t>& rows, const Column& index,
                  const std::vector<const Column*>& params) {
  ColumnStats s;
  s.column = c.name;
  std::vector<std::size_t> known;
  for (std::size_t r : rows)
    if (!std::isnan(c.numbers[r])) known.push_back(r);
  s.n = known.size();
  if (known.empty()) {
    s.mean = s.p5 = s.p50 = s.p95 = s.worst = kNaN;
    s.rank_correlation.assign(params.size(), kNaN);
    return s;
  }
  std::vector<double> v;
  for (std::size_t r : known) v.push_back(c.numbers[r]);
  // Neumaier's sum: the mean of 1e7 samples keeps its digits
  double sum = 0, comp = 0;
  for (double x : v) {
    const double t = sum + x;
    comp += std::abs(sum) >= std::abs(x) ? (sum - t) + x : (x - t) + sum;
    sum = t;
  }
  s.mean = std::isfinite(sum) ? (sum + comp) / static_cast<double>(v.size()) : sum;
  std::vector<double> sorted = v;
  std::sort(sorted.begin(), sorted.end());
  s.p5 = percentile(sorted, 0.05);
  s.p50 = percentile(sorted, 0.50);
  s.p95 = percentile(sorted, 0.95);
  const Sense sense = sense_of(c.name);
  if (sense != Sense::none) {
    std::size_t w = 0;
    for (std::size_t i = 1; i < v.size(); ++i)
      if (design::badness(sense, v[i]) > design::badness(sense, v[w])) w = i;
    s.worst = v[w];
    s.worst_sample = index.numbers[known[w]];
  } else {
    s.worst = kNaN;
  }
  const std::vector<double> rv = ranks(v);
  for (const Column* p : params) {
    std::vector<double> pv;
    for (std::size_t r : known) pv.push_back(p->numbers[r]);
    s.rank_correlation.push_back(correlation(ranks(pv), rv));
  }
  return s;
}

}  // namespace

scenario::UncertaintySpec robust_spec(std::string_view text, const std::string& source, const RobustOverrides& o) {
  scenario::UncertaintySpec spec = scenario::parse_uncertainty_table(text, source);
  if (spec.parameters.empty())
    throw scenario::ScenarioError(source + ": no [uncertainty] table: adrc robust needs [[uncertainty.parameter]] "
                                     "entries (docs/robustness.md)");
  if (o.samples > scenario::kMaxSweepPoints)
    throw scenario::ScenarioError("samples = " + std::to_string(o.samples) + ": expected 1 <= N <= " +
                                  std::to_string(scenario::kMaxSweepPoints));
  if (o.samples) spec.samples = o.samples;
  if (!o.method.empty()) {
    const auto m = scenario::parse_option(scenario::kSamplingMethods, o.method);
    if (!m)
      throw scenario::ScenarioError("--method \"" + o.method + "\": expected " + scenario::option_list(scenario::kSamplingMethods));
    spec.method = *m;
  }
  if (o.seed_given) spec.seed = o.seed;
  return spec;
}

PointSet robust_points(std::string_view text, const std::string& source, const scenario::UncertaintySpec& spec) {
  const scenario::Scenario base = scenario::parse_scenario(text, source);
  const auto sampler = std::make_shared<const Sampler>(spec, text, source);
  check_plant_keys(spec, text, source);
  PointSet ps;
  ps.index = "sample";
  ps.unit = "samples";
  for (const scenario::UncertainParameter& p : spec.parameters) ps.keys.push_back(p.key);
  ps.count = sampler->size();
  ps.at = [sampler](std::size_t i) { return sampler->point(i); };
  ps.designs = scenario::design_all(base);
  try {
    const design::PlantModel truth = scenario::true_model(base);
    for (std::size_t i = 0; i < ps.designs.size() && ps.no_analysis.empty(); ++i)
      if (const std::string why = design::loop_refusal(truth, ps.designs[i]); !why.empty())
        ps.no_analysis = "no loop analysis: " + base.source + ": Gamma case \"" + base.cases[i].name + "\": " + why;
  } catch (const scenario::ScenarioError& e) {
    ps.no_analysis = std::string("no loop analysis: ") + e.what();
  }
  ps.meta = robust_meta(spec);
  return ps;
}

nlohmann::ordered_json robust_meta(const scenario::UncertaintySpec& spec) {
  nlohmann::ordered_json params = nlohmann::ordered_json::array();
  for (const scenario::UncertainParameter& p : spec.parameters) {
    nlohmann::ordered_json j = {{"key", p.key}};
    j.update(distribution_json(p.distribution));
    params.push_back(j);
  }
  return {{"uncertainty", params}, {"method", scenario::option_name(scenario::kSamplingMethods, spec.method)}, {"seed", spec.seed}};
}

void check_robust_table(const ResultTable& t, const scenario::UncertaintySpec& spec, const std::string& table_source) {
  nlohmann::ordered_json want = robust_meta(spec);
  want["points"] = spec.samples;
  for (auto it = want.begin(); it != want.end(); ++it) {
    const std::string& key = it.key();
    if (!t.meta.contains(key))
      throw TableError(table_source + ": not a robust table of this scenario: its meta has no \"" + key + "\"");
    if (t.meta[key] != it.value())
      throw TableError(table_source + ": the table's " + key + " (" + t.meta[key].dump() + ") is not the scenario's (" +
                       it.value().dump() + "): its samples are another Monte Carlo's");
  }
}

ResultTable run_robust(std::string_view text, const std::string& source, const scenario::UncertaintySpec& spec,
                       const StudyOptions& o) {
  return run_points(text, source, robust_points(text, source, spec), o);
}

RobustOverrides robust_overrides(const StudyArgs& args) {
  RobustOverrides o;
  o.samples = args.number("samples").value_or(0);
  o.method = args.text("method");
  o.seed_given = args.given("seed");
  o.seed = args.number("seed").value_or(0);
  return o;
}

namespace {

std::size_t kernel_points(std::string_view text, const std::string& source, const StudyArgs& args) {
  return robust_spec(text, source, robust_overrides(args)).samples;
}

ResultTable kernel_run(std::string_view text, const std::string& source, const StudyArgs& args, const StudyOptions& o) {
  return run_robust(text, source, robust_spec(text, source, robust_overrides(args)), o);
}

}  // namespace

const StudyKernel& robust_kernel() {
  using T = StudyParameter::Type;
  static const StudyKernel k{
      "robust", "sample", "samples", "[uncertainty]", "Monte Carlo",
      "Monte Carlo over plant uncertainty ([uncertainty]): each Gamma case's controller, designed for the nominal "
      "plant, analysed and simulated on every sampled plant; statistics, probabilities of instability, divergence "
      "and saturation (docs/robustness.md)",
      {{"samples", T::count, "the number of samples (default: the file's)"},
       {"method", T::text, "random, lhs or sobol (default: the file's)"},
       {"seed", T::integer, "the seed (default: the file's)"},
       {"metrics", T::text,
        "the columns of the text report, e.g. \"iae, max_abs_u, disk_margin\" (default: IAE, peak error, effort, "
        "saturation, margins, Ms)",
        {}, true}},
      // An unstable or diverged sample is a result; a sample nothing was computed for is not.
      {"invalid", "design", "analysis"},
      &kernel_points,
      &kernel_run};
  return k;
}

ColumnTraits column_traits(const std::string& column) {
  const std::string base = column.substr(0, column.find('['));
  if (const design::LoopOutputInfo* o = design::loop_output(base)) return {o->better, o->summary};
  const std::size_t k = sim::metric_index(base);
  if (k < sim::kMetricCount) return {sim::kMetrics[k].better, sim::kMetrics[k].summary};
  if (base == "stable_continuous") return {Sense::higher, false};  // the sweep's verdict on a fixed design's continuous loop
  if (base == "steps") return {Sense::none, false};
  return {};  // a sampled parameter
}

Sense sense_of(const std::string& column) { return column_traits(column).better; }

RobustSummary summarize(const ResultTable& t) {
  const Column* index = t.find("sample");
  const Column* status = t.find("status");
  const Column* cs = t.find("case");
  const Column* ds = t.find("disturbance");
  if (!index || index->kind != Kind::number || !status || status->kind != Kind::text || !cs || !ds ||
      t.column(0).name != "sample")
    throw TableError("not a table of adrc robust: it needs the columns sample, case, disturbance and status");
  RobustSummary out;
  std::vector<const Column*> params;
  std::size_t c = 1;
  for (; c < t.columns() && t.column(c).name != "case"; ++c) {
    out.parameters.push_back(t.column(c).name);
    params.push_back(&t.column(c));
  }
  std::vector<const Column*> numeric;
  for (std::size_t k = c; k < t.columns(); ++k)
    if (t.column(k).kind == Kind::number) numeric.push_back(&t.column(k));
  const auto text = [](const Column* col, std::size_t r) {
    return col->kind == Kind::text ? col->texts[r] : std::string();
  };
  std::vector<std::vector<std::size_t>> members;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    const std::string cn = text(cs, r), dn = text(ds, r);
    auto it = std::find_if(out.groups.begin(), out.groups.end(),
                           [&](const RobustGroup& g) { return g.case_name == cn && g.disturbance == dn; });
    if (it == out.groups.end()) {
      RobustGroup grp;
      grp.case_name = cn;
      grp.disturbance = dn;
      out.groups.push_back(std::move(grp));
      members.emplace_back();
      it = out.groups.end() - 1;
    }
    members[static_cast<std::size_t>(it - out.groups.begin())].push_back(r);
  }
  const Column* stable = t.find("stable");
  const Column* stable_c = t.find("stable_continuous");
  const Column* steps = t.find("steps");
  const Column* sat = t.find("saturated_fraction");
  const Column* radius = t.find("spectral_radius");
  for (std::size_t g = 0; g < out.groups.size(); ++g) {
    RobustGroup& grp = out.groups[g];
    std::size_t unstable = 0, unstable_c = 0, diverged = 0, saturated = 0;
    for (std::size_t r : members[g]) {
      const std::string& st = status->texts[r];
      ++grp.samples;
      if (st == "invalid") ++grp.invalid;
      if (stable && !std::isnan(stable->numbers[r])) {
        ++grp.analysed;
        if (radius && !std::isnan(radius->numbers[r])) grp.sampled = true;
        if (stable->numbers[r] == 0) ++unstable;
        const double sc = stable_c ? stable_c->numbers[r] : stable->numbers[r];
        if (sc == 0) ++unstable_c;
      }
      if (steps && (st == "ok" || st == "unstable" || st == "simulation")) {
        ++grp.simulated;
        if (std::isnan(steps->numbers[r])) ++diverged;
        else if (sat && sat->numbers[r] > 0) ++saturated;
      }
    }
    const auto frac = [](std::size_t a, std::size_t b) { return b ? static_cast<double>(a) / b : kNaN; };
    grp.p_unstable = frac(unstable, grp.analysed);
    grp.p_unstable_continuous = frac(unstable_c, grp.analysed);
    grp.p_diverged = frac(diverged, grp.simulated);
    grp.p_saturated = frac(saturated, grp.simulated);
    for (const Column* col : numeric) grp.columns.push_back(stats(*col, members[g], *index, params));
  }
  return out;
}

}  // namespace adrc::studies
