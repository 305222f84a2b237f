// The adrc side of bench/peers/run: times one piece of work in-process and
// prints one JSON line {"median_s": ..., "calls": N, "check": ...}.
//
//   peer_adrc care REPS        care on the case study's 2x2 LQ problem (eq. 8); check = relative residual
//   peer_adrc sim REPS         the case-study closed loop, Gamma = diag(1,10), d = 2 sin t, continuous
//                              controller, RK4 h = 1e-4, T = 10; check = IAE
//   peer_adrc dopri5 REPS [H]  the same closed loop with the simulator's adaptive Dormand-Prince 5(4),
//                              rtol 1e-8, atol 1e-10 (as the peers' solve_ivp / ode45), on a grid of
//                              H = 1e-2 (the points where peaks and settling are taken; the integrals
//                              are ODE states under error control); check = IAE
//   peer_adrc cloop REPS       the hand-written C loop of the same (bench/baseline_case_study.c); check = IAE
//   peer_adrc step REPS        core::Controller::step(), case study, double, Ts = 1e-4; check = last u
//   peer_adrc gains            F and L of the simulated design, for the peers' own loops
//   peer_adrc sweep REPS JOBS  the 1,000-point sweep of bench/sweep_setup.hpp (design, loop analysis and
//                              simulation of every point) on JOBS threads; median_s is per point (wall);
//                              check = the IAE of point 0; "iae" lists every point's
//   peer_adrc robust REPS JOBS [N]
//                              the Monte Carlo of bench/robust_setup.hpp (N samples, default 10,000,
//                              of b on [8, 13], LHS; 4 Gamma cases, d = 2 sin t; loop analysis and
//                              simulation of every sample) on JOBS threads; median_s is per sample
//                              (wall, its 4 cases); check = the IAE of sample 0, case 0; "cases" names
//                              the Gamma cases, "b" lists every sample's b, "iae" every case's IAEs
//                              (one list per case, in sample order)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "adrc/core/controller.hpp"
#include "adrc/design/care.hpp"
#include "adrc/design/design.hpp"
#include "adrc/design/observer.hpp"
#include "adrc/design/paper_plants.hpp"
#include "adrc/design/to_gains.hpp"
#include "adrc/sim/plants/case_study.hpp"
#include "adrc/sim/simulator.hpp"
#include "case_study_setup.hpp"
#include "robust_setup.hpp"
#include "sweep_setup.hpp"

namespace {

using namespace adrc;
using Clock = std::chrono::steady_clock;

design::DesignSpec spec() { return bench::case_study_spec(); }

// Median seconds per call of f over reps batches of `inner` calls each.
template <class F>
double median_seconds(int reps, int inner, F&& f) {
  std::vector<double> t;
  for (int r = 0; r < reps; ++r) {
    const auto t0 = Clock::now();
    for (int i = 0; i < inner; ++i) f();
    t.push_back(std::chrono::duration<double>(Clock::now() - t0).count() / inner);
  }
  std::nth_element(t.begin(), t.begin() + static_cast<long>(t.size() / 2), t.end());
  return t[t.size() / 2];
}

void print(double median, long calls, double check) {
  std::printf("{\"median_s\": %.9e, \"calls\": %ld, \"check\": %.17g}\n", median, calls, check);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr,
                 "usage: peer_adrc care|sim|dopri5|cloop|step REPS | sweep REPS JOBS | robust REPS JOBS [N] | gains\n");
    return 2;
  }
  const std::string what = argv[1];
  const int reps = argc > 2 ? std::max(1, std::atoi(argv[2])) : 5;
  const design::DesignSpec s = spec();
  if (what == "sweep") {
    const std::size_t jobs = argc > 3 ? static_cast<std::size_t>(std::max(1, std::atoi(argv[3]))) : 0;
    studies::ResultTable t;
    const double per_point = median_seconds(reps, 1, [&] {
      t = studies::run_sweep(bench::sweep_scenario(), "sweep.toml", bench::sweep_spec(), bench::sweep_options(jobs));
    }) / 1000.0;
    if (!studies::failures(t).empty() || t.rows() != 1000) {
      std::fprintf(stderr, "peer_adrc sweep: %zu rows, some failed\n", t.rows());
      return 1;
    }
    const auto& iae = t.at("iae").numbers;
    std::printf("{\"median_s\": %.9e, \"calls\": %d, \"check\": %.17g, \"iae\": [", per_point, reps * 1000, iae.at(0));
    for (std::size_t i = 0; i < iae.size(); ++i) std::printf("%s%.17g", i ? ", " : "", iae[i]);
    std::printf("]}\n");
    return 0;
  }
  if (what == "robust") {
    const std::size_t jobs = argc > 3 ? static_cast<std::size_t>(std::max(1, std::atoi(argv[3]))) : 0;
    const std::size_t n = argc > 4 ? static_cast<std::size_t>(std::max(1, std::atoi(argv[4]))) : bench::kRobustSamples;
    const scenario::UncertaintySpec sp = bench::robust_spec(n);
    const studies::StudyOptions o = bench::robust_options(jobs);
    studies::ResultTable t;
    const double per_sample = median_seconds(reps, 1, [&] {
      t = studies::run_robust(bench::robust_scenario(), "robust.toml", sp, o);
    }) / static_cast<double>(n);
    if (!studies::failures(t).empty() || t.rows() != n * bench::kRobustCases) {
      std::fprintf(stderr, "peer_adrc robust: %zu rows, some failed\n", t.rows());
      return 1;
    }
    const auto& sample = t.at("sample").numbers;
    const auto& b = t.at("simulation.plant.b").numbers;
    const auto& cs = t.at("case").texts;
    const auto& iae = t.at("iae").numbers;
    std::vector<std::string> cases;
    for (std::size_t r = 0; r < t.rows(); ++r)
      if (std::find(cases.begin(), cases.end(), cs[r]) == cases.end()) cases.push_back(cs[r]);
    std::vector<double> bs(n);
    std::vector<std::vector<double>> by_case(cases.size(), std::vector<double>(n));
    for (std::size_t r = 0; r < t.rows(); ++r) {
      const auto i = static_cast<std::size_t>(sample[r]);
      bs.at(i) = b[r];
      by_case[static_cast<std::size_t>(std::find(cases.begin(), cases.end(), cs[r]) - cases.begin())].at(i) = iae[r];
    }
    std::printf("{\"median_s\": %.9e, \"calls\": %zu, \"check\": %.17g, \"cases\": [", per_sample,
                static_cast<std::size_t>(reps) * n, by_case.at(0).at(0));
    for (std::size_t c = 0; c < cases.size(); ++c) std::printf("%s\"%s\"", c ? ", " : "", cases[c].c_str());
    std::printf("], \"b\": [");
    for (std::size_t i = 0; i < n; ++i) std::printf("%s%.17g", i ? ", " : "", bs[i]);
    std::printf("], \"iae\": [");
    for (std::size_t c = 0; c < cases.size(); ++c) {
      std::printf("%s[", c ? ", " : "");
      for (std::size_t i = 0; i < n; ++i) std::printf("%s%.17g", i ? ", " : "", by_case[c][i]);
      std::printf("]");
    }
    std::printf("]}\n");
    return 0;
  }
  if (what == "gains") {
    const design::Design d = design::design(s);
    std::printf("{\"F\": [%.17g, %.17g, %.17g], \"L\": [%.17g, %.17g, %.17g]}\n", d.F(0, 0), d.F(0, 1), d.F(0, 2),
                d.L(0, 0), d.L(1, 0), d.L(2, 0));
    return 0;
  }
  if (what == "care") {
    double res = 0;
    const double t = median_seconds(reps, 2000, [&] {
      const design::RiccatiSolution r = design::care(s.plant.A, s.plant.Bu, s.Q, s.R);
      res = r.residual;
    });
    print(t, reps * 2000L, res);
    return 0;
  }
  constexpr double kH = 1e-4, kT = 10.0;
  constexpr long kSteps = 100000;
  const design::Design d = design::design(s);
  if (what == "sim" || what == "dopri5") {
    sim::SimOptions o;
    o.T = kT;
    o.h = kH;
    if (what == "dopri5") {
      o.h = argc > 3 ? std::atof(argv[3]) : 1e-2;
      o.integrator = sim::Integrator::dopri5;
      o.rtol = 1e-8;
      o.atol = 1e-10;
    }
    o.disturbance = {sim::Signal::sine(2, 1)};
    const sim::Simulator<sim::plants::CaseStudy, 2, 1> simr(sim::plants::CaseStudy{}, d, o);
    double iae = 0;
    const double t = median_seconds(reps, 1, [&] { iae = simr.run().metrics["iae"][0]; });
    print(t, reps, iae);
    return 0;
  }
  if (what == "cloop") {
    const cs_params p = bench::c_params(d);
    double iae = 0;
    const double t = median_seconds(reps, 1, [&] { iae = baseline_case_study(&p, kH, kSteps); });
    print(t, reps, iae);
    return 0;
  }
  if (what == "step") {
    design::DesignSpec ss = s;
    ss.Ts = 1e-4;
    const design::Design ds = design::design(ss);
    const auto g = design::to_gains<double, 2, 1, 1, 1>(ds);
    core::Controller<double, 2, 1, 1, 1> c(g);
    double u[1] = {0};
    long k = 0;
    const double t = median_seconds(reps, 1000000, [&] {
      const double y[1] = {1e-3 * static_cast<double>((k++ & 255) - 128) / 128.0};
      c.step(y, u);
      asm volatile("" : : "g"(u[0]) : "memory");
    });
    print(t, reps * 1000000L, u[0]);
    return 0;
  }
  std::fprintf(stderr, "peer_adrc: unknown work \"%s\"\n", what.c_str());
  return 2;
}
