// The Monte Carlo shared by bench_robust.cpp and peer_adrc.cpp (the adrc side
// of bench/peers/run's robust item), issue "Robustness under plant
// uncertainty": `adrc robust` of the case study as bench/sweep_setup.hpp runs
// it (Dormand-Prince, here at rtol 1e-6, atol 1e-8, T = 10 s, the bandwidth
// observer at 400, metrics on a 1e-2 grid, no traces), with the true input
// gain b of eq. (15) (simulation.plant.b) uniform on [8, 13]: 10,000 samples,
// Latin hypercube, seed 1. Every sample runs all 4 Gamma cases, under the
// disturbance "sin" (d = 2 sin t) only: the study is 4 Gamma cases at
// T = 10 s, so the "pulse" case of the scenario is left out. The controller of
// each case is designed once, from the nominal scenario (b = 10 in the design
// model); each sample is analysed (the fixed controller on the sample's
// linearized true plant) and simulated, unless the analysis is turned off.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

#include "adrc/scenario/uncertainty_spec.hpp"
#include "adrc/studies/robust.hpp"
#include "adrc/studies/sweep.hpp"
#include "sweep_setup.hpp"

namespace adrc::bench {

inline constexpr std::size_t kRobustSamples = 10000;
inline constexpr std::size_t kRobustCases = 4;  // conventional, diag(1,1), diag(1,10), diag(1,100)

// The sweep's rtol 1e-8 becomes rtol 1e-6, atol 1e-8: every metric within
// 1e-6 relative of a converged run over the study's box (tests/sim/
// test_dopri5_tolerance.cpp), at 0.6x the cost.
inline std::string tolerances(std::string t) {
  const std::string from = "rtol = 1e-8";
  const auto at = t.find(from);
  if (at == std::string::npos) throw std::runtime_error("robust_setup: the sweep scenario changed: no " + from);
  return t.replace(at, from.size(), "rtol = 1e-6\natol = 1e-8");
}

inline const std::string& robust_scenario() {
  static const std::string text = tolerances(sweep_scenario()) +
                                  "\n[uncertainty]\n"
                                  "samples = 10000\n"
                                  "method = \"lhs\"\n"
                                  "seed = 1\n"
                                  "\n[[uncertainty.parameter]]\n"
                                  "key = \"simulation.plant.b\"\n"
                                  "uniform = [8.0, 13.0]\n";
  return text;
}

// The scenario's [uncertainty] table; samples != 0 overrides N (a quick check;
// LHS strata then follow the smaller N).
inline scenario::UncertaintySpec robust_spec(std::size_t samples = 0) {
  studies::RobustOverrides o;
  o.samples = samples;
  return studies::robust_spec(robust_scenario(), "robust.toml", o);
}

inline studies::StudyOptions robust_options(std::size_t jobs, bool analysis = true) {
  studies::StudyOptions o;
  o.disturbance = "sin";  // every Gamma case ("" case_name), "sin" only
  o.analysis = analysis;
  o.jobs = jobs;
  return o;
}

}  // namespace adrc::bench
