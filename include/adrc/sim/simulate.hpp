// Non-template entry points: run a plant chosen at run time (a registry entry,
// LTI matrices, equations: a PlantSpec) and get a std::vector-based Result.
// The typed, allocation-free loop is Simulator<Plant, n, q> (simulator.hpp).
#pragma once

#include "adrc/design/design.hpp"
#include "adrc/sim/options.hpp"
#include "adrc/sim/plant_registry.hpp"
#include "adrc/sim/simulator.hpp"

namespace adrc::sim {

// Any compiled plant under a design with n = NX plant states and q = NQ extended ones.
template <unsigned NX, unsigned NQ, class Plant>
Result simulate_plant(const Plant& plant, const design::Design& d, const SimOptions& o) {
  return Simulator<Plant, NX, NQ>(plant, d, o).run();
}

// A generic LTI plant x' = A x + B_u u + B_d d, y = C x (truth.A, truth.Bu,
// truth.C; B_d = Bd, or truth.Bf if Bd is empty) under design d: simulate()
// of lti_plant(truth, Bd) (sim/plants/lti.hpp), within the sizes of
// sim/dynamic_plant.hpp. Anything else throws SimError.
Result simulate_lti(const design::PlantModel& truth, const design::Design& d, const SimOptions& o,
                    const design::Matrix& Bd = design::Matrix());

// The plant's own simulate() with its parameter values.
Result simulate(const PlantSpec& plant, const design::Design& d, const SimOptions& o);

}  // namespace adrc::sim
