// Plants built at run time (LTI matrices, equations): a DynamicModel with its
// sizes known only at run time, run by the simulator at the fixed sizes
// n <= 4 plant states (the design's n), q <= n, m <= 2, r <= 2 and at most 4
// disturbance inputs (src/sim/dynamic_dispatch.hpp), and a PlantInfo for it.
#pragma once

#include <memory>
#include <string>

#include "adrc/design/design.hpp"
#include "adrc/sim/options.hpp"
#include "adrc/sim/plant_registry.hpp"

namespace adrc::sim {

// dx = f(t, x, u, d), y = h(x); the measured state is x. Implementations may
// keep mutable scratch (a compiled expression): one object is not evaluated
// from two threads at once; the simulator evaluates its own clone().
struct DynamicModel {
  unsigned n = 0, m = 0, r = 0, p = 0;
  virtual ~DynamicModel() = default;
  virtual std::unique_ptr<DynamicModel> clone() const = 0;
  virtual void f(double t, const double* x, const double* u, const double* d, double* dx) const = 0;
  virtual void h(const double* x, double* y) const = 0;
};

inline constexpr unsigned kDynamicMaxN = 4, kDynamicMaxM = 2, kDynamicMaxR = 2, kDynamicMaxP = 4;

// The closed loop of model under d; throws SimError for sizes beyond the
// limits above or a model whose n, m, r differ from the design's.
Result simulate_dynamic(const DynamicModel& model, const design::Design& d, const SimOptions& o);

// A PlantInfo around a model: simulate, f and h call it (f and h on a clone
// per call, so that they are safe from several threads). Channel names are
// x1.., u1.., y1.., d1.. unless the caller fills them in afterwards.
PlantInfo dynamic_plant_info(std::shared_ptr<const DynamicModel> model, std::string name, std::string description);

}  // namespace adrc::sim
