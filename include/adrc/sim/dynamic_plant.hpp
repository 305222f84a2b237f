// Plants built at run time (LTI matrices, equations, Python callables): a
// DynamicModel with its sizes known only at run time, and a PlantInfo for it.
// The simulator runs them at compile-time sizes (src/sim/dynamic_dispatch.hpp):
// exactly at the model's sizes for n <= 4, q <= n, m, r <= 2, p <= 4 when the
// plant has the design's n; otherwise zero-padded to the limits below, in one
// instantiation (the run-time-size path, dynamic_padded.cpp; its cost per step
// is in docs/performance.md).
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

// The limits of a run-time plant and its design: plant states and design
// states n (each), extended states q, inputs m, outputs r, disturbance inputs p.
// q <= r holds for every ESO that can converge (the augmented model is
// observable at s = 0 only if rank [A B_f; C 0] = n + q, so q <= r), hence
// q <= kDynamicMaxR; a larger padded q would only cost time (the padded ESO
// has n + q = 16 states).
inline constexpr unsigned kDynamicMaxN = 12, kDynamicMaxQ = 4, kDynamicMaxM = 4, kDynamicMaxR = 4,
                          kDynamicMaxP = 8;

// The closed loop of model under d; throws SimError naming the size, its
// value and the limit for sizes beyond the limits above, or for a model whose
// m, r differ from the design's. The plant's n may differ from the design's
// (a truth with more states than the design model) unless the design feeds
// back the measured state (a G term), which then is the plant's state.
Result simulate_dynamic(const DynamicModel& model, const design::Design& d, const SimOptions& o);

// The same on the run-time-size (zero-padded) path whatever the sizes: for
// tests (it agrees with the fixed path) and benchmarks.
Result simulate_dynamic_padded(const DynamicModel& model, const design::Design& d, const SimOptions& o);

// A PlantInfo around a model: simulate, f and h call it (f and h on a clone
// per call, so that they are safe from several threads). Channel names are
// x1.., u1.., y1.., d1.. unless the caller fills them in afterwards.
PlantInfo dynamic_plant_info(std::shared_ptr<const DynamicModel> model, std::string name, std::string description);

}  // namespace adrc::sim
