// A plant given as equations (sim/equations.hpp) as a registry-style
// PlantInfo: its parameters are the equations' parameters (so a scenario can
// override them, as for a builtin), its channels the equations' symbols; it
// simulates through the run-time-size path of sim/dynamic_plant.hpp and has
// no analytic design model (design by linearization).
#pragma once

#include <memory>

#include "adrc/sim/dynamic_plant.hpp"
#include "adrc/sim/equations.hpp"
#include "adrc/sim/plant_registry.hpp"

namespace adrc::sim {

// The DynamicModel around one EquationSystem; clone() recompiles.
struct EquationModel final : DynamicModel {
  EquationSystem eq;
  explicit EquationModel(EquationSystem e);
  std::unique_ptr<DynamicModel> clone() const override { return std::make_unique<EquationModel>(*this); }
  void f(double t, const double* x, const double* u, const double* d, double* dx) const override {
    eq.derivative(t, x, u, d, dx);
  }
  void h(const double* x, double* y) const override { eq.output(x, y); }
};

// Compiles spec (EquationError on any fault of the text) and declares it;
// name is "equations".
std::shared_ptr<const PlantInfo> equation_plant_info(const EquationSpec& spec);

// A PlantSpec of it with the spec's parameter values.
PlantSpec equation_plant(const EquationSpec& spec);

}  // namespace adrc::sim
