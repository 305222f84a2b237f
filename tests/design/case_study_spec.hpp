// The paper's case study as a DesignSpec, shared by the design tests: the
// plant of case_study_model(), Q = diag(20, 1), R = 100, the observer's
// triple pole at -400 and Gamma = diag(1, gamma22); continuous unless Ts.
#pragma once

#include <optional>

#include "adrc/design/design.hpp"
#include "adrc/design/observer.hpp"
#include "adrc/design/paper_plants.hpp"

namespace adrc::design::test {

inline DesignSpec case_study(double gamma22, std::optional<double> Ts = std::nullopt) {
  DesignSpec s;
  s.plant = case_study_model();
  s.Q = (Matrix(2, 2) << 20, 0, 0, 1).finished();
  s.R = Matrix::Constant(1, 1, 100);
  s.observer.poles = bandwidth_poles(400, 3);
  s.Gamma = (Matrix(2, 2) << 1, 0, 0, gamma22).finished();
  s.Ts = Ts;
  return s;
}

}  // namespace adrc::design::test
