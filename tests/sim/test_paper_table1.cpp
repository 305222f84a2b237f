#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "adrc/design/design.hpp"
#include "adrc/design/observer.hpp"
#include "adrc/design/paper_plants.hpp"
#include "adrc/sim/simulate.hpp"

namespace {

using namespace adrc;

design::Design case_design(double g22, bool conventional) {
  design::DesignSpec s;
  s.plant = design::case_study_model();
  s.Q = (design::Matrix(2, 2) << 20, 0, 0, 1).finished();
  s.R = design::Matrix::Constant(1, 1, 100);
  s.observer.poles = design::bandwidth_poles(400, 3);
  s.Gamma = conventional ? design::Matrix::Zero(2, 2) : (design::Matrix(2, 2) << 1, 0, 0, g22).finished();
  s.u_min = design::Vector::Constant(1, -10);
  s.u_max = design::Vector::Constant(1, 10);
  return design::design(s);
}

TEST(Table1, Probe) {
  for (int c = 0; c < 4; ++c) {
    const double g22[] = {0, 1, 10, 100};
    const auto d = case_design(g22[c], c == 0);
    sim::SimOptions o;
    o.disturbance = {sim::Signal::sine(2, 1)};
    const auto r = sim::simulate_case_study(d, o);
    o.disturbance = {sim::Signal::pulse(0.1, 0.5, 1)};
    const auto r2 = sim::simulate_case_study(d, o);
    std::printf("%g sin %.6e pulse %.6e  steps %zu maxu %g sat %g\n", g22[c], r.metrics.iae[0], r2.metrics.iae[0],
                r.metrics.steps, r.metrics.max_abs_u[0], r.metrics.saturated_fraction);
  }
}

}  // namespace
