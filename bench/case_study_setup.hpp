// The case-study closed loop shared by bench_sim.cpp and peer_adrc.cpp: the
// design of eqs. (15)-(18) with Gamma = diag(1, 10), |u| <= 10, and the
// parameters of the hand-written C loop (baseline_case_study.c) for it.
#pragma once

#include "adrc/design/design.hpp"
#include "adrc/design/observer.hpp"
#include "adrc/design/paper_plants.hpp"
#include "baseline_case_study.h"

namespace adrc::bench {

inline design::DesignSpec case_study_spec() {
  design::DesignSpec s;
  s.plant = design::case_study_model();
  s.Q = (design::Matrix(2, 2) << 20, 0, 0, 1).finished();
  s.R = design::Matrix::Constant(1, 1, 100);
  s.observer.poles = design::bandwidth_poles(400, 3);
  s.Gamma = (design::Matrix(2, 2) << 1, 0, 0, 10).finished();
  s.u_min = design::Vector::Constant(1, -10);
  s.u_max = design::Vector::Constant(1, 10);
  return s;
}

inline design::Design case_study_design() { return design::design(case_study_spec()); }

inline cs_params c_params(const design::Design& d) {
  cs_params p{};
  for (int j = 0; j < 3; ++j) {
    p.F[j] = d.F(0, j);
    p.L[j] = d.L(j, 0);
  }
  p.a21 = d.aug.A(1, 0);
  p.a22 = d.aug.A(1, 1);
  p.b0 = d.aug.Bu(1, 0);
  p.b = 10.5;
  p.umax = 10;
  return p;
}

}  // namespace adrc::bench
