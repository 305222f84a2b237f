#include "adrc/studies/worst_case.hpp"

#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <tuple>

#include "adrc/scenario/scenario.hpp"
#include "adrc/scenario/scenario_paths.hpp"
#include "adrc/studies/constraints.hpp"
#include "adrc/studies/sampler.hpp"
#include "nlopt_phase.hpp"

namespace adrc::studies {
namespace {

using detail::PhaseStop;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kSigmas = 3;  // an untruncated normal side is searched to mean +- 3 std

// The unit-cube interval of one parameter: [0, 1] but for a normal's
// untruncated side, cut at mean -+ 3 std (in the truncated CDF).
std::pair<double, double> unit_bounds(const scenario::Distribution& dist) {
  const auto* n = std::get_if<scenario::Normal>(&dist);
  if (!n) return {0.0, 1.0};
  const double lo = std::max(n->min, n->mean - kSigmas * n->std), hi = std::min(n->max, n->mean + kSigmas * n->std);
  const double mass = scenario::normal_mass(*n);
  scenario::Normal below = *n, above = *n;
  below.max = lo;
  above.min = hi;
  return {lo > n->min ? scenario::normal_mass(below) / mass : 0.0, hi < n->max ? 1 - scenario::normal_mass(above) / mass : 1.0};
}

using design::badness;

struct Evaluation {
  std::vector<double> unit;
  double bad = kNaN;  // NaN: undefined (the point failed); +inf: the loop broke
  std::size_t row = 0;
};

class Search {
 public:
  Search(std::string_view text, const std::string& source, const scenario::UncertaintySpec& spec, const PointSet& ps,
         StudyOptions so)
      : text_(text), source_(source), spec_(spec), ps_(ps), so_(std::move(so)) {
    for (const scenario::UncertainParameter& p : spec.parameters)
      nominals_.push_back(std::holds_alternative<scenario::Relative>(p.distribution)
                              ? scenario::numeric_value(text, p.key, source)
                              : 0.0);
  }

  std::vector<double> values(const std::vector<double>& u) const {
    std::vector<double> x;
    for (std::size_t d = 0; d < u.size(); ++d)
      x.push_back(inverse_cdf(spec_.parameters[d].distribution, u[d], nominals_[d]));
    return x;
  }

  // One row: the point's scenario under the fixed controllers.
  ResultTable run(const std::vector<double>& u) const {
    const std::vector<double> x = values(u);
    scenario::SweepPoint point;
    for (std::size_t d = 0; d < x.size(); ++d) point.emplace_back(spec_.parameters[d].key, x[d]);
    PointSet one = ps_;
    one.count = 1;
    one.at = [point](std::size_t) { return point; };
    return run_points(text_, source_, one, so_);
  }

  void set_column(const std::string& column, Sense sense) {
    column_ = column;
    sense_ = sense;
  }

  // The evaluation at u (cached). A new point beyond the phase's budget
  // throws BudgetSpent; a new point that breaks the loop throws Broken.
  const Evaluation& at(const std::vector<double>& u) {
    const std::size_t before = evaluator_.evaluations().size();
    const Evaluation& e = evaluator_.at(
        u, [this](const std::vector<double>& p) { return run(p); },
        [this](const std::vector<double>& p, const ResultTable& r) { return score(p, r); });
    if (evaluator_.evaluations().size() > before && e.bad == kInf) throw PhaseStop::Broken{};
    return e;
  }

  // Keeps r, the row of u, as an evaluation of the column set.
  const Evaluation& record(const std::vector<double>& u, const ResultTable& r) {
    const Evaluation& e =
        evaluator_.record(u, r, [this](const std::vector<double>& p, const ResultTable& row) { return score(p, row); });
    if (e.bad == kInf) throw PhaseStop::Broken{};
    return e;
  }

  void set_budget(std::size_t b) { evaluator_.set_budget(b); }
  const std::vector<Evaluation>& evaluations() const { return evaluator_.evaluations(); }
  const ResultTable& history() const { return evaluator_.history(); }
  std::size_t failed() const { return failed_; }

  // The worst evaluation so far (by bad; the first on a tie), or null.
  const Evaluation* worst() const {
    const Evaluation* w = nullptr;
    for (const Evaluation& e : evaluator_.evaluations())
      if (!std::isnan(e.bad) && (!w || e.bad > w->bad)) w = &e;
    return w;
  }

 private:
  std::string_view text_;
  std::string source_;
  const scenario::UncertaintySpec& spec_;
  const PointSet& ps_;
  StudyOptions so_;
  std::vector<double> nominals_;
  std::string column_;
  Sense sense_ = Sense::lower;
  detail::Evaluator<Evaluation> evaluator_;
  std::size_t failed_ = 0;

  // How bad the row r of u is: NaN for a failed point (counted), +inf when the loop broke.
  Evaluation score(const std::vector<double>& u, const ResultTable& r) {
    Evaluation e;
    e.unit = u;
    const std::string& status = r.at("status").texts.at(0);
    const double v = r.at(column_).numbers.at(0);
    if (status == "unstable" || status == "simulation") {
      e.bad = kInf;
    } else if (status == "ok" && !std::isnan(v)) {
      e.bad = badness(sense_, v);
    } else {
      ++failed_;
    }
    return e;
  }
};

struct CallbackData {
  Search* search;
  PhaseStop* stop;
};

// NLopt minimizes -bad; an undefined point is HUGE_VAL (DIRECT leaves it).
double objective(unsigned n, const double* u, double*, void* data) {
  auto* c = static_cast<CallbackData*>(data);
  return c->stop->guard([&] {
    const Evaluation& e = c->search->at(std::vector<double>(u, u + n));
    return std::isnan(e.bad) ? HUGE_VAL : -e.bad;
  });
}

// One phase, at most `budget` new evaluations; its result code.
std::string phase(nlopt::algorithm a, Search& s, const std::vector<double>& lo, const std::vector<double>& hi,
                  std::vector<double> start, std::size_t budget, bool& broken) {
  if (broken) return "SKIPPED";
  nlopt::opt opt(a, static_cast<unsigned>(lo.size()));
  opt.set_lower_bounds(lo);
  opt.set_upper_bounds(hi);
  opt.set_xtol_rel(1e-4);
  PhaseStop stop;
  CallbackData data{&s, &stop};
  opt.set_min_objective(objective, &data);
  const nlopt::result r = detail::run_phase(opt, s, std::move(start), budget, stop);
  broken = stop.broken;
  return stop.broken ? "UNSTABLE_FOUND" : detail::nlopt_name(r);
}

// The only name of a list, or the one asked for; an error otherwise.
std::string one_of(const std::vector<std::string>& names, const std::string& asked, const char* what,
                   const char* option) {
  if (!asked.empty()) return asked;
  if (names.size() == 1) return names[0];
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "\"" : ", \"") + n + "\"";
  throw scenario::ScenarioError(std::string("--worst-case: the scenario has ") + std::to_string(names.size()) + " " + what +
                          "s (" + list + "): choose one with " + option);
}

// What a search needs before it runs: the options of its one-row runs (the
// case and disturbance chosen), the samples' point set and the unit box.
struct Setup {
  StudyOptions so;
  PointSet ps;
  std::vector<double> lo, hi, centre;
};

Setup setup(std::string_view text, const std::string& source, const scenario::UncertaintySpec& spec,
            const WorstCaseOptions& o) {
  const scenario::Scenario base = scenario::parse_scenario(text, source);
  Setup st;
  st.ps = robust_points(text, source, spec);
  std::vector<std::string> cases, disturbances;
  for (const scenario::GammaCase& c : base.cases) cases.push_back(c.name);
  if (base.simulation && o.simulation)
    for (const scenario::DisturbanceCase& d : base.simulation->disturbances) disturbances.push_back(d.name);
  st.so.case_name = one_of(cases, o.case_name, "Gamma case", "--case");
  st.so.disturbance = disturbances.empty() ? o.disturbance : one_of(disturbances, o.disturbance, "disturbance case",
                                                                    "--disturbance");
  st.so.analysis = o.analysis;
  st.so.simulation = o.simulation;
  st.so.jobs = 1;
  for (const scenario::UncertainParameter& p : spec.parameters) {
    const auto [a, b] = unit_bounds(p.distribution);
    st.lo.push_back(a);
    st.hi.push_back(b);
    st.centre.push_back(0.5 * (a + b));
  }
  return st;
}

// The searched column of the centre's row (whose run also checks the case
// and disturbance), and its sense.
std::pair<std::string, Sense> searched_column(const ResultTable& probe, const std::string& asked) {
  const Column* col = lookup_column(probe, asked);
  if (!col || col->kind != Column::Kind::number)
    throw TableError("--worst-case: \"" + asked + "\" is not a numeric column of the robust table; they are " +
                     column_list(probe, Column::Kind::number));
  const Sense sense = sense_of(col->name);
  if (sense == Sense::none)
    throw TableError("--worst-case: \"" + col->name + "\" has no worse direction (a frequency, a band or a count)");
  return {col->name, sense};
}

}  // namespace

void check_worst_case(std::string_view text, const std::string& source, const scenario::UncertaintySpec& spec,
                      const WorstCaseOptions& o) {
  const Setup st = setup(text, source, spec, o);
  const Search search(text, source, spec, st.ps, st.so);
  searched_column(search.run(st.centre), o.column);
}

WorstCaseResult worst_case(std::string_view text, const std::string& source, const scenario::UncertaintySpec& spec,
                           const WorstCaseOptions& o, const ResultTable* mc) {
  const Setup st = setup(text, source, spec, o);
  Search search(text, source, spec, st.ps, st.so);
  const std::size_t dims = spec.parameters.size();
  const std::vector<double>& lo = st.lo;
  const std::vector<double>& hi = st.hi;
  const std::vector<double>& centre = st.centre;
  const ResultTable probe = search.run(centre);
  WorstCaseResult r;
  std::tie(r.column, r.sense) = searched_column(probe, o.column);
  r.case_name = st.so.case_name;
  r.disturbance = st.so.disturbance;
  search.set_column(r.column, r.sense);
  bool broken = false;
  try {  // the centre is DIRECT's first point: counted in the global phase
    search.record(centre, probe);
  } catch (const PhaseStop::Broken&) {
    broken = true;
  }

  // The Monte Carlo's worst sample of this column, case and disturbance.
  std::vector<double> mc_unit;
  if (mc) {
    const RobustSummary sum = summarize(*mc);
    for (const RobustGroup& g : sum.groups)
      if (g.case_name == r.case_name && g.disturbance == r.disturbance)
        for (const ColumnStats& c : g.columns)
          if (c.column == r.column && c.worst_sample >= 0) {
            r.mc_sample = c.worst_sample;
            r.mc_worst = c.worst;
            mc_unit = Sampler(spec, text, source).unit(static_cast<std::size_t>(c.worst_sample));
          }
  }
  const std::size_t g_budget = o.global_evaluations ? o.global_evaluations : std::max<std::size_t>(60, 40 * dims);
  const std::size_t l_budget = o.local_evaluations ? o.local_evaluations : std::max<std::size_t>(40, 30 * dims);
  r.global_stop = broken ? "UNSTABLE_FOUND"
                         : phase(nlopt::GN_ORIG_DIRECT_L, search, lo, hi, centre, g_budget > 1 ? g_budget - 1 : 1,
                                 broken);
  r.global_evaluations = search.evaluations().size();
  std::vector<double> start = centre;
  if (const Evaluation* w = search.worst()) start = w->unit;
  if (!mc_unit.empty()) {
    try {  // cached if DIRECT saw it; counted in neither phase's budget
      const Evaluation& m = search.at(mc_unit);
      if (!std::isnan(m.bad) && (!search.worst() || m.bad >= search.worst()->bad)) start = mc_unit;
    } catch (const PhaseStop::Broken&) {
      broken = true;
    }
  }
  const std::size_t before_local = search.evaluations().size();
  r.local_stop = phase(nlopt::LN_BOBYQA, search, lo, hi, start, l_budget, broken);
  r.local_evaluations = search.evaluations().size() - before_local;
  r.evaluations = search.evaluations().size();
  r.failed_evaluations = search.failed();
  const Evaluation* w = search.worst();
  if (!w) {
    r.value = kNaN;
    r.status = "failed";
    r.reason = "every evaluated point failed";
    return r;
  }
  r.unit = w->unit;
  r.x = search.values(w->unit);
  r.row = search.history().select({w->row});
  r.value = r.row.at(r.column).numbers[0];
  r.status = r.row.at("status").texts[0];
  r.reason = r.row.at("reason").texts[0];
  if (r.mc_sample >= 0) {
    r.worse_by = w->bad == kInf ? kInf : w->bad - badness(r.sense, r.mc_worst);
    r.worse_by_relative = r.mc_worst != 0 ? r.worse_by / std::abs(r.mc_worst) : kNaN;
  }
  return r;
}

}  // namespace adrc::studies
