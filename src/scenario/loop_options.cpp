#include "adrc/scenario/loop_options.hpp"

#include "adrc/sim/error.hpp"
#include "adrc/sim/state_reference.hpp"

namespace adrc::scenario {

design::LoopOptions loop_options(const Scenario& s, const design::Design& d, bool sampled) {
  design::LoopOptions o;
  o.sampled = sampled;
  o.one_sample_delay = sampled && s.simulation && s.simulation->options.one_sample_delay;
  o.input_delay = sampled && s.simulation ? s.simulation->options.input_delay : 0.0;
  if (d.G.size()) {
    try {
      const sim::StateReference r = sim::state_reference(d);
      o.reference_M = r.M;
      o.rho = r.rho;
    } catch (const sim::SimError&) {
      // zero dynamics: the measured term then sees no reference (documented)
    }
  }
  return o;
}

}  // namespace adrc::scenario
