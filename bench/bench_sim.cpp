// adrc's simulator against the hand-written C loop (baseline_case_study.c) on
// the identical problem: the case study, eq. (15), continuous GESO (poles
// -400 x3), LQ (Q = diag(20, 1), R = 100), Gamma = diag(1, 10), |u| <= 10,
// true gain 10.5, d = 2 sin t, RK4, h = 1e-4, T = 10 (1e5 steps), recording off.
//
// Each benchmark iteration is one whole run. Repetitions are interleaved at
// random (the machine is shared; a slow spell then hits both), and the ratio
// of the two median times per step is printed at the end (wall-clock, the
// goal: adrc/C <= 1.3; and CPU time, steadier on a loaded machine), with both
// IAEs.
//
// The C loop is the same closed loop written out by hand: the same equations
// (eq. 15 plant, eq. 4 GESO with the design's L and A~ entries, u = sat(-F e)
// fed back to the ESO), classic RK4 with the IAE as a sixth state, t = k h.
// It exploits the known zeros of A~, B~u, C~ and computes only the IAE; adrc
// also integrates ISE, ITAE, int |u|, int u^2 and the time in saturation,
// tracks peak, settling and max |u| and checks for divergence at every step.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "adrc/design/design.hpp"
#include "adrc/design/observer.hpp"
#include "adrc/design/paper_plants.hpp"
#include "adrc/sim/dynamic_plant.hpp"
#include "adrc/sim/equation_plant.hpp"
#include "adrc/sim/plants/lti.hpp"
#include "adrc/sim/plants/case_study.hpp"
#include "adrc/sim/simulate.hpp"
#include "adrc/sim/simulator.hpp"
#include "case_study_setup.hpp"

namespace {

using namespace adrc;

constexpr double kH = 1e-4, kT = 10.0;
constexpr long kSteps = 100000;

using bench::c_params;
design::Design the_design() { return bench::case_study_design(); }

using Sim = sim::Simulator<sim::plants::CaseStudy, 2, 1>;

Sim make_sim(const design::Design& d) {
  sim::SimOptions o;
  o.T = kT;
  o.h = kH;
  o.disturbance = {sim::Signal::sine(2, 1)};
  return Sim(sim::plants::CaseStudy{}, d, o);
}

// Seconds per RK4 step (printed with an SI prefix, e.g. 80n).
benchmark::Counter per_step() {
  return benchmark::Counter(static_cast<double>(kSteps),
                            benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_CLoop(benchmark::State& state) {
  const cs_params p = c_params(the_design());
  for (auto _ : state) {
    double iae = baseline_case_study(&p, kH, kSteps);
    benchmark::DoNotOptimize(iae);
  }
  state.counters["s_per_step"] = per_step();
}

void BM_Adrc(benchmark::State& state) {
  const Sim s = make_sim(the_design());
  for (auto _ : state) {
    sim::Result r = s.run();
    benchmark::DoNotOptimize(r.metrics["iae"][0]);
  }
  state.counters["s_per_step"] = per_step();
}

// The same run through the plant registry (sim::simulate of the builtin
// "case_study", b = 10.5): what a scenario file runs.
sim::SimOptions options() {
  sim::SimOptions o;
  o.T = kT;
  o.h = kH;
  o.disturbance = {sim::Signal::sine(2, 1)};
  return o;
}

void BM_AdrcRegistry(benchmark::State& state) {
  const design::Design d = the_design();
  const sim::PlantSpec plant = sim::builtin_plant("case_study");
  const sim::SimOptions o = options();
  for (auto _ : state) {
    sim::Result r = sim::simulate(plant, d, o);
    benchmark::DoNotOptimize(r.metrics["iae"][0]);
  }
  state.counters["s_per_step"] = per_step();
}

// The case study as equations (muparser, sim/equations.hpp), same design and options.
sim::EquationSpec case_study_equations() {
  sim::EquationSpec e;
  e.where = "[plant.equations]";
  e.states = {"x1", "x2"};
  e.inputs = {"u"};
  e.disturbances = {"d"};
  e.parameters = {{"b", 10.5}};
  e.derivatives = {"x2", "(x1 + x2 + sin(x1) + sin(x2))/40 + d + b*u"};
  e.outputs = {"x1"};
  return e;
}

void BM_AdrcEquations(benchmark::State& state) {
  const design::Design d = the_design();
  const sim::PlantSpec plant = sim::equation_plant(case_study_equations());
  const sim::SimOptions o = options();
  for (auto _ : state) {
    sim::Result r = sim::simulate(plant, d, o);
    benchmark::DoNotOptimize(r.metrics["iae"][0]);
  }
  state.counters["s_per_step"] = per_step();
}

// A run-time plant (sim::DynamicModel: the case study's linear model as an
// LTI truth, same design and options) on the fixed-size path of
// simulate_dynamic (Simulator<DynamicPlant<2, 1, 1, 4>, 2, 1>) and on the
// run-time-size path (everything zero-padded to n = 12, q = 4, m = r = 4, p = 8).
void dynamic_run(benchmark::State& state, bool padded) {
  const design::Design d = the_design();
  const sim::plants::LtiModel model(design::case_study_model(), design::Matrix());
  const sim::SimOptions o = options();
  for (auto _ : state) {
    sim::Result r = padded ? sim::simulate_dynamic_padded(model, d, o) : sim::simulate_dynamic(model, d, o);
    benchmark::DoNotOptimize(r.metrics["iae"][0]);
  }
  state.counters["s_per_step"] = per_step();
}
void BM_DynamicFixed(benchmark::State& state) { dynamic_run(state, false); }
void BM_DynamicPadded(benchmark::State& state) { dynamic_run(state, true); }

// Console output plus the median real time of each benchmark.
class MedianReporter : public benchmark::ConsoleReporter {
 public:
  std::map<std::string, double> median_real, median_cpu;  // in the benchmark's unit (ms)
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs)
      if (r.run_type == Run::RT_Aggregate && r.aggregate_name == "median") {
        median_real[r.run_name.function_name] = r.GetAdjustedRealTime();
        median_cpu[r.run_name.function_name] = r.GetAdjustedCPUTime();
      }
    ConsoleReporter::ReportRuns(runs);
  }
};

}  // namespace

BENCHMARK(BM_CLoop)->Unit(benchmark::kMillisecond)->Repetitions(15)->ReportAggregatesOnly(true);
BENCHMARK(BM_Adrc)->Unit(benchmark::kMillisecond)->Repetitions(15)->ReportAggregatesOnly(true);
BENCHMARK(BM_AdrcRegistry)->Unit(benchmark::kMillisecond)->Repetitions(15)->ReportAggregatesOnly(true);
BENCHMARK(BM_AdrcEquations)->Unit(benchmark::kMillisecond)->Repetitions(15)->ReportAggregatesOnly(true);
BENCHMARK(BM_DynamicFixed)->Unit(benchmark::kMillisecond)->Repetitions(15)->ReportAggregatesOnly(true);
BENCHMARK(BM_DynamicPadded)->Unit(benchmark::kMillisecond)->Repetitions(15)->ReportAggregatesOnly(true);

int main(int argc, char** argv) {
  std::vector<char*> args(argv, argv + argc);
  std::string interleave = "--benchmark_enable_random_interleaving=true";
  args.push_back(interleave.data());
  int n = static_cast<int>(args.size());
  benchmark::Initialize(&n, args.data());
  if (benchmark::ReportUnrecognizedArguments(n, args.data())) return 1;

  const design::Design d = the_design();
  const cs_params p = c_params(d);
  const double iae_c = baseline_case_study(&p, kH, kSteps);
  const double iae_adrc = make_sim(d).run().metrics["iae"][0];
  std::printf("IAE  C loop %.12e   adrc %.12e   rel. diff %.2e\n", iae_c, iae_adrc,
              std::abs(iae_adrc - iae_c) / iae_c);

  MedianReporter rep;
  benchmark::RunSpecifiedBenchmarks(&rep);
  benchmark::Shutdown();
  // Google Benchmark reports time in the benchmark's unit (ms here).
  const auto line = [](const std::map<std::string, double>& m, const char* what) {
    const auto c = m.find("BM_CLoop"), a = m.find("BM_Adrc");
    if (c == m.end() || a == m.end()) return;
    const double c_ns = c->second * 1e6 / kSteps, a_ns = a->second * 1e6 / kSteps;
    std::printf("median %s ns/step  C loop %.1f   adrc %.1f   ratio adrc/C %.3f (limit 1.3)\n", what, c_ns,
                a_ns, a_ns / c_ns);
  };
  line(rep.median_real, "real");
  line(rep.median_cpu, "cpu ");
  // The registry and the equation form against the typed builtin, same run.
  const auto vs = [](const std::map<std::string, double>& m, const char* what) {
    const auto a = m.find("BM_Adrc"), r = m.find("BM_AdrcRegistry"), e = m.find("BM_AdrcEquations");
    if (a == m.end() || r == m.end() || e == m.end()) return;
    std::printf("median %s ns/step  builtin %.1f   registry %.1f (x%.3f)   equations %.1f (x%.3f, goal <= 2)\n", what,
                a->second * 1e6 / kSteps, r->second * 1e6 / kSteps, r->second / a->second, e->second * 1e6 / kSteps,
                e->second / a->second);
  };
  vs(rep.median_real, "real");
  vs(rep.median_cpu, "cpu ");
  // The run-time-size (padded) path against the fixed-size one, same run-time plant.
  const auto padded = [](const std::map<std::string, double>& m, const char* what) {
    const auto f = m.find("BM_DynamicFixed"), z = m.find("BM_DynamicPadded");
    if (f == m.end() || z == m.end()) return;
    std::printf("median %s ns/step  run-time plant, fixed path %.1f   padded path %.1f (x%.2f)\n", what,
                f->second * 1e6 / kSteps, z->second * 1e6 / kSteps, z->second / f->second);
  };
  padded(rep.median_real, "real");
  padded(rep.median_cpu, "cpu ");
  return 0;
}
