// The 1,000-point sweep shared by bench_sweep.cpp and peer_adrc.cpp (the
// adrc side of bench/peers/run's sweep item): the case study with the
// bandwidth-parametrized observer, Dormand-Prince at rtol 1e-8, atol 1e-10,
// T = 10 s, metrics on a 1e-2 grid; Gamma_22 = 0..100 (25 values) x
// omega_o = 100..1000 (40, log), case diag(1,10), d = 2 sin t.
#pragma once

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include "adrc/scenario/scenario_paths.hpp"
#include "adrc/scenario/sweep_spec.hpp"
#include "adrc/studies/sweep.hpp"

namespace adrc::bench {

inline const std::string& sweep_scenario() {
  static const std::string text = [] {
    std::ifstream f(std::string(ADRC_SOURCE_DIR) + "/scenarios/paper_case_study.toml");
    std::stringstream s;
    s << f.rdbuf();
    std::string t = s.str();
    for (const auto& [from, to] : {std::pair<std::string, std::string>{"integrator = \"rk4\"",
                                                                        "integrator = \"dopri5\"\nrtol = 1e-8"},
                                   {"poles = [-400.0, -400.0, -400.0]", "bandwidth = 400.0"},
                                   {"record_every = 10", "record_every = 0"}}) {
      const auto at = t.find(from);
      if (at == std::string::npos) throw std::runtime_error("sweep_setup: the case study changed: no " + from);
      t.replace(at, from.size(), to);
    }
    return scenario::set_numeric(t, {{"simulation.h", 1e-2}});
  }();
  return text;
}

inline scenario::SweepSpec sweep_spec() {
  scenario::SweepSpec s;
  s.axes = {scenario::parse_vary("compensator.Gamma[diag(1,10)].value[1][1]=0..100:25"),
            scenario::parse_vary("observer.bandwidth=100..1000:40:log")};
  return s;
}

inline studies::StudyOptions sweep_options(std::size_t jobs) {
  studies::StudyOptions o;
  o.case_name = "diag(1,10)";
  o.disturbance = "sin";
  o.jobs = jobs;
  return o;
}

}  // namespace adrc::bench
