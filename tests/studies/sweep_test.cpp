// The sweep runner: rows in point order whatever the threads, each row the
// run of its own scenario, failures as rows, bad input refused before
// anything runs. The independent values: a linear loop's IAE and ISE scale
// with the disturbance's amplitude (by a and a^2), and the rows agree with a
// scenario written out by hand (not through set_numeric) and run alone.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <string>

#include "adrc/report/loop_report.hpp"
#include "adrc/scenario/scenario.hpp"
#include "adrc/sim/simulate.hpp"
#include "adrc/studies/sweep.hpp"
#include "studies_test_util.hpp"

namespace adrc::studies {
namespace {

using ::testing::HasSubstr;

// The case study's design model as matrices with a linear true plant (no
// saturation reached), short and coarse so that a sweep is quick.
std::string scenario(const std::string& gamma22 = "10.0", const std::string& amp = "2.0",
                     const std::string& extra = "") {
  return "name = \"lin\"\n"
         "[plant]\nA = [[0, 1], [0.025, 0.025]]\nB_u = [[0], [10]]\nB_f = [[0], [1]]\nC = [[1, 0]]\n"
         "[lq]\nQ = [[20, 0], [0, 1]]\nR = [[100]]\n"
         "[observer]\nbandwidth = 400.0\n"
         "[compensator]\n"
         "[[compensator.Gamma]]\nname = \"conventional\"\nvalue = [[0, 0], [0, 0]]\n"
         "[[compensator.Gamma]]\nname = \"g\"\nvalue = [[1, 0], [0, " + gamma22 + "]]\n" + extra +
         "[simulation]\nT = 2.0\nh = 1e-3\nintegrator = \"dopri5\"\n"
         "[[simulation.disturbance]]\nname = \"sin\"\nterms = [{kind = \"sine\", amp = " + amp + ", omega = 1.0}]\n"
         "[[simulation.disturbance]]\nname = \"pulse\"\nterms = [{kind = \"pulse\", amp = 1.0, t0 = 0.1, t1 = 0.5}]\n";
}

scenario::SweepSpec spec_of(std::initializer_list<const char*> varies, bool zip = false) {
  scenario::SweepSpec s;
  for (const char* v : varies) s.axes.push_back(scenario::parse_vary(v));
  s.combine = zip ? scenario::SweepSpec::Combine::zip : scenario::SweepSpec::Combine::product;
  return s;
}

using test::error_of;

const std::string kGamma = "compensator.Gamma[g].value[1][1]";

TEST(Sweep, RowsArePointMajorWithTheAxisValues) {
  const scenario::SweepSpec spec = spec_of({"compensator.Gamma[g].value[1][1]=0,10,100", "observer.bandwidth=200,400"});
  StudyOptions o;
  o.jobs = 2;
  const ResultTable t = run_sweep(scenario(), "lin.toml", spec, o);
  // 6 points x 2 cases x 2 disturbances
  ASSERT_EQ(t.rows(), 24u);
  EXPECT_EQ(t.column(0).name, "point");
  EXPECT_EQ(t.column(1).name, kGamma);
  EXPECT_EQ(t.column(2).name, "observer.bandwidth");
  for (std::size_t r = 0; r < t.rows(); ++r) {
    const std::size_t p = r / 4;
    EXPECT_EQ(t.at("point").numbers[r], static_cast<double>(p));
    const scenario::SweepPoint pt = scenario::sweep_point(spec, p);
    EXPECT_EQ(t.at(kGamma).numbers[r], pt[0].second);
    EXPECT_EQ(t.at("observer.bandwidth").numbers[r], pt[1].second);
    EXPECT_EQ(t.at("case").texts[r], (r / 2) % 2 ? "g" : "conventional");
    EXPECT_EQ(t.at("disturbance").texts[r], r % 2 ? "pulse" : "sin");
    EXPECT_EQ(t.at("status").texts[r], "ok") << t.at("reason").texts[r];
  }
  EXPECT_EQ(t.meta["points"], 6);
  EXPECT_EQ(t.meta["axes"][0]["key"], kGamma);
  EXPECT_TRUE(failures(t).empty());
}

TEST(Sweep, TheTableIsTheSameWhateverTheThreads) {
  const scenario::SweepSpec spec = spec_of({"compensator.Gamma[g].value[1][1]=0..100:7", "observer.bandwidth=100..800:3:log"});
  StudyOptions o;
  o.case_name = "g";
  o.jobs = 1;
  const std::string one = to_csv(run_sweep(scenario(), "lin.toml", spec, o));
  for (std::size_t jobs : {2u, 3u, 8u}) {
    o.jobs = jobs;
    EXPECT_EQ(to_csv(run_sweep(scenario(), "lin.toml", spec, o)), one) << jobs << " threads";
  }
}

TEST(Sweep, AShardedRunConcatenatesToTheWholeRun) {
  const scenario::SweepSpec spec = spec_of({"compensator.Gamma[g].value[1][1]=0..100:5"});
  StudyOptions o;
  o.disturbance = "pulse";
  const ResultTable whole = run_sweep(scenario(), "lin.toml", spec, o);
  o.last = 2;
  ResultTable parts = run_sweep(scenario(), "lin.toml", spec, o);
  o.first = 2;
  o.last = static_cast<std::size_t>(-1);
  parts.append(run_sweep(scenario(), "lin.toml", spec, o));
  EXPECT_EQ(to_csv(parts), to_csv(whole));
}

// Each row is the scenario of its point run alone: the file written out by
// hand with that Gamma, designed, analysed and simulated directly.
TEST(Sweep, EachRowIsItsScenarioRunAlone) {
  const scenario::SweepSpec spec = spec_of({"compensator.Gamma[g].value[1][1]=0,3.5,40"});
  StudyOptions o;
  o.case_name = "g";
  o.disturbance = "sin";
  const ResultTable t = run_sweep(scenario(), "lin.toml", spec, o);
  const char* gammas[] = {"0.0", "3.5", "40.0"};
  ASSERT_EQ(t.rows(), 3u);
  for (std::size_t r = 0; r < 3; ++r) {
    const scenario::Scenario s = scenario::parse_scenario(scenario(gammas[r]), "alone.toml");
    const design::Design d = scenario::design_case(s, s.cases[1]);
    const sim::Result run = sim::simulate(s.simulation->plant, d, scenario::simulation_options(s, 0));
    EXPECT_EQ(t.at("iae").numbers[r], run.metrics["iae"][0]);
    EXPECT_EQ(t.at("int_u2").numbers[r], run.metrics["int_u2"][0]);
    EXPECT_EQ(t.at("steps").numbers[r], static_cast<double>(run.metrics.steps));
    const auto a = studies::analyze_scenario(s, "g").at(0).continuous;
    EXPECT_EQ(t.at("Ms").numbers[r], a.Ms.value);
    EXPECT_EQ(t.at("phase_margin").numbers[r], a.input[0].phase_margin);
    EXPECT_EQ(t.at("noise_to_u").numbers[r], a.noise_to_u.value);
    EXPECT_EQ(t.at("slowest_rate").numbers[r], a.slowest_rate);
    EXPECT_TRUE(std::isnan(t.at("spectral_radius").numbers[r]));  // continuous
  }
}

// The loop is linear (no limits), so e and u scale with the disturbance:
// IAE by a, ISE and int u^2 by a^2. Tolerance 1e-6 relative: dopri5 at
// rtol 1e-8 integrates the two runs with different steps.
TEST(Sweep, ALinearLoopsMetricsScaleWithTheDisturbance) {
  const scenario::SweepSpec spec = spec_of({"simulation.disturbance[sin].terms[0].amp=1,2,8"});
  StudyOptions o;
  o.disturbance = "sin";
  o.analysis = false;
  const ResultTable t = run_sweep(scenario(), "lin.toml", spec, o);
  ASSERT_EQ(t.rows(), 6u);
  EXPECT_EQ(t.find("Ms"), nullptr);  // no loop columns
  for (std::size_t c = 0; c < 2; ++c) {
    const double iae1 = t.at("iae").numbers[c], ise1 = t.at("ise").numbers[c], u1 = t.at("int_u2").numbers[c];
    ASSERT_GT(iae1, 0);
    for (std::size_t p = 1; p < 3; ++p) {
      const double a = t.at("simulation.disturbance[sin].terms[0].amp").numbers[2 * p + c];
      EXPECT_NEAR(t.at("iae").numbers[2 * p + c] / iae1, a, 1e-6 * a);
      EXPECT_NEAR(t.at("ise").numbers[2 * p + c] / ise1, a * a, 1e-6 * a * a);
      EXPECT_NEAR(t.at("int_u2").numbers[2 * p + c] / u1, a * a, 1e-6 * a * a);
    }
  }
}

TEST(Sweep, FailuresAreRowsWithTheirReason) {
  // R = -1: refused by the design layer (R > 0); Ts = 0.05 at bandwidth 400:
  // the sampled loop is unstable (and its run diverges); Gamma = -5: refused
  // by the scenario's checks (Gamma >= 0).
  const std::string sampled = scenario("10.0", "2.0", "[sampling]\nTs = 0.001\n");
  const scenario::SweepSpec spec = spec_of({"lq.R[0][0]=100,-1", "sampling.Ts=0.001,0.05"});
  StudyOptions o;
  o.case_name = "g";
  o.disturbance = "pulse";
  const ResultTable t = run_sweep(sampled, "s.toml", spec, o);
  ASSERT_EQ(t.rows(), 4u);
  const auto& st = t.at("status").texts;
  const auto& why = t.at("reason").texts;
  EXPECT_EQ(st[0], "ok") << why[0];
  EXPECT_EQ(st[1], "unstable") << why[1];
  EXPECT_THAT(why[1], HasSubstr("spectral radius"));
  EXPECT_THAT(why[1], HasSubstr("diverged"));
  EXPECT_GE(t.at("spectral_radius").numbers[1], 1.0);
  for (std::size_t r : {2u, 3u}) {
    EXPECT_EQ(st[r], "design");
    EXPECT_THAT(why[r], HasSubstr("R"));
    EXPECT_TRUE(std::isnan(t.at("iae").numbers[r]));
    EXPECT_TRUE(std::isnan(t.at("Ms").numbers[r]));
    EXPECT_EQ(t.at("lq.R[0][0]").numbers[r], -1.0);  // the parameters are kept
  }
  const auto f = failures(t);
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[0].status, "unstable");
  EXPECT_EQ(f[0].rows, 1u);
  EXPECT_EQ(f[1].status, "design");
  EXPECT_EQ(f[1].rows, 2u);

  const ResultTable bad = run_sweep(scenario(), "s.toml", spec_of({"compensator.Gamma[g].value[1][1]=-5"}), o);
  EXPECT_EQ(bad.at("status").texts[0], "invalid");
  EXPECT_THAT(bad.at("reason").texts[0], HasSubstr("Gamma"));
  EXPECT_EQ(bad.at("case").texts[0], "g");  // from the base scenario: a point cannot rename a case
}

TEST(Sweep, ADivergentRunIsASimulationFailure) {
  std::string text = scenario();
  text.replace(text.find("[simulation]\n"), 13, "[simulation]\ndivergence_bound = 1e6\n");
  StudyOptions o;
  o.case_name = "g";
  o.disturbance = "pulse";
  const ResultTable t = run_sweep(text, "d.toml", spec_of({"simulation.divergence_bound=1e6,1e-9"}), o);
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.at("status").texts[0], "ok");
  EXPECT_EQ(t.at("status").texts[1], "simulation");
  EXPECT_THAT(t.at("reason").texts[1], HasSubstr("t = "));
  EXPECT_EQ(t.at("Ms").numbers[1], t.at("Ms").numbers[0]);  // the analysis before it stays
  EXPECT_TRUE(std::isnan(t.at("iae").numbers[1]));
}

TEST(Sweep, BadInputIsRefusedBeforeAnythingRuns) {
  StudyOptions o;
  EXPECT_THAT(error_of([&] { run_sweep(scenario(), "b.toml", spec_of({"lq.Q[5][0]=1,2"}), o); }),
              HasSubstr("lq.Q[5][0]"));
  o.case_name = "nope";
  EXPECT_THAT(error_of([&] { run_sweep(scenario(), "b.toml", spec_of({}), o); }), HasSubstr("nope"));
  o.case_name.clear();
  o.disturbance = "step";
  EXPECT_THAT(error_of([&] { run_sweep(scenario(), "b.toml", spec_of({}), o); }),
              HasSubstr("no disturbance case \"step\"; the cases are \"sin\", \"pulse\""));
  o.disturbance.clear();
  o.analysis = false;
  o.simulation = false;
  EXPECT_THAT(error_of([&] { run_sweep(scenario(), "b.toml", spec_of({}), o); }), HasSubstr("nothing to compute"));
  o = {};
  EXPECT_THAT(error_of([&] { run_sweep("name = 1", "b.toml", spec_of({}), o); }), HasSubstr("b.toml"));
  o.first = 3;
  o.last = 1;
  EXPECT_THAT(error_of([&] { run_sweep(scenario(), "b.toml", spec_of({"lq.R[0][0]=1..10:5"}), o); }),
              HasSubstr("is empty"));
}

TEST(Sweep, NoAxesRunsTheScenarioItself) {
  const ResultTable t = run_sweep(scenario(), "n.toml", {}, {});
  EXPECT_EQ(t.rows(), 4u);
  EXPECT_EQ(t.column(1).name, "case");
}

TEST(Sweep, ProgressCountsEveryPointAndCancelStops) {
  const scenario::SweepSpec spec = spec_of({"compensator.Gamma[g].value[1][1]=0..100:12"});
  std::atomic<bool> cancel{false};
  std::size_t calls = 0, last_done = 0, total_seen = 0;
  StudyOptions o;
  o.case_name = "g";
  o.disturbance = "pulse";
  o.analysis = false;
  o.jobs = 2;
  o.progress = [&](std::size_t done, std::size_t total) {
    ++calls;
    EXPECT_EQ(done, last_done + 1);
    last_done = done;
    total_seen = total;
  };
  run_sweep(scenario(), "p.toml", spec, o);
  EXPECT_EQ(calls, 12u);
  EXPECT_EQ(total_seen, 12u);
  o.progress = [&](std::size_t done, std::size_t) {
    if (done == 3) cancel = true;
  };
  o.cancel = &cancel;
  EXPECT_THAT(error_of([&] { run_sweep(scenario(), "p.toml", spec, o); }), HasSubstr("interrupted after"));
}

}  // namespace
}  // namespace adrc::studies
