// adrc robust (studies/robust.hpp, worst_case.hpp): the statistics against
// hand-computed values, the Monte Carlo's properties against independent
// facts (monotone metrics, a sign flip, saturation against the unsaturated
// runs), the true plant's linear model against the plant's equations, and
// sharding and threads against the whole run.
#include "adrc/studies/robust.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "adrc/scenario/scenario.hpp"
#include "adrc/scenario/scenario_paths.hpp"
#include "adrc/design/loop_analysis.hpp"
#include "adrc/scenario/true_model.hpp"
#include "adrc/report/robust_report.hpp"
#include "adrc/studies/shard.hpp"
#include "adrc/studies/worst_case.hpp"
#include "studies_test_util.hpp"

namespace adrc::studies {
namespace {

using ::testing::HasSubstr;
using test::error_of;
using Kind = Column::Kind;

// The case study at a coarse step and a short horizon (the properties below do
// not depend on accuracy), with an [uncertainty] table appended.
std::string case_study(const std::string& uncertainty, double T = 2.0) {
  std::ifstream f(std::string(ADRC_SOURCE_DIR) + "/scenarios/paper_case_study.toml");
  std::stringstream s;
  s << f.rdbuf();
  return scenario::set_numeric(s.str(), {{"simulation.h", 1e-3}, {"simulation.T", T}}, "cs.toml") + "\n" + uncertainty;
}

// [uncertainty] of the plant's gain b alone: N samples, one distribution line.
std::string uncertain_b(int samples, const std::string& distribution) {
  return "\n[uncertainty]\nsamples = " + std::to_string(samples) +
         "\n[[uncertainty.parameter]]\nkey = \"simulation.plant.b\"\n" + distribution + "\n";
}

const char* kGain = R"(
[uncertainty]
samples = 24
method = "lhs"
seed = 3
[[uncertainty.parameter]]
key = "simulation.plant.b"
uniform = [8.0, 13.0]
)";

StudyOptions one(const char* c, const char* d) {
  StudyOptions o;
  o.case_name = c;
  o.disturbance = d;
  return o;
}

const ColumnStats& stats_of(const RobustGroup& g, const std::string& column) {
  for (const ColumnStats& c : g.columns)
    if (c.column == column) return c;
  throw std::runtime_error("no column " + column);
}

// A robust table by hand: sample, one parameter, case, disturbance, status, reason, value columns.
ResultTable hand_table(const std::vector<double>& p, const std::vector<double>& iae, const std::vector<double>& dm) {
  ResultTable t;
  t.add_column("sample", Kind::number);
  t.add_column("k", Kind::number);
  for (const char* c : {"case", "disturbance", "status", "reason"}) t.add_column(c, Kind::text);
  t.add_column("iae", Kind::number);
  t.add_column("disk_margin", Kind::number);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const std::size_t r = t.add_row();
    t.set(r, 0, static_cast<double>(i));
    t.set(r, 1, p[i]);
    t.set(r, 2, std::string("g"));
    t.set(r, 3, std::string("d"));
    t.set(r, 4, std::string("ok"));
    t.set(r, 6, iae[i]);
    t.set(r, 7, dm[i]);
  }
  return t;
}

TEST(Robust, StatisticsMatchHandComputedValues) {
  // values 1..10 (shuffled): numpy.percentile gives p5 = 1.45, p50 = 5.5, p95 = 9.55
  const std::vector<double> v = {4, 9, 1, 10, 3, 7, 2, 8, 6, 5};
  std::vector<double> dm, p;
  for (double x : v) {
    dm.push_back(1 / x);
    p.push_back(-x);  // rank correlation -1 with iae, +1 with the margin
  }
  const RobustSummary s = summarize(hand_table(p, v, dm));
  ASSERT_EQ(s.groups.size(), 1u);
  ASSERT_EQ(s.parameters, std::vector<std::string>{"k"});
  const ColumnStats& iae = stats_of(s.groups[0], "iae");
  EXPECT_EQ(iae.n, 10u);
  EXPECT_DOUBLE_EQ(iae.mean, 5.5);
  EXPECT_DOUBLE_EQ(iae.p5, 1.45);  // (n-1) p = 0.45 between 1 and 2
  EXPECT_DOUBLE_EQ(iae.p50, 5.5);
  EXPECT_DOUBLE_EQ(iae.p95, 9.55);
  EXPECT_EQ(iae.worst, 10);       // the largest IAE
  EXPECT_EQ(iae.worst_sample, 3);  // v[3] = 10
  EXPECT_DOUBLE_EQ(iae.rank_correlation[0], -1);
  const ColumnStats& m = stats_of(s.groups[0], "disk_margin");
  EXPECT_EQ(m.worst, 0.1);  // the smallest margin, 1/10
  EXPECT_EQ(m.worst_sample, 3);
  EXPECT_DOUBLE_EQ(m.rank_correlation[0], 1);
}

TEST(Robust, SpearmanWithTiesAndMissingValues) {
  // Ranks of x = {1, 2, 2, 3}: {1, 2.5, 2.5, 4}; of y = {1, 3, 2, 4}: {1, 3, 2, 4};
  // Pearson of the ranks: sxy = 4.5, sxx = 4.5, syy = 5 -> 4.5 / sqrt(22.5) = 0.9486832980505138.
  // A fifth row with a missing value is left out of both.
  const double nan = std::nan("");
  const RobustSummary s = summarize(hand_table({1, 2, 2, 3, 100}, {1, 3, 2, 4, nan}, {1, 1, 1, 1, 1}));
  const ColumnStats& iae = stats_of(s.groups[0], "iae");
  EXPECT_EQ(iae.n, 4u);
  EXPECT_NEAR(iae.rank_correlation[0], 0.9486832980505138, 1e-15);  // a few roundings of small sums
  EXPECT_TRUE(std::isnan(stats_of(s.groups[0], "disk_margin").rank_correlation[0]));  // constant: undefined
  EXPECT_EQ(report::most_influential(s, stats_of(s.groups[0], "disk_margin")), "");
}

TEST(Robust, InfinityIsKeptAndTiesTakeTheFirstSample) {
  const double inf = INFINITY;
  const RobustSummary s = summarize(hand_table({1, 2, 3, 4}, {5, inf, 1, inf}, {2, 0.5, 0.5, 3}));
  const ColumnStats& iae = stats_of(s.groups[0], "iae");
  EXPECT_EQ(iae.mean, inf);
  EXPECT_EQ(iae.p95, inf);
  EXPECT_EQ(iae.p5, 1 + 0.15 * 4);  // (n-1) p = 0.15 between the sorted 1 and 5
  EXPECT_EQ(iae.worst, inf);
  EXPECT_EQ(iae.worst_sample, 1);
  EXPECT_EQ(stats_of(s.groups[0], "disk_margin").worst_sample, 1);
}

TEST(Robust, SenseOfColumns) {
  EXPECT_EQ(sense_of("iae[1]"), Sense::lower);
  EXPECT_EQ(sense_of("disk_margin"), Sense::higher);
  EXPECT_EQ(sense_of("gain_margin[0]"), Sense::higher);
  EXPECT_EQ(sense_of("gm_frequency"), Sense::none);
  EXPECT_EQ(sense_of("steady_state_error"), Sense::magnitude);
  EXPECT_EQ(sense_of("Ms"), Sense::lower);
}

TEST(Robust, TrueModelIsTheLinearizedTruth) {
  // Eq. (15): x1' = x2, x2' = f(x) + b u + d, linearized at 0; the design model
  // (eq. 16-17) has the nominal b0 = 10, the truth b = 10.5.
  const scenario::Scenario s = scenario::parse_scenario(case_study(""), "cs.toml");
  const design::PlantModel p = scenario::true_model(s);
  EXPECT_NEAR(p.Bu(1, 0), 10.5, 1e-8);  // the linearization's step rule: ~1e-10
  EXPECT_NEAR(p.Bu(0, 0), 0, 1e-8);
  EXPECT_NEAR(s.spec.plant.Bu(1, 0), 10, 0);
  EXPECT_TRUE(p.Bf.isApprox(s.spec.plant.Bf));
  // A matrix plant's truth is its own [simulation.plant] A
  const std::string lti = R"(
name = "lti"
[plant]
A = [[0.0, 1.0], [0.0, 0.0]]
B_u = [[0.0], [2.0]]
B_f = [[0.0], [1.0]]
C = [[1.0, 0.0]]
[lq]
Q = [[1.0, 0.0], [0.0, 1.0]]
R = [[1.0]]
[observer]
poles = [-20.0, -20.0, -20.0]
[compensator]
[[compensator.Gamma]]
name = "conventional"
value = [[0.0, 0.0], [0.0, 0.0]]
[simulation]
T = 1.0
h = 1e-3
[simulation.plant]
A = [[0.0, 1.0], [-3.0, -0.5]]
B_u = [[0.0], [2.5]]
[[simulation.disturbance]]
name = "none"
terms = []
)";
  const design::PlantModel q = scenario::true_model(scenario::parse_scenario(lti, "lti.toml"));
  design::Matrix A(2, 2), B(2, 1);
  A << 0, 1, -3, -0.5;
  B << 0, 2.5;
  EXPECT_LT((q.A - A).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_LT((q.Bu - B).cwiseAbs().maxCoeff(), 1e-8);
}

// The IWP's designs feed back the measured theta and theta' (a G term) of a
// 6-state truth: the loop takes the truth's measured-state map Cm.
std::string iwp(const std::string& actuator) {
  std::ifstream f(std::string(ADRC_SOURCE_DIR) + "/scenarios/paper_iwp.toml");
  std::stringstream s;
  s << f.rdbuf();
  return scenario::set_string(s.str(), "simulation.plant.actuator", actuator, "iwp.toml");
}

TEST(Robust, IwpTruthLoopWithAnIdealActuatorIsTheDesignModelsLoop) {
  // With the ideal actuator (wheel acceleration = u) the body obeys
  // theta'' = (gravity moment sin theta - C_b theta' + d - I_w u) / J, the
  // analytic design model (design/paper_plants.cpp) once linearized; the
  // wheel speed, its reference and the PI^2 integrals are integrators that
  // theta never sees. So the truth's loop has the design model's loop gain,
  // hence its margins, and its poles plus four at z = 1. Tolerances: the
  // linearization's ~1e-10 through the loop (1e-8), and the margins' root
  // finding on the grid (1e-8 relative).
  const scenario::Scenario s = scenario::parse_scenario(iwp("ideal"), "iwp.toml");
  const design::PlantModel truth = scenario::true_model(s);
  ASSERT_EQ(truth.A.rows(), 6);
  ASSERT_EQ(truth.Cm.rows(), 2);
  design::Matrix sel = design::Matrix::Zero(2, 6);
  sel(0, 0) = sel(1, 1) = 1;
  EXPECT_LT((truth.Cm - sel).cwiseAbs().maxCoeff(), 1e-9);
  const std::vector<design::Design> designs = scenario::design_all(s);
  design::LoopOptions o;
  o.sampled = true;
  for (std::size_t i = 0; i < designs.size(); ++i) {
    ASSERT_EQ(design::loop_refusal(truth, designs[i]), "");
    const design::LoopAnalysis a = design::analyze_loop(truth, designs[i], o),
                               b = design::analyze_loop(s.spec.plant, designs[i], o);
    const design::StabilityMargins &ma = a.input.at(0), &mb = b.input.at(0);
    EXPECT_NEAR(ma.phase_margin, mb.phase_margin, 1e-8 * std::abs(mb.phase_margin)) << s.cases[i].name;
    EXPECT_NEAR(ma.pm_frequency, mb.pm_frequency, 1e-8 * mb.pm_frequency) << s.cases[i].name;
    EXPECT_NEAR(ma.delay_margin, mb.delay_margin, 1e-8 * mb.delay_margin) << s.cases[i].name;
    ASSERT_TRUE(std::isfinite(mb.gain_margin));
    EXPECT_NEAR(ma.gain_margin, mb.gain_margin, 1e-8 * mb.gain_margin) << s.cases[i].name;
    // poles: b's, and four at 1 (the integrators theta does not see)
    ASSERT_EQ(a.poles.size(), b.poles.size() + 4);
    std::vector<bool> used(static_cast<std::size_t>(a.poles.size()), false);
    for (Eigen::Index k = 0; k < b.poles.size(); ++k) {
      Eigen::Index best = -1;
      for (Eigen::Index j = 0; j < a.poles.size(); ++j)
        if (!used[static_cast<std::size_t>(j)] &&
            (best < 0 || std::abs(a.poles[j] - b.poles[k]) < std::abs(a.poles[best] - b.poles[k])))
          best = j;
      used[static_cast<std::size_t>(best)] = true;
      EXPECT_LT(std::abs(a.poles[best] - b.poles[k]), 1e-8) << s.cases[i].name << ": pole " << b.poles[k];
    }
    for (Eigen::Index j = 0; j < a.poles.size(); ++j)
      if (!used[static_cast<std::size_t>(j)]) {
        EXPECT_LT(std::abs(a.poles[j] - 1.0), 1e-6) << a.poles[j];
      }
    EXPECT_TRUE(b.stable);
    EXPECT_FALSE(a.stable);  // the wheel speed drifts: nothing in this loop holds it
  }
}

TEST(Robust, IwpTruthLoopWithItsMotorLosesPhase) {
  // The shipped truth: the PI^2 speed loop and motor of Fig. 4 between u and
  // the wheel. The actuator's lag costs phase margin against the design
  // model's loop. One pole stays at z = 1: at rest with theta = 0 and u = 0
  // any wheel speed c is an equilibrium (omega = omega_ref = c, z2 holding
  // the current against the friction C_w c), which theta and theta' do not
  // see, so no feedback of them moves it. The loop is marginal, not stable.
  const scenario::Scenario s = scenario::parse_scenario(iwp("pi2_motor"), "iwp.toml");
  const design::PlantModel truth = scenario::true_model(s);
  const std::vector<design::Design> designs = scenario::design_all(s);
  design::LoopOptions o;
  o.sampled = true;
  for (std::size_t i = 0; i < designs.size(); ++i) {
    const design::LoopAnalysis a = design::analyze_loop(truth, designs[i], o),
                               b = design::analyze_loop(s.spec.plant, designs[i], o);
    EXPECT_FALSE(a.stable) << s.cases[i].name;
    int at_one = 0;
    for (Eigen::Index j = 0; j < a.poles.size(); ++j)
      if (std::abs(a.poles[j] - 1.0) < 1e-9)
        ++at_one;
      else
        EXPECT_LT(std::abs(a.poles[j]), 1 - 1e-6) << s.cases[i].name << ": pole " << a.poles[j];
    EXPECT_EQ(at_one, 1) << s.cases[i].name;
    EXPECT_LT(a.input.at(0).phase_margin, b.input.at(0).phase_margin) << s.cases[i].name;
    EXPECT_GT(a.input.at(0).phase_margin, 0) << s.cases[i].name;
  }
  // and `adrc robust` analyses its Monte Carlo: no "no loop analysis" note
  std::ifstream f(std::string(ADRC_SOURCE_DIR) + "/scenarios/examples/robust_iwp.toml");
  std::stringstream text;
  text << f.rdbuf();
  const PointSet ps = robust_points(text.str(), "robust_iwp.toml", robust_spec(text.str(), "robust_iwp.toml"));
  EXPECT_EQ(ps.no_analysis, "");
}

TEST(Robust, MonotoneGainGivesExtremeSamplesAndSharesAreExact) {
  const std::string text = case_study(kGain);
  const scenario::UncertaintySpec spec = robust_spec(text, "cs.toml");
  StudyOptions o = one("diag(1,10)", "sin");
  const ResultTable t = run_robust(text, "cs.toml", spec, o);
  ASSERT_EQ(t.rows(), 24u);
  EXPECT_EQ(t.column(0).name, "sample");
  EXPECT_EQ(t.column(1).name, "simulation.plant.b");
  ASSERT_NE(t.find("stable_continuous"), nullptr);
  // The disturbance's effect on e falls as the true gain b rises (the same
  // controller, more authority): the worst IAE is the sample of least b, the
  // worst disk margin... the sample of largest b (the loop gain grows).
  const RobustSummary s = summarize(t);
  const Column& b = t.at("simulation.plant.b");
  const auto arg = [&](bool max) {
    std::size_t k = 0;
    for (std::size_t i = 1; i < b.numbers.size(); ++i)
      if (max ? b.numbers[i] > b.numbers[k] : b.numbers[i] < b.numbers[k]) k = i;
    return static_cast<double>(k);
  };
  EXPECT_EQ(stats_of(s.groups[0], "iae").worst_sample, arg(false));
  EXPECT_EQ(stats_of(s.groups[0], "disk_margin").worst_sample, arg(true));
  EXPECT_DOUBLE_EQ(stats_of(s.groups[0], "iae").rank_correlation[0], -1);
  EXPECT_EQ(s.groups[0].p_unstable, 0);
  EXPECT_EQ(s.groups[0].p_diverged, 0);
  // Shards, merged, are the whole table byte for byte; so are two threads.
  std::vector<ResultTable> parts;
  for (std::size_t k = 0; k < 3; ++k) {
    StudyOptions p = o;
    std::tie(p.first, p.last) = shard_range(24, {k, 3});
    p.jobs = 2;
    parts.push_back(run_robust(text, "cs.toml", spec, p));
  }
  std::swap(parts[0], parts[2]);  // any order
  EXPECT_EQ(to_json(merge_tables(parts, {"c", "b", "a"})).dump(), to_json(t).dump());
  EXPECT_EQ(to_csv(merge_tables(parts, {"c", "b", "a"})), to_csv(t));
}

TEST(Robust, MergeRefusesShardsOfAnotherSeed) {
  const std::string text = case_study(kGain);
  scenario::UncertaintySpec spec = robust_spec(text, "cs.toml");
  StudyOptions o = one("conventional", "pulse");
  o.simulation = false;
  o.disturbance.clear();
  std::tie(o.first, o.last) = shard_range(24, {0, 2});
  const ResultTable a = run_robust(text, "cs.toml", spec, o);
  spec.seed = 4;
  std::tie(o.first, o.last) = shard_range(24, {1, 2});
  const ResultTable b = run_robust(text, "cs.toml", spec, o);
  EXPECT_THAT(error_of([&] { merge_tables({a, b}, {"a.json", "b.json"}); }), HasSubstr("\"seed\" differs"));
}

TEST(Robust, AReversedGainIsUnstable) {
  // b < 0: the controller, designed for b0 = +10, pushes the wrong way.
  const std::string text = case_study(uncertain_b(8, "values = [-10.0, 10.0]"));
  StudyOptions o = one("diag(1,1)", "pulse");
  o.simulation = false;
  o.disturbance.clear();
  const ResultTable t = run_robust(text, "cs.toml", robust_spec(text, "cs.toml"), o);
  const RobustSummary s = summarize(t);
  std::size_t negative = 0;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    const bool neg = t.at("simulation.plant.b").numbers[r] < 0;
    negative += neg;
    EXPECT_EQ(t.at("stable").numbers[r], neg ? 0 : 1) << "row " << r;
    EXPECT_EQ(t.at("status").texts[r], neg ? "unstable" : "ok");
  }
  EXPECT_DOUBLE_EQ(s.groups[0].p_unstable, static_cast<double>(negative) / 8);
  EXPECT_DOUBLE_EQ(s.groups[0].p_unstable_continuous, s.groups[0].p_unstable);  // a continuous controller
}

TEST(Robust, SaturationProbabilityMatchesTheUnsaturatedRuns) {
  // A run saturates iff the same run without limits exceeds them: the two
  // trajectories agree until |u| first reaches the limit.
  const std::string free = case_study(kGain);
  const double limit = 0.2;  // max|u| of the sine case spans about 0.16 .. 0.25 over b in [8, 13]
  const std::string limited = scenario::set_numeric(free, {{"limits.u_min[0]", -limit}, {"limits.u_max[0]", limit}});
  const StudyOptions o = one("conventional", "sin");
  const ResultTable a = run_robust(free, "free.toml", robust_spec(free, "free.toml"), o);
  const ResultTable b = run_robust(limited, "lim.toml", robust_spec(limited, "lim.toml"), o);
  std::size_t over = 0;
  for (double u : a.at("max_abs_u").numbers) over += u > limit;
  ASSERT_GT(over, 0u);
  ASSERT_LT(over, a.rows());
  EXPECT_DOUBLE_EQ(summarize(b).groups[0].p_saturated, static_cast<double>(over) / a.rows());
  EXPECT_EQ(summarize(a).groups[0].p_saturated, 0);
}

TEST(Robust, WorstCaseFindsTheBoxEdgeAndBeatsTheSamples) {
  const std::string text = case_study(kGain);
  const scenario::UncertaintySpec spec = robust_spec(text, "cs.toml");
  const ResultTable mc = run_robust(text, "cs.toml", spec, one("diag(1,10)", "sin"));
  WorstCaseOptions w;
  w.column = "iae";
  w.case_name = "diag(1,10)";
  w.disturbance = "sin";
  const WorstCaseResult r = worst_case(text, "cs.toml", spec, w, &mc);
  // IAE falls with b (previous test): the worst plant is b = 8, the box's edge.
  ASSERT_EQ(r.x.size(), 1u);
  EXPECT_NEAR(r.x[0], 8.0, 5e-3);  // BOBYQA's xtol_rel 1e-4 on the unit cube: 5e-4 of the 5-wide box, and margin
  EXPECT_GE(r.worse_by, 0);
  EXPECT_GE(r.value, r.mc_worst);
  EXPECT_LE(r.global_evaluations, 60u);
  EXPECT_LE(r.local_evaluations, 40u);
  w.column = "disk_margin";
  const WorstCaseResult m = worst_case(text, "cs.toml", spec, w, &mc);
  EXPECT_NEAR(m.x[0], 13.0, 5e-3);
  EXPECT_LE(m.value, m.mc_worst);
}

TEST(Robust, WorstCaseStopsAtABrokenLoop) {
  const std::string text = case_study(uncertain_b(4, "uniform = [-5.0, 12.0]"));
  WorstCaseOptions w;
  w.column = "iae";
  w.case_name = "conventional";
  w.disturbance = "pulse";
  const WorstCaseResult r = worst_case(text, "cs.toml", robust_spec(text, "cs.toml"), w);
  EXPECT_TRUE(r.status == "unstable" || r.status == "simulation") << r.status;
  EXPECT_LT(r.x[0], 0.0);
  EXPECT_TRUE(r.global_stop == "UNSTABLE_FOUND" || r.local_stop == "UNSTABLE_FOUND");
}

TEST(Robust, BadInputIsNamed) {
  const std::string base = case_study("");
  EXPECT_THAT(error_of([&] { robust_spec(base, "cs.toml"); }), HasSubstr("no [uncertainty] table"));
  const auto spec_of = [&](const std::string& key) {
    return case_study("[uncertainty]\nsamples = 2\n[[uncertainty.parameter]]\nkey = \"" + key +
                      "\"\nrelative = 0.1\n");
  };
  const std::string lq = spec_of("lq.R[0][0]");
  EXPECT_THAT(error_of([&] { run_robust(lq, "cs.toml", robust_spec(lq, "cs.toml")); }),
              HasSubstr("\"lq.R[0][0]\" is in [lq], a setting of the controller"));
  // [simulation.plant] sets b: sampling [plant.parameters] b would not reach the truth
  std::string shadow = case_study("");
  shadow.replace(shadow.find("builtin = \"case_study\""), 22, "builtin = \"case_study\"\n[plant.parameters]\nb = 10.5");
  shadow += "[uncertainty]\nsamples = 2\n[[uncertainty.parameter]]\nkey = \"plant.parameters.b\"\nrelative = 0.1\n";
  EXPECT_THAT(error_of([&] { run_robust(shadow, "cs.toml", robust_spec(shadow, "cs.toml")); }),
              HasSubstr("sample \"simulation.plant.b\" instead"));
  const std::string text = case_study(kGain);
  RobustOverrides ov;
  ov.method = "halton";
  EXPECT_THAT(error_of([&] { robust_spec(text, "cs.toml", ov); }), HasSubstr("--method \"halton\""));
  WorstCaseOptions w;
  w.column = "iae";
  EXPECT_THAT(error_of([&] { worst_case(text, "cs.toml", robust_spec(text, "cs.toml"), w); }),
              HasSubstr("4 Gamma cases"));
  w.case_name = "conventional";
  w.disturbance = "sin";
  w.column = "gm_frequency";
  EXPECT_THAT(error_of([&] { worst_case(text, "cs.toml", robust_spec(text, "cs.toml"), w); }),
              HasSubstr("no worse direction"));
  w.column = "nonsense";
  EXPECT_THAT(error_of([&] { worst_case(text, "cs.toml", robust_spec(text, "cs.toml"), w); }),
              HasSubstr("\"nonsense\" is not a numeric column"));
  EXPECT_THAT(error_of([&] { summarize(ResultTable()); }), HasSubstr("not a table of adrc robust"));
}

TEST(Robust, ReportsNameEveryGroup) {
  const std::string text = case_study(kGain);
  StudyOptions o = one("diag(1,10)", "");
  o.disturbance.clear();
  const ResultTable t = run_robust(text, "cs.toml", robust_spec(text, "cs.toml"), o);
  const RobustSummary s = summarize(t);
  ASSERT_EQ(s.groups.size(), 2u);  // sin, pulse
  const nlohmann::ordered_json j = report::robust_json(t, s);
  EXPECT_EQ(j["samples"], 24);
  EXPECT_EQ(j["method"], "lhs");
  EXPECT_EQ(j["cases"][1]["disturbance"], "pulse");
  EXPECT_EQ(j["cases"][0]["columns"]["iae"]["most_influential"], "simulation.plant.b");
  const std::string txt = report::robust_text(t, s, report::robust_columns(t, "iae, disk_margin"));
  EXPECT_THAT(txt, HasSubstr("case \"diag(1,10)\", disturbance \"pulse\": 24 samples"));
  EXPECT_THAT(txt, HasSubstr("simulation.plant.b (-1.00)"));
  EXPECT_THAT(error_of([&] { report::robust_columns(t, "iae, bogus"); }), HasSubstr("\"bogus\" is not a numeric column"));
}

TEST(Robust, CheckWorstCaseRefusesBeforeAnythingRuns) {
  const std::string text = case_study(kGain);
  const scenario::UncertaintySpec spec = robust_spec(text, "cs.toml");
  WorstCaseOptions w;
  w.case_name = "diag(1,10)";
  w.disturbance = "sin";
  w.column = "iaee";
  EXPECT_THAT(error_of([&] { check_worst_case(text, "cs.toml", spec, w); }),
              HasSubstr("\"iaee\" is not a numeric column"));
  w.column = "pm_frequency";
  EXPECT_THAT(error_of([&] { check_worst_case(text, "cs.toml", spec, w); }), HasSubstr("no worse direction"));
  w.column = "iae";
  w.case_name.clear();
  EXPECT_THAT(error_of([&] { check_worst_case(text, "cs.toml", spec, w); }), HasSubstr("choose one with --case"));
  w.case_name = "diag(1,10)";
  check_worst_case(text, "cs.toml", spec, w);  // a good choice passes
}

TEST(Robust, ATableOfAnotherMonteCarloIsRefused) {
  const std::string text = case_study(kGain);
  scenario::UncertaintySpec spec = robust_spec(text, "cs.toml");
  StudyOptions o = one("conventional", "pulse");
  o.simulation = false;
  o.disturbance.clear();
  o.last = 2;
  const ResultTable t = read_table(to_json(run_robust(text, "cs.toml", spec, o)).dump(), "t.json");
  check_robust_table(t, spec, "t.json");  // its own spec: accepted, also for a shard
  scenario::UncertaintySpec other = spec;
  other.seed = 4;
  EXPECT_THAT(error_of([&] { check_robust_table(t, other, "t.json"); }),
              HasSubstr("t.json: the table's seed (3) is not the scenario's (4)"));
  other = spec;
  other.samples = 25;
  EXPECT_THAT(error_of([&] { check_robust_table(t, other, "t.json"); }), HasSubstr("the table's points (24)"));
  other = spec;
  other.parameters[0].key = "simulation.plant.a";
  EXPECT_THAT(error_of([&] { check_robust_table(t, other, "t.json"); }), HasSubstr("the table's uncertainty"));
}

}  // namespace
}  // namespace adrc::studies
