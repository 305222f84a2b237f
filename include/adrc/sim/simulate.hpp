// Non-template entry points: run a scenario whose plant is chosen at run time
// (the CLI's case_study / iwp / matrices) and get a std::vector-based Result.
// The typed, allocation-free loop is Simulator<Plant, n, q> (simulator.hpp).
#pragma once

#include "adrc/design/design.hpp"
#include "adrc/design/paper_plants.hpp"
#include "adrc/sim/options.hpp"
#include "adrc/sim/plant_spec.hpp"
#include "adrc/sim/simulator.hpp"

namespace adrc::sim {

// Any plant under a design with n = NX plant states and q = NQ extended ones.
// This is the hook for further plants: one line per plant in simulate(), e.g.
//   case PlantKind::iwp: return simulate_plant<2, 1>(IwpPlant{plant.iwp}, d, o);
template <unsigned NX, unsigned NQ, class Plant>
Result simulate_plant(const Plant& plant, const design::Design& d, const SimOptions& o) {
  return Simulator<Plant, NX, NQ>(plant, d, o).run();
}

// The case study, eq. (15), true input gain b; the design must have
// n = 2, q = 1, m = 1, r = 1 (design::case_study_model()).
Result simulate_case_study(const design::Design& d, const SimOptions& o, double b = 10.5);

// A generic LTI plant x' = A x + B_u u + B_d d, y = C x (truth.A, truth.Bu,
// truth.C; B_d = Bd, or truth.Bf if Bd is empty) under design d. Supported
// sizes: n <= 4, q <= n, m <= 2, r <= 2, at most 4 disturbance inputs; the
// truth must have the design's n, m, r. Anything else throws SimError.
Result simulate_lti(const design::PlantModel& truth, const design::Design& d, const SimOptions& o,
                    const design::Matrix& Bd = design::Matrix());

// Dispatch on plant.kind; each plant is one line in src/sim/simulate.cpp.
Result simulate(const PlantSpec& plant, const design::Design& d, const SimOptions& o);

}  // namespace adrc::sim
