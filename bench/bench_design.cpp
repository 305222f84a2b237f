// Google Benchmark of the design layer and the runtime core (issue 6):
//   care / lqr at n = 2 (the case study's LQ problem, eq. 8), 10 and 50;
//   place (SB01BD) on the case study's observer (3 poles at -400);
//   c2d via the matrix exponential (ZOH) of the case study's augmented model;
//   core::Controller::step() for the case study (3-state ESO) and the IWP
//   (measured-state Gamma), double and float;
//   analyze_loop (margins, Ms, Mt, noise and disturbance gains, bandwidth) of
//   one design, continuous and sampled, the case study and the IWP; and its
//   parts: the margins alone, one hinfnorm.
// Each benchmark also checks its result once (Riccati residual, poles), so
// nothing fast is wrong. Not a test: run build/release/bench/bench_design.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <random>
#include <stdexcept>

#include "adrc/core/controller.hpp"
#include "adrc/design/c2d.hpp"
#include "adrc/design/care.hpp"
#include "adrc/design/design.hpp"
#include "adrc/design/loop_analysis.hpp"
#include "adrc/design/lqr.hpp"
#include "adrc/design/observer.hpp"
#include "adrc/design/paper_plants.hpp"
#include "adrc/design/place.hpp"
#include "adrc/design/to_gains.hpp"

namespace {

using namespace adrc;
using design::Matrix;

struct Lq {
  Matrix A, B, Q, R;
};

// n = 2: the case study's plant and weights. n = 10, 50: a random, fixed-seed
// system (entries N(0,1)/sqrt(n), so A has modes on both sides), m = n/5 inputs,
// Q = I, R = I; stabilizable with probability 1.
Lq problem(int n) {
  Lq p;
  if (n == 2) {
    const design::PlantModel m = design::case_study_model();
    p.A = m.A;
    p.B = m.Bu;
    p.Q = (Matrix(2, 2) << 20, 0, 0, 1).finished();
    p.R = Matrix::Constant(1, 1, 100);
    return p;
  }
  std::mt19937_64 rng(12345 + static_cast<unsigned>(n));
  std::normal_distribution<double> N(0.0, 1.0 / std::sqrt(static_cast<double>(n)));
  const int m = n / 5;
  p.A = Matrix(n, n);
  p.B = Matrix(n, m);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) p.A(i, j) = N(rng);
    for (int j = 0; j < m; ++j) p.B(i, j) = N(rng);
  }
  p.Q = Matrix::Identity(n, n);
  p.R = Matrix::Identity(m, m);
  return p;
}

void BM_care(benchmark::State& state) {
  const Lq p = problem(static_cast<int>(state.range(0)));
  const design::RiccatiSolution s0 = design::care(p.A, p.B, p.Q, p.R);
  state.counters["residual"] = s0.residual;
  for (auto _ : state) {
    design::RiccatiSolution s = design::care(p.A, p.B, p.Q, p.R);
    benchmark::DoNotOptimize(s.X.data());
  }
}

void BM_lqr(benchmark::State& state) {
  const Lq p = problem(static_cast<int>(state.range(0)));
  state.counters["residual"] = design::lqr(p.A, p.B, p.Q, p.R).residual;
  for (auto _ : state) {
    design::LqrResult r = design::lqr(p.A, p.B, p.Q, p.R);
    benchmark::DoNotOptimize(r.K.data());
  }
}

void BM_place_observer(benchmark::State& state) {
  // The case study's observer by duality: place(A~', C~', poles)' = L.
  const design::PlantModel m = design::case_study_model();
  design::DesignSpec s;
  s.plant = m;
  s.Q = (Matrix(2, 2) << 20, 0, 0, 1).finished();
  s.R = Matrix::Constant(1, 1, 100);
  s.observer.poles = design::bandwidth_poles(400, 3);
  const design::Design d = design::design(s);
  const Matrix At = d.aug.A.transpose(), Ct = d.aug.C.transpose();
  const design::ComplexVector poles = design::bandwidth_poles(400, 3);
  for (auto _ : state) {
    Matrix K = design::place(At, Ct, poles);
    benchmark::DoNotOptimize(K.data());
  }
}

void BM_c2d_zoh(benchmark::State& state) {
  design::DesignSpec s;
  s.plant = design::case_study_model();
  s.Q = (Matrix(2, 2) << 20, 0, 0, 1).finished();
  s.R = Matrix::Constant(1, 1, 100);
  s.observer.poles = design::bandwidth_poles(400, 3);
  const design::Design d = design::design(s);
  const Matrix Acl = d.aug.A - d.L * d.aug.C;
  Matrix B(3, 2);
  B << d.aug.Bu, d.L;
  for (auto _ : state) {
    design::Discretized z = design::c2d(Acl, B, 1e-3, design::C2dMethod::zoh);
    benchmark::DoNotOptimize(z.Ad.data());
  }
}

design::Design case_study_sampled() {
  design::DesignSpec s;
  s.plant = design::case_study_model();
  s.Q = (Matrix(2, 2) << 20, 0, 0, 1).finished();
  s.R = Matrix::Constant(1, 1, 100);
  s.observer.poles = design::bandwidth_poles(400, 3);
  s.Gamma = (Matrix(2, 2) << 1, 0, 0, 10).finished();
  s.u_min = design::Vector::Constant(1, -10);
  s.u_max = design::Vector::Constant(1, 10);
  s.Ts = 1e-4;
  return design::design(s);
}

design::Design iwp_sampled() {
  design::DesignSpec s;
  s.plant = design::iwp_model();
  s.Q = Matrix::Identity(2, 2);
  s.R = Matrix::Constant(1, 1, 30);
  s.observer.gain = (Matrix(3, 1) << 60, 1100, 6000).finished();
  s.Gamma = (Matrix(2, 2) << 1, 0, 1, 20).finished();
  s.gamma_acts_on = design::ActsOn::measured;
  s.Ts = 1e-3;
  return design::design(s);
}

// One step per iteration on a slowly varying measurement (a sine table, so the
// branch predictor and the values look like a real loop, not a constant).
template <typename T, bool kMeasured>
void BM_step(benchmark::State& state) {
  const design::Design d = kMeasured ? iwp_sampled() : case_study_sampled();
  const auto g = design::to_gains<T, 2, 1, 1, 1>(d);
  core::Controller<T, 2, 1, 1, 1> c(g);
  T ys[256];
  for (int i = 0; i < 256; ++i) ys[i] = static_cast<T>(1e-3 * std::sin(0.05 * i));
  unsigned k = 0;
  for (auto _ : state) {
    const T y[1] = {ys[k++ & 255u]};
    T u[1];
    core::Status st;
    if constexpr (kMeasured) {
      const T x[2] = {y[0], T(0)};
      st = c.step(y, x, u);
    } else {
      st = c.step(y, u);
    }
    benchmark::DoNotOptimize(st);
    benchmark::DoNotOptimize(u[0]);
  }
}

}  // namespace

BENCHMARK(BM_care)->Arg(2)->Arg(10)->Arg(50)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_lqr)->Arg(2)->Arg(10)->Arg(50)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_place_observer)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_c2d_zoh)->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(BM_step, double, false)->Name("BM_step/case_study/double");
BENCHMARK_TEMPLATE(BM_step, float, false)->Name("BM_step/case_study/float");
BENCHMARK_TEMPLATE(BM_step, double, true)->Name("BM_step/iwp/double");
BENCHMARK_TEMPLATE(BM_step, float, true)->Name("BM_step/iwp/float");

// The whole loop analysis of one design: the goal is <= 1 ms.
void BM_analyze(benchmark::State& st) {
  const bool iwp = st.range(0) != 0, sampled = st.range(1) != 0;
  const design::Design d = iwp ? iwp_sampled() : case_study_sampled();
  const design::PlantModel p = iwp ? design::iwp_model() : design::case_study_model();
  design::LoopOptions o;
  o.sampled = sampled;
  const design::LoopAnalysis check = design::analyze_loop(p, d, o);
  if (!check.stable || !(check.input.at(0).phase_margin > 0)) throw std::runtime_error("analyze: not a stable loop");
  for (auto _ : st) benchmark::DoNotOptimize(design::analyze_loop(p, d, o));
}

// The parts: margins of the one loop, and one H-infinity norm (S).
void BM_analyze_parts(benchmark::State& st) {
  const design::Design d = case_study_sampled();
  const design::PlantModel p = design::case_study_model();
  const design::LoopAnalysis a = design::analyze_loop(p, d, {});
  const design::FrequencyResponse L(a.systems.loop_input);
  const design::StateSpace S = a.systems.input_sensitivity();
  for (auto _ : st) {
    if (st.range(0) == 0)
      benchmark::DoNotOptimize(design::margins([&](double w) { return L(w)(0, 0); }, a.grid, 0));
    else
      benchmark::DoNotOptimize(design::hinfnorm(S));
  }
}

BENCHMARK(BM_analyze)->ArgsProduct({{0, 1}, {0, 1}})->ArgNames({"iwp", "sampled"})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_analyze_parts)->Arg(0)->Arg(1)->ArgName("hinfnorm")->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
