// Shared fixtures of the sim tests: the first-order LTI plant with closed-form
// gains, and the paper's case-study design. Header only (tests/sim/*.cpp are
// globbed into test_sim; this file is not a translation unit).
#pragma once

#include <cmath>
#include <exception>
#include <functional>
#include <string>

#include "adrc/design/design.hpp"
#include "adrc/design/observer.hpp"
#include "adrc/design/paper_plants.hpp"

namespace adrc::sim_test {

// The message f throws, or "<nothing thrown>".
inline std::string what_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "<nothing thrown>";
}

// x' = a x + b u + d, y = x, extended channel B_f = 1 (so q = 1), design Q = q,
// R = r, observer poles -w (double), Gamma = g. Closed forms of the design:
//   K  = (a + sqrt(a^2 + b^2 q / r)) / b        (scalar CARE 2aP - P^2 b^2/r + q = 0)
//   L  = [a + 2w, w^2]                          (det(sI - A~ + L C~) = (s + w)^2)
//   F  = [K + g / b, 1 / b]                     (eq. 7 with Pi = 1/b)
struct FirstOrder {
  double a = -1, b = 2, q = 3, r = 1, w = 20, g = 0.5;

  double K() const { return (a + std::sqrt(a * a + b * b * q / r)) / b; }
  double L1() const { return a + 2 * w; }
  double L2() const { return w * w; }
  double F1() const { return K() + g / b; }
  double F2() const { return 1 / b; }

  design::PlantModel model() const {
    design::PlantModel m;
    m.A = design::Matrix::Constant(1, 1, a);
    m.Bu = design::Matrix::Constant(1, 1, b);
    m.Bf = design::Matrix::Constant(1, 1, 1.0);
    m.C = design::Matrix::Constant(1, 1, 1.0);
    return m;
  }
  // ulim > 0: |u| <= ulim; Ts > 0: sampled (forward-Euler ESO, predictor form).
  design::DesignSpec spec(double ulim = 0, double Ts = 0) const {
    design::DesignSpec s;
    s.plant = model();
    s.Q = design::Matrix::Constant(1, 1, q);
    s.R = design::Matrix::Constant(1, 1, r);
    s.observer.poles = design::bandwidth_poles(w, 2);
    s.Gamma = design::Matrix::Constant(1, 1, g);
    if (ulim > 0) {
      s.u_min = design::Vector::Constant(1, -ulim);
      s.u_max = design::Vector::Constant(1, ulim);
    }
    if (Ts > 0) s.Ts = Ts;
    return s;
  }
};

// The paper's case study, section 2.2: eq. (17) model, Q = diag(20, 1), R = 100,
// observer poles -400 x3, Gamma = diag(1, g22) (Gamma = 0 if conventional),
// |u| <= ulim (ulim <= 0: unbounded), Gamma acting on `acts_on`; Ts > 0:
// sampled (the default discretization).
inline design::Design case_study_design(double g22, bool conventional, double ulim = 10,
                                        design::ActsOn acts_on = design::ActsOn::estimate, double Ts = 0) {
  design::DesignSpec s;
  s.plant = design::case_study_model();
  s.Q = (design::Matrix(2, 2) << 20, 0, 0, 1).finished();
  s.R = design::Matrix::Constant(1, 1, 100);
  s.observer.poles = design::bandwidth_poles(400, 3);
  s.Gamma = conventional ? design::Matrix::Zero(2, 2) : (design::Matrix(2, 2) << 1, 0, 0, g22).finished();
  s.gamma_acts_on = acts_on;
  if (ulim > 0) {
    s.u_min = design::Vector::Constant(1, -ulim);
    s.u_max = design::Vector::Constant(1, ulim);
  }
  if (Ts > 0) s.Ts = Ts;
  return design::design(s);
}

}  // namespace adrc::sim_test
