// Google Benchmark of `adrc robust` (issue "Robustness under plant
// uncertainty", performance): the 10,000-sample Monte Carlo of
// bench/robust_setup.hpp (the case study, b uniform on [8, 13], LHS, all 4
// Gamma cases under d = 2 sin t, T = 10 s, Dormand-Prince at rtol 1e-8),
// wall time of one whole run (goal: under 30 s on 2 threads):
//   BM_robust/jobs:2/analysis:1, jobs:1/analysis:1
//                     the whole `adrc robust` work: per sample and case, the
//                     loop analysis of the fixed controller on the sample's
//                     linearized true plant, and the simulation
//   BM_robust/jobs:2/analysis:0, jobs:1/analysis:0
//                     the same without the analysis (--no-analysis): what the
//                     loop analysis costs is the difference
// Counter samples/s: samples (of 4 cases each) per second of wall time.
// ADRC_BENCH_ROBUST_N=200 runs 200 samples instead, for a quick check (LHS
// over 200 strata: other samples than the first 200 of the 10,000).
// Not a test: run build/release/bench/bench_robust (--benchmark_repetitions=3).
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <stdexcept>
#include <string>

#include "adrc/studies/robust.hpp"
#include "robust_setup.hpp"

namespace {

using namespace adrc;

std::size_t samples() {
  const char* e = std::getenv("ADRC_BENCH_ROBUST_N");
  if (!e || !*e) return bench::kRobustSamples;
  const long n = std::strtol(e, nullptr, 10);
  if (n < 1) throw std::runtime_error("bench_robust: ADRC_BENCH_ROBUST_N must be a positive integer");
  return static_cast<std::size_t>(n);
}

void BM_robust(benchmark::State& st) {
  const std::size_t n = samples();
  const scenario::UncertaintySpec sp = bench::robust_spec(n);
  const studies::StudyOptions o = bench::robust_options(static_cast<std::size_t>(st.range(0)), st.range(1) != 0);
  studies::ResultTable t;
  for (auto _ : st) {
    t = studies::run_robust(bench::robust_scenario(), "robust.toml", sp, o);
    benchmark::DoNotOptimize(t);
  }
  // Checked after the timed run (one whole run is tens of seconds): every
  // sample, every case, all ok.
  if (t.rows() != n * bench::kRobustCases || !studies::failures(t).empty())
    throw std::runtime_error("bench_robust: rows missing or failed");
  st.counters["samples"] = static_cast<double>(n);
  st.counters["samples/s"] = benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate);
}

BENCHMARK(BM_robust)
    ->Args({2, 1})
    ->Args({1, 1})
    ->Args({2, 0})
    ->Args({1, 0})
    ->ArgNames({"jobs", "analysis"})
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
