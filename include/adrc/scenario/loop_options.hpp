// The options of a design's loop analysis (design/loop_analysis.hpp) from its
// scenario: the one-sample and the input delay of [simulation], and the state
// reference of a measured-state design (sim/state_reference.hpp).
#pragma once

#include "adrc/design/loop_analysis.hpp"
#include "adrc/scenario/scenario.hpp"

namespace adrc::scenario {

design::LoopOptions loop_options(const Scenario& s, const design::Design& d, bool sampled);

}  // namespace adrc::scenario
