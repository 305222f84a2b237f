// adrc identify's fit: a first-order-plus-dead-time model fitted to 10,000
// samples (docs/identification.md). The data are a seeded random binary
// input through Kp = 2, Tp1 = 0.5 s, Td = 0.33 s at 10 ms with noise, or the
// CSV named by ADRC_BENCH_IDENT_DATA (bench/ident_scipy.py writes it, and
// ADRC_BENCH_IDENT_START, the start "Kp,Tp1,Td" it gives scipy).
//   OneStart: from that start, one Levenberg-Marquardt run (what scipy does);
//   Auto:     the automatic ARX guess and the dead time's multi-start.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "adrc/ident/data.hpp"
#include "adrc/ident/identify.hpp"

namespace {

std::vector<adrc::ident::Experiment> data() {
  if (const char* path = std::getenv("ADRC_BENCH_IDENT_DATA")) return adrc::ident::load_data_csv(path, {});
  adrc::ident::Experiment e;
  e.name = e.source = "bench";
  e.input_name = "u";
  e.output_name = "y";
  std::mt19937 rng(1);
  std::normal_distribution<double> noise(0, 0.02);
  std::uniform_int_distribution<int> hold(20, 80);
  const double h = 0.01, K = 2, T = 0.5, L = 0.33;  // L = 33 samples
  const int N = 10000, d = static_cast<int>(std::floor(L / h));
  const double f = L - d * h, a = std::exp(-h / T), c1 = std::exp(-(h - f) / T) * (1 - std::exp(-f / T)) * K,
               c2 = (1 - std::exp(-(h - f) / T)) * K;
  double level = 0;
  for (int k = 0, left = 0; k < N; ++k) {
    if (left-- == 0) {
      left = hold(rng);
      level = 1 - level;
    }
    e.t.push_back(k * h);
    e.u.push_back(k == 0 ? 0 : level);
    e.line.push_back(k + 2);
  }
  double x = 0;
  for (int k = 0; k < N; ++k) {
    e.y.push_back(x + noise(rng));
    const auto w = [&](int j) { return j < 0 ? 0.0 : e.u[static_cast<std::size_t>(j)] - e.u[0]; };
    x = a * x + c1 * w(k - d - 1) + c2 * w(k - d);
  }
  return {e};
}

std::vector<double> start() {
  std::vector<double> s{1.6, 0.7, 0.27};
  if (const char* text = std::getenv("ADRC_BENCH_IDENT_START")) {
    s.clear();
    std::stringstream in(text);
    for (std::string v; std::getline(in, v, ',');) s.push_back(std::stod(v));
  }
  return s;
}

void BM_IdentifyFopdt10k_OneStart(benchmark::State& state) {
  const auto d = data();
  adrc::ident::IdentifyOptions o;
  o.model = adrc::ident::parse_model("fopdt");
  o.initial = start();
  o.multi_start = false;
  for (auto _ : state) {
    const auto r = adrc::ident::identify(d, o);
    benchmark::DoNotOptimize(r.parameters.front().value);
    state.counters["iterations"] = r.iterations;
    state.counters["Kp"] = r.parameters[0].value;
    state.counters["Tp1"] = r.parameters[1].value;
    state.counters["Td"] = r.parameters[2].value;
  }
}
BENCHMARK(BM_IdentifyFopdt10k_OneStart)->Unit(benchmark::kMillisecond);

void BM_IdentifyFopdt10k_Auto(benchmark::State& state) {
  const auto d = data();
  adrc::ident::IdentifyOptions o;
  o.model = adrc::ident::parse_model("fopdt");
  for (auto _ : state) {
    const auto r = adrc::ident::identify(d, o);
    benchmark::DoNotOptimize(r.parameters.front().value);
    state.counters["starts"] = r.starts;
  }
}
BENCHMARK(BM_IdentifyFopdt10k_Auto)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
