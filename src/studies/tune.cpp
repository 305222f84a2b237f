#include "adrc/studies/tune.hpp"

#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <map>

#include "adrc/scenario/scenario.hpp"
#include "adrc/scenario/scenario_paths.hpp"
#include "adrc/studies/constraints.hpp"
#include "adrc/studies/sweep.hpp"
#include "nlopt_phase.hpp"

namespace adrc::studies {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

// One evaluation: the row of the point, and what the optimizer sees.
struct Evaluation {
  std::vector<double> search;    // the search point (log10 for log variables)
  std::size_t row = 0;           // in the history
  bool ok = false;               // status "ok" and a finite objective
  double f = kInf;               // the objective, negated when maximizing; +inf if not ok
  std::vector<double> g;         // the constraints' violations (<= 0 holds)
  bool feasible() const {
    return ok && std::all_of(g.begin(), g.end(), [](double v) { return v <= 0; });
  }
  double total_violation() const {
    double s = 0;
    for (double v : g) s += std::max(v, 0.0);
    return s;
  }
};

class Problem {
 public:
  Problem(std::string_view text, const std::string& source, const TuneOptions& o)
      : text_(text), source_(source), o_(o) {
    if (o.variables.empty())
      throw scenario::ScenarioError(source + ": tune needs a free parameter: give at least one --vary KEY=LO..HI");
    for (std::size_t i = 0; i < o.variables.size(); ++i)
      for (std::size_t j = 0; j < i; ++j)
        if (o.variables[i].key == o.variables[j].key)
          throw scenario::ScenarioError("--vary \"" + o.variables[i].key + "\" is given twice");
    sweep_.case_name = o.case_name;
    sweep_.disturbance = o.disturbance;
    sweep_.jobs = 1;
    // The centre of the box: checks the keys, the case and disturbance, the
    // row count, the objective and the constraints' columns before anything else runs.
    const ResultTable first = run(values(centre()));
    if (first.rows() != 1)
      throw scenario::ScenarioError(source + ": tune needs one row per point, got " + std::to_string(first.rows()) +
                              " (one per Gamma case and disturbance case): choose them with --case and --disturbance");
    const Column* obj = lookup_column(first, o.objective);
    if (!obj || obj->kind != Column::Kind::number)
      throw TableError("objective \"" + o.objective + "\": no such numeric column; the numeric columns are: " +
                       column_list(first, Column::Kind::number));
    objective_ = obj->name;
    if (!trim(o.constraints).empty()) {
      constraints_ = parse_constraints(o.constraints, "--subject-to");
      check_columns(constraints_, first);
    }
    evaluator_.record(centre(), first, [this](const std::vector<double>& s, const ResultTable& r) { return score(s, r); });
  }

  std::size_t dimension() const { return o_.variables.size(); }
  const Constraints& constraints() const { return constraints_; }
  const std::string& objective() const { return objective_; }
  const ResultTable& history() const { return evaluator_.history(); }
  const std::vector<Evaluation>& evaluations() const { return evaluator_.evaluations(); }

  // The search coordinates: log10 for log variables.
  std::vector<double> lower() const {
    std::vector<double> v;
    for (const TuneVariable& t : o_.variables) v.push_back(t.log ? std::log10(t.lo) : t.lo);
    return v;
  }
  std::vector<double> upper() const {
    std::vector<double> v;
    for (const TuneVariable& t : o_.variables) v.push_back(t.log ? std::log10(t.hi) : t.hi);
    return v;
  }
  std::vector<double> centre() const {
    std::vector<double> c = lower();
    const std::vector<double> u = upper();
    for (std::size_t i = 0; i < c.size(); ++i) c[i] = 0.5 * (c[i] + u[i]);
    return c;
  }
  std::vector<double> values(const std::vector<double>& s) const {
    std::vector<double> x(s.size());
    for (std::size_t i = 0; i < s.size(); ++i) {
      const TuneVariable& t = o_.variables[i];
      x[i] = t.log ? std::pow(10.0, s[i]) : s[i];
      x[i] = std::clamp(x[i], t.lo, t.hi);  // pow's round-off at the ends of the box
    }
    return x;
  }

  // The evaluation at search point s (cached). A new point beyond the
  // phase's budget throws BudgetSpent: DIRECT checks its budget only between
  // its iterations, and one iteration can divide many boxes.
  const Evaluation& at(const std::vector<double>& s) {
    return evaluator_.at(
        s, [this](const std::vector<double>& p) { return run(values(p)); },
        [this](const std::vector<double>& p, const ResultTable& r) { return score(p, r); });
  }
  void set_budget(std::size_t total_evaluations) { evaluator_.set_budget(total_evaluations); }

 private:
  ResultTable run(const std::vector<double>& x) const {
    scenario::SweepSpec spec;
    for (std::size_t i = 0; i < x.size(); ++i) spec.axes.push_back({o_.variables[i].key, {x[i]}, ""});
    return run_sweep(text_, source_, spec, sweep_);
  }

  // What the optimizer sees of the row r of search point s.
  Evaluation score(const std::vector<double>& s, const ResultTable& r) const {
    Evaluation e;
    e.search = s;
    const Lookup value = row_lookup(r, 0);  // the constraints' columns are resolved (check_columns)
    const double f = r.at(objective_).numbers[0];
    e.ok = r.at("status").texts[0] == "ok" && !std::isnan(f);
    if (e.ok) e.f = o_.maximize ? -f : f;
    for (const Comparison& c : constraints_.items) e.g.push_back(e.ok ? violation(c, value) : kInf);
    return e;
  }


  std::string_view text_;
  std::string source_;
  const TuneOptions& o_;
  StudyOptions sweep_;
  std::string objective_;
  Constraints constraints_;
  detail::Evaluator<Evaluation> evaluator_;
};

struct Callback {
  Problem* p;
  std::size_t constraint = 0;  // objective: unused
  bool objective = true;
  detail::PhaseStop* stop = nullptr;
};

// NLopt calls back through C; an exception becomes a forced stop (PhaseStop).
double callback(unsigned n, const double* s, double*, void* data) {
  Callback* c = static_cast<Callback*>(data);
  return c->stop->guard([&] {
    const Evaluation& e = c->p->at(std::vector<double>(s, s + n));
    if (!e.ok) return HUGE_VAL;  // undefined for ORIG_DIRECT
    return c->objective ? e.f : e.g[c->constraint];
  });
}

// Runs one phase with at most `budget` new evaluations; the result code.
nlopt::result optimize(nlopt::opt& opt, Problem& p, std::vector<double> start, std::size_t budget) {
  detail::PhaseStop stop;
  std::vector<Callback> data(p.constraints().items.size() + 1, Callback{&p, 0, true, &stop});
  opt.set_min_objective(callback, &data[0]);
  for (std::size_t i = 0; i < p.constraints().items.size(); ++i) {
    data[i + 1].constraint = i;
    data[i + 1].objective = false;
    opt.add_inequality_constraint(callback, &data[i + 1], 0.0);
  }
  return detail::run_phase(opt, p, std::move(start), budget, stop);
}

// The best feasible evaluation, or the ok one closest to feasibility, or none.
// Among the first `count` evaluations.
const Evaluation* best(const std::vector<Evaluation>& evals, std::size_t count) {
  const Evaluation* b = nullptr;
  for (std::size_t i = 0; i < count; ++i) {
    const Evaluation& e = evals[i];
    if (!e.ok) continue;
    if (!b) {
      b = &e;
      continue;
    }
    const bool ef = e.feasible(), bf = b->feasible();
    if (ef != bf) {
      if (ef) b = &e;
    } else if (ef ? e.f < b->f : e.total_violation() < b->total_violation()) {
      b = &e;
    }
  }
  return b;
}

}  // namespace

TuneVariable parse_tune_variable(std::string_view arg) {
  const std::string where = "--vary \"" + std::string(arg) + "\": ";
  const std::size_t eq = arg.rfind('=');
  if (eq == std::string_view::npos)
    throw scenario::ScenarioError(where + "expected KEY=LO..HI or KEY=LO..HI:log, found no '='");
  TuneVariable v;
  v.key = std::string(trim(arg.substr(0, eq)));
  std::string_view range = trim(arg.substr(eq + 1));
  for (std::string_view suffix : {":log", ",log"})
    if (range.size() > suffix.size() && range.substr(range.size() - suffix.size()) == suffix) {
      v.log = true;
      range = trim(range.substr(0, range.size() - suffix.size()));
    }
  const std::size_t dots = range.find("..");
  if (v.key.empty()) throw scenario::ScenarioError(where + "no KEY before '='");
  if (dots == std::string_view::npos)
    throw scenario::ScenarioError(where + "expected a range LO..HI (tune searches a box), found \"" + std::string(range) + "\"");
  const std::string_view lo = range.substr(0, dots), hi = range.substr(dots + 2);
  if (!parse_number(trim(lo), v.lo) || !std::isfinite(v.lo))
    throw scenario::ScenarioError(where + "LO \"" + std::string(trim(lo)) + "\" is not a finite number");
  if (!parse_number(trim(hi), v.hi) || !std::isfinite(v.hi))
    throw scenario::ScenarioError(where + "HI \"" + std::string(trim(hi)) + "\" is not a finite number (a \":N\" count is a sweep's, not tune's)");
  if (!(v.lo < v.hi)) throw scenario::ScenarioError(where + "empty box: LO = " + number_text(v.lo) + ", HI = " + number_text(v.hi) + ", expected LO < HI");
  if (v.log && !(v.lo > 0))
    throw scenario::ScenarioError(where + "a log range needs LO > 0, got LO = " + number_text(v.lo));
  return v;
}

TuneResult tune(std::string_view text, const std::string& source, const TuneOptions& o) {
  Problem p(text, source, o);
  const std::size_t n = p.dimension();
  const std::vector<double> lb = p.lower(), ub = p.upper();
  TuneResult r;
  r.objective_column = p.objective();
  // global: DIRECT-L from the box (its first point is the centre, cached)
  nlopt::opt global(nlopt::GN_ORIG_DIRECT_L, static_cast<unsigned>(n));
  global.set_lower_bounds(lb);
  global.set_upper_bounds(ub);
  const std::size_t ng = o.global_evaluations ? o.global_evaluations : std::max<std::size_t>(60, 40 * n);
  // the centre, run by the Problem's checks, counts towards the global budget
  r.global_stop = detail::nlopt_name(optimize(global, p, p.centre(), ng > 1 ? ng - 1 : 1));
  const std::size_t after_global = p.evaluations().size();
  r.global_evaluations = after_global;
  // local: from the best point so far
  if (const Evaluation* start = best(p.evaluations(), after_global)) {
    const std::vector<double> s = start->search;  // copied: evaluations may grow
    nlopt::opt local(p.constraints().empty() ? nlopt::LN_BOBYQA : nlopt::LN_COBYLA, static_cast<unsigned>(n));
    local.set_lower_bounds(lb);
    local.set_upper_bounds(ub);
    local.set_xtol_rel(o.xtol_rel);
    std::vector<double> step(n);
    for (std::size_t i = 0; i < n; ++i) step[i] = (ub[i] - lb[i]) / 20;
    local.set_initial_step(step);
    r.local_stop = detail::nlopt_name(
        optimize(local, p, s, o.local_evaluations ? o.local_evaluations : std::max<std::size_t>(40, 30 * n)));
  } else {
    r.local_stop = "not run: no point of the global phase was ok";
  }
  const auto& evals = p.evaluations();
  r.evaluations = evals.size();
  r.local_evaluations = r.evaluations - r.global_evaluations;
  for (const Evaluation& e : evals) {
    if (!e.ok) ++r.failed_evaluations;
    else if (!e.feasible()) ++r.infeasible_evaluations;
  }
  r.history = p.history();
  const Evaluation* b = best(evals, evals.size());
  r.feasible = b && b->feasible();
  if (b) {
    r.row = r.history.select({b->row});
    r.x = p.values(b->search);
    scenario::SweepPoint point;
    for (std::size_t i = 0; i < n; ++i) point.emplace_back(o.variables[i].key, r.x[i]);
    r.objective = o.maximize ? -b->f : b->f;
    r.tuned_toml = scenario::set_numeric(text, point, source);
  }
  return r;
}

}  // namespace adrc::studies
