// adrc tune: against a dense grid of the same box (the test: at least
// as good as the grid's best feasible point, within 1%, in fewer
// evaluations), and against a root found by bisection where the optimum is
// a constraint's boundary (IAE falls and the disk margin falls as Gamma grows).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "adrc/report/loop_report.hpp"
#include "adrc/scenario/scenario.hpp"
#include "adrc/scenario/scenario_paths.hpp"
#include "adrc/studies/constraints.hpp"
#include "adrc/studies/sweep.hpp"
#include "studies_test_util.hpp"
#include "adrc/studies/tune.hpp"

namespace adrc::studies {
namespace {

using ::testing::HasSubstr;

std::string shipped(const std::string& name, double h, double T) {
  std::ifstream f(std::string(ADRC_SOURCE_DIR) + "/scenarios/" + name);
  std::stringstream s;
  s << f.rdbuf();
  std::string text = s.str();
  text = scenario::set_numeric(text, {{"simulation.h", h}, {"simulation.T", T}}, name);
  return text;
}

using test::error_of;

// The best feasible row of a dense grid over the box.
struct GridBest {
  double objective = INFINITY;
  std::size_t points = 0;
};
GridBest grid_best(const std::string& text, const TuneOptions& o, std::size_t per_axis) {
  scenario::SweepSpec spec;
  for (const TuneVariable& v : o.variables) {
    scenario::SweepAxis a;
    a.key = v.key;
    for (std::size_t k = 0; k < per_axis; ++k) {
      const double t = static_cast<double>(k) / static_cast<double>(per_axis - 1);
      a.values.push_back(v.log ? std::pow(10.0, std::log10(v.lo) + t * (std::log10(v.hi) - std::log10(v.lo)))
                               : v.lo + t * (v.hi - v.lo));
    }
    spec.axes.push_back(a);
  }
  StudyOptions so;
  so.case_name = o.case_name;
  so.disturbance = o.disturbance;
  const ResultTable t = run_sweep(text, "grid.toml", spec, so);
  Constraints c;
  if (!o.constraints.empty()) {
    c = parse_constraints(o.constraints, "test");
    check_columns(c, t);
  }
  GridBest b;
  b.points = t.rows();
  for (std::size_t r = 0; r < t.rows(); ++r)
    if (t.at("status").texts[r] == "ok" && (c.empty() || satisfied(c, t, r)))
      b.objective = std::min(b.objective, lookup_column(t, o.objective)->numbers[r]);
  return b;
}

TEST(Tune, CaseStudyBeatsADenseGridWithFewerEvaluations) {
  const std::string text = shipped("paper_case_study.toml", 1e-3, 4.0);
  TuneOptions o;
  o.variables = {parse_tune_variable("compensator.Gamma[diag(1,10)].value[1][1]=0..100"),
                 parse_tune_variable("observer.poles[0]=-1000..-100")};
  o.objective = "IAE";  // case-insensitive
  o.constraints = "disk_margin >= 1.0, max_abs_u <= 0.3";
  o.case_name = "diag(1,10)";
  o.disturbance = "sin";
  const TuneResult r = tune(text, "cs.toml", o);
  ASSERT_TRUE(r.feasible);
  const GridBest g = grid_best(text, o, 25);
  ASSERT_TRUE(std::isfinite(g.objective));
  EXPECT_LE(r.objective, g.objective * 1.01) << "tuned " << r.objective << ", grid " << g.objective;
  EXPECT_LT(r.evaluations, g.points);
  EXPECT_EQ(r.objective_column, "iae");
  EXPECT_EQ(r.evaluations, r.history.rows());
  EXPECT_EQ(r.evaluations, r.global_evaluations + r.local_evaluations);
  EXPECT_GE(r.row.at("disk_margin").numbers[0], 1.0);
  // The tuned file reads back, and its point is the reported row.
  const scenario::Scenario s = scenario::parse_scenario(r.tuned_toml, "tuned.toml");
  EXPECT_EQ(scenario::numeric_value(r.tuned_toml, "compensator.Gamma[diag(1,10)].value[1][1]"), r.x[0]);
  StudyOptions so;
  so.case_name = o.case_name;
  so.disturbance = o.disturbance;
  EXPECT_EQ(run_sweep(r.tuned_toml, "tuned.toml", {}, so).at("iae").numbers[0], r.objective);
}

// One variable, the constraint active at the optimum: IAE decreases with
// Gamma_22 and so does the disk margin, so the best Gamma is the root of
// disk_margin(Gamma) = 1.1, found here by bisection on the analysis alone.
// Tolerance: 1e-3 relative on Gamma (COBYLA stops at xtol_rel 1e-4; the
// margin's slope makes the root well conditioned).
TEST(Tune, AnActiveConstraintIsMetAtItsBoundary) {
  const std::string text = shipped("paper_case_study.toml", 1e-3, 2.0);
  const std::string key = "compensator.Gamma[diag(1,10)].value[1][1]";
  const auto dm = [&](double g) {
    const scenario::Scenario s = scenario::parse_scenario(scenario::set_numeric(text, {{key, g}}), "b.toml");
    return studies::analyze_scenario(s, "diag(1,10)").at(0).continuous.disk_margin;
  };
  double lo = 0, hi = 100;
  ASSERT_GT(dm(lo), 1.1);
  ASSERT_LT(dm(hi), 1.1);
  for (int k = 0; k < 50; ++k) (dm(0.5 * (lo + hi)) > 1.1 ? lo : hi) = 0.5 * (lo + hi);
  TuneOptions o;
  o.variables = {parse_tune_variable(key + "=0..100")};
  o.objective = "iae";
  o.constraints = "disk_margin >= 1.1";
  o.case_name = "diag(1,10)";
  o.disturbance = "pulse";
  const TuneResult r = tune(text, "cs.toml", o);
  ASSERT_TRUE(r.feasible);
  EXPECT_NEAR(r.x[0], lo, 1e-3 * lo) << r.global_stop << " / " << r.local_stop;
  EXPECT_GE(r.row.at("disk_margin").numbers[0], 1.1);
}

TEST(Tune, IwpBeatsADenseGridWithFewerEvaluations) {
  const std::string text = shipped("paper_iwp.toml", 1e-3, 3.0);
  TuneOptions o;
  o.variables = {parse_tune_variable("compensator.Gamma[\"[1,20]\"].value[1][1]=0..100"),
                 parse_tune_variable("lq.R[0][0]=1..300:log")};
  o.objective = "iae";
  o.constraints = "disk_margin >= 0.5";
  o.case_name = "[1,20]";
  const TuneResult r = tune(text, "iwp.toml", o);
  ASSERT_TRUE(r.feasible);
  const GridBest g = grid_best(text, o, 20);
  ASSERT_TRUE(std::isfinite(g.objective));
  EXPECT_LE(r.objective, g.objective * 1.01) << "tuned " << r.objective << ", grid " << g.objective;
  EXPECT_LT(r.evaluations, g.points);
}

TEST(Tune, MaximizeWithoutConstraintsUsesBobyqa) {
  // The disk margin grows as Gamma_22 falls (above): the maximum is at 0.
  const std::string text = shipped("paper_case_study.toml", 1e-3, 1.0);
  TuneOptions o;
  o.variables = {parse_tune_variable("compensator.Gamma[diag(1,10)].value[1][1]=0..100")};
  o.objective = "disk_margin";
  o.maximize = true;
  o.case_name = "diag(1,10)";
  o.disturbance = "pulse";
  const TuneResult r = tune(text, "cs.toml", o);
  ASSERT_TRUE(r.feasible);
  EXPECT_EQ(r.x[0], 0.0);
  EXPECT_GT(r.objective, 1.1);
}

// Each phase's budget is a hard limit, even when nothing is feasible (DIRECT
// checks its own budget only between iterations); the result is then the ok
// point closest to feasibility, flagged infeasible.
TEST(Tune, TheBudgetHoldsWhenNothingIsFeasible) {
  const std::string text = shipped("paper_case_study.toml", 1e-3, 1.0);
  TuneOptions o;
  o.variables = {parse_tune_variable("compensator.Gamma[diag(1,10)].value[1][1]=0..100")};
  o.objective = "iae";
  o.constraints = "disk_margin >= 100";
  o.case_name = "diag(1,10)";
  o.disturbance = "pulse";
  o.global_evaluations = 10;
  o.local_evaluations = 5;
  const TuneResult r = tune(text, "cs.toml", o);
  EXPECT_FALSE(r.feasible);
  EXPECT_LE(r.global_evaluations, 10u);
  EXPECT_LE(r.local_evaluations, 5u);
  EXPECT_EQ(r.evaluations, r.history.rows());
  ASSERT_EQ(r.x.size(), 1u);
  // The closest to disk_margin >= 100 is the largest margin seen (to the
  // round-off of the violation 100 - margin, ~1.4e-14).
  double best = 0;
  for (double v : r.history.at("disk_margin").numbers) best = std::max(best, v);
  EXPECT_NEAR(r.row.at("disk_margin").numbers[0], best, 1e-13);
}

TEST(Tune, BadInputIsRefusedBeforeAnythingRuns) {
  const std::string text = shipped("paper_case_study.toml", 1e-3, 1.0);
  TuneOptions o;
  o.objective = "iae";
  o.case_name = "diag(1,10)";
  o.disturbance = "sin";
  EXPECT_THAT(error_of([&] { tune(text, "cs.toml", o); }), HasSubstr("tune needs a free parameter"));
  o.variables = {parse_tune_variable("lq.R[0][0]=1..1000:log")};
  o.objective = "nope";
  EXPECT_THAT(error_of([&] { tune(text, "cs.toml", o); }),
              HasSubstr("objective \"nope\": no such numeric column; the numeric columns are: point"));
  o.objective = "status";
  EXPECT_THAT(error_of([&] { tune(text, "cs.toml", o); }), HasSubstr("objective \"status\""));
  o.objective = "iae";
  o.constraints = "Ms <= 2, foo >= 1";
  EXPECT_THAT(error_of([&] { tune(text, "cs.toml", o); }), HasSubstr("foo"));
  o.constraints.clear();
  o.case_name.clear();
  EXPECT_THAT(error_of([&] { tune(text, "cs.toml", o); }), HasSubstr("one row per point, got 4"));
  o.variables.push_back(o.variables[0]);
  EXPECT_THAT(error_of([&] { tune(text, "cs.toml", o); }), HasSubstr("given twice"));
  o.variables = {parse_tune_variable("lq.Q[7][7]=1..2")};
  o.case_name = "diag(1,10)";
  EXPECT_THAT(error_of([&] { tune(text, "cs.toml", o); }), HasSubstr("unknown path \"lq.Q[7][7]\""));
  EXPECT_THAT(error_of([] { parse_tune_variable("lq.R[0][0]"); }), HasSubstr("found no '='"));
  EXPECT_THAT(error_of([] { parse_tune_variable("lq.R[0][0]=5"); }), HasSubstr("expected a range LO..HI"));
  EXPECT_THAT(error_of([] { parse_tune_variable("lq.R[0][0]=5..1"); }), HasSubstr("empty box"));
  EXPECT_THAT(error_of([] { parse_tune_variable("lq.R[0][0]=0..1:log"); }), HasSubstr("LO > 0"));
  EXPECT_THAT(error_of([] { parse_tune_variable("lq.R[0][0]=1..x"); }), HasSubstr("HI \"x\""));
  EXPECT_THAT(error_of([] { parse_tune_variable("lq.R[0][0]=1..10:5"); }), HasSubstr("HI \"10:5\""));
  const TuneVariable v = parse_tune_variable(" observer.bandwidth = 100..1e3,log ");
  EXPECT_EQ(v.key, "observer.bandwidth");
  EXPECT_TRUE(v.log);
  EXPECT_EQ(v.hi, 1000.0);
}

}  // namespace
}  // namespace adrc::studies
