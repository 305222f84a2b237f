// Google Benchmark of `adrc sweep` (issue 12): the 1,000-point sweep over
// Gamma_22 x omega_o (25 x 40, log) of the case study, case diag(1,10) under
// d = 2 sin t, T = 10 s, Dormand-Prince at rtol 1e-8 (metrics on a 1e-2 grid,
// as bench/peers/run's adaptive item), design + loop analysis + simulation
// at every point:
//   BM_sweep/jobs:1, jobs:2   the whole sweep, wall time (parallel efficiency:
//                             the ratio of the two, goal >= 1.8 on 2 cores)
//   BM_direct                 the same 1,000 points in a plain loop, no
//                             sweep: set_numeric, parse, design, analyze,
//                             simulate; the sweep's overhead per point is
//                             BM_sweep/jobs:1 against it (goal <= 5%)
//   BM_point/part:0..2        the middle point's pieces: parse+design,
//                             analysis, simulation
// Not a test: run build/release/bench/bench_sweep.
#include <benchmark/benchmark.h>

#include <stdexcept>
#include <string>

#include "adrc/design/loop_analysis.hpp"
#include "adrc/scenario/loop_options.hpp"
#include "adrc/scenario/scenario.hpp"
#include "adrc/scenario/scenario_paths.hpp"
#include "adrc/sim/simulate.hpp"
#include "adrc/studies/sweep.hpp"
#include "sweep_setup.hpp"

namespace {

using namespace adrc;

const std::string& scenario() { return bench::sweep_scenario(); }
scenario::SweepSpec spec() { return bench::sweep_spec(); }
studies::StudyOptions options(std::size_t jobs) { return bench::sweep_options(jobs); }

void BM_sweep(benchmark::State& st) {
  const scenario::SweepSpec sp = spec();
  const studies::StudyOptions o = options(static_cast<std::size_t>(st.range(0)));
  const studies::ResultTable check = studies::run_sweep(scenario(), "bench.toml", sp, o);
  if (check.rows() != 1000 || !studies::failures(check).empty()) throw std::runtime_error("bench_sweep: rows failed");
  for (auto _ : st) benchmark::DoNotOptimize(studies::run_sweep(scenario(), "bench.toml", sp, o));
  st.counters["points/s"] = benchmark::Counter(1000.0, benchmark::Counter::kIsIterationInvariantRate);
}

void BM_direct(benchmark::State& st) {
  const scenario::SweepSpec sp = spec();
  for (auto _ : st) {
    for (std::size_t i = 0; i < 1000; ++i) {
      const scenario::Scenario s = scenario::parse_scenario(scenario::set_numeric(scenario(), scenario::sweep_point(sp, i)), "bench.toml");
      const design::Design d = scenario::design_case(s, scenario::find_case(s, "diag(1,10)"));
      benchmark::DoNotOptimize(design::analyze_loop(s.spec.plant, d, scenario::loop_options(s, d, false)));
      benchmark::DoNotOptimize(sim::simulate(s.simulation->plant, d, scenario::simulation_options(s, 0)));
    }
  }
  st.counters["points/s"] = benchmark::Counter(1000.0, benchmark::Counter::kIsIterationInvariantRate);
}

// The middle point of the box, its pieces.
void BM_point(benchmark::State& st) {
  const std::string text =
      scenario::set_numeric(scenario(), {{"compensator.Gamma[diag(1,10)].value[1][1]", 50.0}, {"observer.bandwidth", 316.0}});
  const int part = static_cast<int>(st.range(0));
  const scenario::Scenario s0 = scenario::parse_scenario(text, "bench.toml");
  const design::Design d0 = scenario::design_case(s0, scenario::find_case(s0, "diag(1,10)"));
  for (auto _ : st) {
    if (part == 0) {
      const scenario::Scenario s = scenario::parse_scenario(text, "bench.toml");
      benchmark::DoNotOptimize(scenario::design_case(s, scenario::find_case(s, "diag(1,10)")));
    }
    if (part == 1) benchmark::DoNotOptimize(design::analyze_loop(s0.spec.plant, d0, scenario::loop_options(s0, d0, false)));
    if (part == 2) benchmark::DoNotOptimize(sim::simulate(s0.simulation->plant, d0, scenario::simulation_options(s0, 0)));
  }
}

BENCHMARK(BM_sweep)->Arg(1)->Arg(2)->ArgName("jobs")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);
BENCHMARK(BM_direct)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);
BENCHMARK(BM_point)->DenseRange(0, 2)->ArgName("part")->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
