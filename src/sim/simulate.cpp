#include "adrc/sim/simulate.hpp"

#include "adrc/sim/plants/lti.hpp"

namespace adrc::sim {

Result simulate_lti(const design::PlantModel& truth, const design::Design& d, const SimOptions& o,
                    const design::Matrix& Bd) {
  return simulate(lti_plant(truth, Bd), d, o);
}

Result simulate(const PlantSpec& plant, const design::Design& d, const SimOptions& o) {
  if (!plant.info) throw SimError("simulation: no plant given");
  return plant.info->simulate(plant.values, d, o);
}

}  // namespace adrc::sim
